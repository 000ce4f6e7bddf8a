#include "tools/soak/image_ledger.hpp"

#include <fcntl.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace fg::soak {

namespace fs = std::filesystem;

namespace {

constexpr const char* kBallast = "soak-ballast";

}  // namespace

bool is_image_name(const std::string& name) {
    if (name.size() <= 4 || !name.ends_with(".jxl")) return false;
    return std::all_of(name.begin(), name.end() - 4, [](char c) { return c >= '0' && c <= '9'; });
}

ImageLedger::ImageLedger(fs::path mount, fs::path root, std::string tower)
    : mount_(std::move(mount)), root_(std::move(root)), tower_(std::move(tower)) {}

void ImageLedger::scan_tree(const fs::path& root, std::set<std::string>* also) {
    std::error_code ec;
    for (const auto& cam : fs::directory_iterator(root, ec)) {
        const std::string camera = cam.path().filename().string();
        if (!cam.is_directory() || camera.starts_with(".")) continue;
        std::error_code ec2;
        for (const auto& f : fs::directory_iterator(cam.path(), ec2)) {
            const std::string name = f.path().filename().string();
            if (!is_image_name(name)) continue;
            const std::string id = tower_ + "/" + camera + "/" + name;
            ids_.insert(id);
            if (also) also->insert(id);
        }
    }
}

void ImageLedger::scan() {
    scan_tree(root_, &on_disk_);
}

std::set<std::string> ImageLedger::delete_root() {
    const fs::path aside = mount_ / ("root-deleted-" + std::to_string(++root_deletions_));
    // One rename: from here on nothing the daemon saves can land in the deleted tree.
    if (::rename(root_.c_str(), aside.c_str()) != 0)
        throw std::runtime_error("root_deleted: cannot rename " + root_.string() + " to " +
                                 aside.string() + ": " + std::strerror(errno));
    std::set<std::string> held;
    scan_tree(aside, &held);
    with_root_.insert(held.begin(), held.end());
    on_disk_.clear();
    std::error_code ec;
    fs::remove_all(aside, ec);
    if (ec)
        throw std::runtime_error("root_deleted: cannot delete " + aside.string() + ": " +
                                 ec.message());
    return held;
}

std::size_t ImageLedger::prune(const std::set<std::string>& announced) {
    struct statvfs st {};
    if (::statvfs(root_.c_str(), &st) != 0 || st.f_blocks == 0) return 0;
    if (st.f_bavail * 2 > st.f_blocks) return 0;  // under half full: keep everything
    std::size_t n = 0;
    for (auto it = on_disk_.begin(); it != on_disk_.end();) {
        if (!announced.contains(*it)) {
            ++it;
            continue;
        }
        const std::string rel = it->substr(tower_.size() + 1);
        std::error_code ec;
        // A read-only root refuses (storage_readonly): it is tried again at the next scan.
        if (!fs::remove(root_ / rel, ec) && ec) {
            ++it;
            continue;
        }
        pruned_.insert(*it);
        ++n;
        it = on_disk_.erase(it);
    }
    return n;
}

std::uint64_t ImageLedger::fill() {
    const fs::path path = mount_ / kBallast;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
    if (fd < 0)
        throw std::runtime_error("disk fault: cannot create " + path.string() + ": " +
                                 std::strerror(errno));
    std::vector<char> block(1 << 20, '\0');
    std::uint64_t written = 0;
    std::size_t chunk = block.size();
    while (chunk > 0) {  // 1 MiB blocks, then smaller ones for the last bytes
        const ssize_t w = ::write(fd, block.data(), chunk);
        if (w > 0) {
            written += static_cast<std::uint64_t>(w);
        } else if (w < 0 && errno == EINTR) {
            continue;
        } else {
            chunk /= 2;
        }
    }
    ::close(fd);
    return written;
}

void ImageLedger::free() {
    std::error_code ec;
    fs::remove(mount_ / kBallast, ec);
}

}  // namespace fg::soak
