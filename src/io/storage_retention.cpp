#include "io/storage_retention.hpp"

#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <condition_variable>
#include <mutex>
#include <stop_token>
#include <thread>
#include <utility>

#include "core/file_listing.hpp"
#include "core/unannounced_files.hpp"  // saved_file_timestamp
#include "io/posix_file.hpp"           // errno_text
#include "io/storage_space.hpp"
#include "io/thread_name.hpp"
#include "io/wall_clock.hpp"

namespace fg {

namespace fs = std::filesystem;

struct StorageRetention::Impl {
    Impl(fs::path r, RetentionLimits l, Handlers h)
        : root(std::move(r)), limits(l), handlers(std::move(h)) {}

    void enforce(std::uint64_t incoming, bool reserve);
    std::vector<RetentionPlan::Deletion> plan(std::uint64_t incoming, bool reserve,
                                              const std::optional<FilesystemSpace>& space);
    void remove_files(const std::vector<RetentionPlan::Deletion>& doomed, bool sweep);
    void run(std::stop_token stop);
    StorageStats snapshot() const;
    void error(const std::string& text) {
        if (handlers.on_error) handlers.on_error(text);
    }

    const fs::path root;
    RetentionLimits limits;  // guarded by mu: a reload may change it
    const Handlers handlers;

    std::mutex enforce_mu;  // one planner and deleter at a time (workers, retention thread)
    mutable std::mutex mu;  // guards the rest; held briefly, never across a system call
    ImageIndex index;
    std::uint64_t reserved = 0;
    StorageStats counts;

    std::mutex wake_mu;
    std::condition_variable_any wake;
    bool sweep_wanted = false;  // guarded by wake_mu
    bool check_writes = false;  // guarded by wake_mu
    std::jthread thread;        // last: started after everything above exists
};

std::vector<RetentionPlan::Deletion> StorageRetention::Impl::plan(
    std::uint64_t incoming, bool reserve, const std::optional<FilesystemSpace>& space) {
    std::lock_guard lock(mu);
    if (space) {
        counts.free_bytes = space->free_bytes;
        counts.read_only = space->read_only;
    }
    std::vector<RetentionPlan::Deletion> doomed;
    if (limits.any()) {
        RetentionState state{index.total_bytes() + reserved, std::nullopt, unix_now_ms(), incoming};
        // Other workers' reserved bytes are not written yet: count them as taken.
        if (space) state.free_bytes = space->free_bytes - std::min(space->free_bytes, reserved);
        RetentionPlan p = plan_retention(index, limits, state);
        for (const auto& d : p.deletions)
            index.erase(d.key);  // nobody else picks them while they are being unlinked
        doomed = std::move(p.deletions);
    }
    if (reserve) reserved += incoming;
    return doomed;
}

void StorageRetention::Impl::enforce(std::uint64_t incoming, bool reserve) {
    std::lock_guard serial(enforce_mu);
    std::string err;
    const auto space = filesystem_space(root, &err);
    if (!space) error("storage: " + err);
    remove_files(plan(incoming, reserve, space), !reserve);
}

void StorageRetention::Impl::remove_files(const std::vector<RetentionPlan::Deletion>& doomed,
                                          bool sweep) {
    std::uint64_t files = 0, bytes = 0, undelivered = 0;
    for (const auto& d : doomed) {
        const fs::path path = root / d.key.relative_path();
        if (::unlink(path.c_str()) != 0) {
            // Gone already (deleted by hand): nothing to count. Anything else is worth a line.
            if (errno != ENOENT)
                error("storage: delete " + path.string() + ": " + errno_text(errno));
            continue;
        }
        ++files;
        bytes += d.entry.bytes;
        if (d.entry.undelivered) {
            ++undelivered;
            spdlog::warn(
                "retention: deleted {} before its CamEvent was delivered (nothing else "
                "was left to delete)",
                d.key.relative_path());
        }
        spdlog::debug("retention: deleted {} ({} bytes{})", d.key.relative_path(), d.entry.bytes,
                      d.by_age ? ", by age" : "");
    }
    if (files > 0 && sweep) {
        spdlog::info("retention: deleted {} image(s), {} bytes, under {}", files, bytes,
                     root.string());
    }
    std::lock_guard lock(mu);
    counts.images_deleted += files;
    counts.bytes_deleted += bytes;
    counts.undelivered_deleted += undelivered;
}

void StorageRetention::Impl::run(std::stop_token stop) {
    std::unique_lock lock(wake_mu);
    while (wake.wait(lock, stop, [this] { return sweep_wanted; })) {
        sweep_wanted = false;
        const bool probe = std::exchange(check_writes, false);
        lock.unlock();
        enforce(0, false);
        if (probe && !accepts_writes(root)) {
            std::lock_guard counts_lock(mu);
            counts.read_only = true;
        }
        if (handlers.on_swept) handlers.on_swept(snapshot());
        lock.lock();
    }
}

StorageRetention::StorageRetention(fs::path root, RetentionLimits limits,
                                   const std::map<std::string, std::vector<ListedFile>>& scan,
                                   Handlers handlers)
    : impl_(std::make_unique<Impl>(std::move(root), limits, std::move(handlers))) {
    for (const auto& [camera, files] : scan) {
        for (const auto& f : files) {
            if (const auto ms = saved_file_timestamp(f.name))
                impl_->index.add({*ms, camera}, {f.bytes, false});
        }
    }
    Impl& impl = *impl_;
    impl.thread = std::jthread([&impl](std::stop_token stop) {
        name_this_thread("fg-retention");
        impl.run(stop);
    });
}

StorageRetention::~StorageRetention() {
    impl_->thread.request_stop();
    impl_->thread = {};  // joins
}

void StorageRetention::make_room(std::uint64_t bytes) {
    impl_->enforce(bytes, true);
}

void StorageRetention::saved(const std::string& camera, UnixMs unix_ms, std::uint64_t bytes) {
    std::lock_guard lock(impl_->mu);
    impl_->reserved -= std::min(impl_->reserved, bytes);
    impl_->index.add({unix_ms, camera}, {bytes, true});
}

void StorageRetention::abandoned(std::uint64_t bytes) {
    std::lock_guard lock(impl_->mu);
    impl_->reserved -= std::min(impl_->reserved, bytes);
}

void StorageRetention::set_undelivered(const std::string& file, bool undelivered) {
    const auto key = image_key_of(file);
    if (!key) return;
    std::lock_guard lock(impl_->mu);
    impl_->index.set_undelivered(*key, undelivered);
}

void StorageRetention::set_limits(RetentionLimits limits) {
    {
        std::lock_guard lock(impl_->mu);
        impl_->limits = limits;
    }
    request_sweep();  // tighter limits take effect now, not at the next write
}

void StorageRetention::request_sweep(bool check_writes) {
    {
        std::lock_guard lock(impl_->wake_mu);
        impl_->sweep_wanted = true;
        impl_->check_writes = impl_->check_writes || check_writes;
    }
    impl_->wake.notify_one();
}

StorageStats StorageRetention::Impl::snapshot() const {
    std::lock_guard lock(mu);
    StorageStats s = counts;
    s.used_bytes = index.total_bytes();
    s.files = index.size();
    return s;
}

StorageStats StorageRetention::stats() const {
    return impl_->snapshot();
}

FileListing StorageRetention::list(const op::Files& request) const {
    std::lock_guard lock(impl_->mu);
    return list_files(impl_->index.entries(), request);
}

}  // namespace fg
