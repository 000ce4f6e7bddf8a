#include "tools/soak/read_only_view.hpp"

#include <fcntl.h>
#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace fg::soak {

namespace {

[[noreturn]] void fail(const std::string& call, const std::filesystem::path& folder) {
    throw std::runtime_error("storage_readonly: " + call + " " + folder.string() + ": " +
                             std::strerror(errno));
}

}  // namespace

ReadOnlyView::~ReadOnlyView() {
    if (engaged_) ::umount2(folder_.c_str(), MNT_DETACH);  // best effort: the soak is ending
}

void ReadOnlyView::engage() {
    if (engaged_) return;
    const int tree = ::open_tree(AT_FDCWD, folder_.c_str(), OPEN_TREE_CLONE | OPEN_TREE_CLOEXEC);
    if (tree < 0) fail("open_tree", folder_);
    mount_attr attr{};
    attr.attr_set = MOUNT_ATTR_RDONLY;
    if (::mount_setattr(tree, "", AT_EMPTY_PATH, &attr, sizeof attr) != 0) {
        ::close(tree);
        fail("mount_setattr(MOUNT_ATTR_RDONLY)", folder_);
    }
    const int moved = ::move_mount(tree, "", AT_FDCWD, folder_.c_str(), MOVE_MOUNT_F_EMPTY_PATH);
    ::close(tree);
    if (moved != 0) fail("move_mount onto", folder_);
    engaged_ = true;
}

void ReadOnlyView::release() {
    if (!engaged_) return;
    engaged_ = false;
    if (::umount2(folder_.c_str(), MNT_DETACH) != 0) fail("umount2(MNT_DETACH)", folder_);
}

}  // namespace fg::soak
