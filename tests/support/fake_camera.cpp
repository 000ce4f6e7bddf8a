#include "tests/support/fake_camera.hpp"

#include <csignal>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace fg::test {

using namespace std::chrono_literals;

std::filesystem::path project_genicam() {
    return std::filesystem::path(FG_SOURCE_DIR) / "assets/genicam/fake-2464x2056.xml";
}

bool udp_listening(const std::string& address, int port) {
    const std::string cmd =
        "ss -Hlun 'src " + address + ":" + std::to_string(port) + "' 2>/dev/null";
    std::unique_ptr<FILE, int (*)(FILE*)> p(::popen(cmd.c_str(), "r"), ::pclose);
    if (!p) return false;
    char buf[256];
    return std::fgets(buf, sizeof buf, p.get()) != nullptr;
}

FakeCamera::FakeCamera(std::string address, std::string serial, std::filesystem::path genicam,
                       std::filesystem::path log_file)
    : address_(std::move(address)),
      serial_(std::move(serial)),
      genicam_(std::move(genicam)),
      log_(std::move(log_file)) {}

void FakeCamera::start() {
    std::vector<std::string> argv = {"/usr/bin/arv-fake-gv-camera-0.8", "-i", address_, "-s",
                                     serial_};
    if (!genicam_.empty()) {
        argv.push_back("-g");
        argv.push_back(genicam_.string());
    }
    if (lost_per_thousand_ > 0) {
        argv.push_back("-r");
        argv.push_back(std::to_string(lost_per_thousand_));
    }
    process_ = Process::spawn(argv, log_);
    if (!wait_until([&] { return udp_listening(address_, 3956); }, 10s))
        throw std::runtime_error("fake camera " + serial_ + " on " + address_ +
                                 " did not bind 3956 within 10 s (log: " + log_.string() + ")");
}

void FakeCamera::kill() {
    process_.signal(SIGKILL);
    process_.wait_exit(5s);
}

}  // namespace fg::test
