#include "tests/support/loop_ext4.hpp"

#include <sys/mount.h>

#include <chrono>
#include <stdexcept>

#include "tests/support/process.hpp"

namespace fg::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

// Runs argv; throws with its output unless it exits with at most `max_rc`.
void run(const std::vector<std::string>& argv, const fs::path& log, int max_rc = 0) {
    auto p = Process::spawn(argv, log);
    const auto rc = p.wait_exit(60s);
    if (!rc || *rc > max_rc)
        throw std::runtime_error("loop ext4: " + argv[0] + " failed: " + read_file(log));
}

std::string trimmed(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    return s;
}

}  // namespace

LoopExt4::LoopExt4(fs::path image, fs::path mount_point, std::uint64_t bytes)
    : image_(std::move(image)), mount_point_(std::move(mount_point)) {
    fs::create_directories(mount_point_);
    const fs::path log = image_.string() + ".log";
    run({"/usr/bin/truncate", "-s", std::to_string(bytes), image_.string()}, log);
    run({"/usr/sbin/mkfs.ext4", "-q", "-F", image_.string()}, log);
    mount();
}

LoopExt4::~LoopExt4() {
    ::umount2(mount_point_.c_str(), MNT_DETACH);  // the loop device is freed with it (autoclear)
}

void LoopExt4::mount() {
    run({"/usr/bin/mount", "-o", "loop,errors=remount-ro", image_.string(), mount_point_.string()},
        image_.string() + ".log");
}

void LoopExt4::fail() {
    const fs::path out = image_.string() + ".source";
    run({"/usr/bin/findmnt", "-n", "-o", "SOURCE", mount_point_.string()}, out);
    const std::string device = fs::path(trimmed(read_file(out))).filename().string();
    write_file("/sys/fs/ext4/" + device + "/trigger_fs_error", "fault injected by a test\n");
}

void LoopExt4::repair_and_remount() {
    if (::umount2(mount_point_.c_str(), MNT_DETACH) != 0)
        throw std::runtime_error("loop ext4: umount -l " + mount_point_.string() + " failed");
    // 0: clean, 1: errors corrected (the error the test injected is recorded in the
    // superblock), 2: corrected, reboot advised; above: not repaired.
    // A copy: `mount -o loop` of the same file would reuse its loop device, and with it
    // the kernel's read-only superblock.
    const fs::path repaired = image_.string() + ".repaired";
    run({"/usr/bin/cp", "--sparse=always", image_.string(), repaired.string()},
        image_.string() + ".log");
    image_ = repaired;
    run({"/usr/sbin/e2fsck", "-f", "-y", image_.string()}, image_.string() + ".fsck.log", 2);
    mount();
}

}  // namespace fg::test
