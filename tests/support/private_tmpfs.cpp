#include "tests/support/private_tmpfs.hpp"

#include <sched.h>
#include <sys/mount.h>
#include <sys/statvfs.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fg::test {

namespace {

std::runtime_error failure(const std::string& what) {
    return std::runtime_error("private tmpfs: " + what + " failed: " + std::strerror(errno) +
                              " (these tests must run as root)");
}

}  // namespace

void enter_private_mount_namespace() {
    if (::unshare(CLONE_NEWNS) != 0) throw failure("unshare(CLONE_NEWNS)");
    if (::mount(nullptr, "/", nullptr, MS_REC | MS_PRIVATE, nullptr) != 0)
        throw failure("mount --make-rprivate /");
}

void MountNamespaceEnvironment::SetUp() {
    try {
        enter_private_mount_namespace();
    } catch (const std::exception& e) {
        FAIL() << e.what();
    }
}

Tmpfs::Tmpfs(std::filesystem::path folder, std::uint64_t bytes) : folder_(std::move(folder)) {
    std::filesystem::create_directories(folder_);
    const std::string options = "size=" + std::to_string(bytes) + ",mode=0755";
    if (::mount("tmpfs", folder_.c_str(), "tmpfs", 0, options.c_str()) != 0)
        throw failure("mount -t tmpfs -o " + options + " " + folder_.string());
}

Tmpfs::~Tmpfs() {
    ::umount2(folder_.c_str(), MNT_DETACH);
}

std::uint64_t Tmpfs::free_bytes() const {
    struct statvfs st {};
    if (::statvfs(folder_.c_str(), &st) != 0) return 0;
    return static_cast<std::uint64_t>(st.f_bavail) * st.f_frsize;
}

}  // namespace fg::test
