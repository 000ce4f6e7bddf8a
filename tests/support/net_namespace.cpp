#include "tests/support/net_namespace.hpp"

#include <sched.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace fg::test {

namespace {

void run(const std::string& command) {
    const int rc = std::system((command + " >/dev/null 2>&1").c_str());
    if (rc != 0)
        throw std::runtime_error("private netns: '" + command + "' failed (status " +
                                 std::to_string(rc) + ")");
}

}  // namespace

void enter_private_netns(const std::vector<std::string>& addresses) {
    if (::unshare(CLONE_NEWNET) != 0)
        throw std::runtime_error(std::string("private netns: unshare(CLONE_NEWNET) failed: ") +
                                 std::strerror(errno) + " (Aravis tests must run as root)");
    run("ip link set lo up");
    for (const auto& a : addresses) {
        if (a == "127.0.0.1") continue;  // lo has it once up
        run("ip addr add " + a + "/8 dev lo");
    }
}

void NetNamespaceEnvironment::SetUp() {
    try {
        enter_private_netns(addresses_);
    } catch (const std::exception& e) {
        FAIL() << e.what();
    }
}

}  // namespace fg::test
