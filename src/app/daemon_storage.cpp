// The daemon's storage side (issue 10; docs/operations.md "Storage retention
// and a full disk", "One instance"): the instance locks, the retention index
// and its timer, and the hold while the disk is full. Every method here runs on
// the control thread; the handlers given to StorageRetention run on an encoder
// worker or the retention thread and only post.

#include <spdlog/spdlog.h>

#include <algorithm>
#include <boost/asio/post.hpp>
#include <filesystem>

#include "app/component_settings.hpp"
#include "app/daemon.hpp"
#include "core/config_check.hpp"

namespace fg {

namespace {

namespace fs = std::filesystem;

constexpr auto kRetentionSweep = std::chrono::seconds(5);
constexpr std::uint64_t kMiB = 1024 * 1024;

bool is_inside(const fs::path& folder, const fs::path& root) {
    std::error_code ec;
    const fs::path f = fs::weakly_canonical(folder, ec);
    const fs::path r = fs::weakly_canonical(root, ec);
    auto [ri, fi] = std::mismatch(r.begin(), r.end(), f.begin(), f.end());
    return ri == r.end();
}

long long mib(std::uint64_t bytes) {
    return static_cast<long long>(bytes / kMiB);
}

}  // namespace

// The storage root's lock, and the outbox folder's when it lies outside the root
// (inside it, the root's lock covers it). --check-config takes none (app/main.cpp).
void Daemon::lock_instance() {
    const Config& c = opt_.config;
    try {
        locks_.emplace_back(c.storage.root);
    } catch (const InstanceBusy&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw ConfigError("[storage] root = '" + c.storage.root + "': " + e.what());
    }
    const std::string outbox = effective_outbox_dir(c);
    if (is_inside(outbox, c.storage.root)) return;
    try {
        fs::create_directories(outbox);
        locks_.emplace_back(outbox);
    } catch (const InstanceBusy&) {
        throw;
    } catch (const std::exception& e) {
        throw ConfigError("[mqtt] outbox_dir = '" + outbox + "': " + e.what());
    }
}

void Daemon::build_storage() {
    const Config& c = opt_.config;
    startup_scan_ = scan_camera_folders(c.storage.root);
    retention_ = std::make_unique<StorageRetention>(
        c.storage.root, retention_limits(c), startup_scan_,
        StorageRetention::Handlers{
            [this](const std::string& error) {
                boost::asio::post(io_, [this, error] { record_error(error); });
            },
            [this](const StorageStats& stats) {
                boost::asio::post(io_, [this, stats] { on_storage_swept(stats); });
            }});
}

void Daemon::check_serial_claimed() {
    if (auto why = serial_->held_elsewhere())
        throw InstanceBusy("another firegimbal is running: serial " + *why +
                           " (one daemon per serial port)");
}

// A write failed with ENOSPC or EDQUOT: every further frame would fail the same
// way, so capture is held (Status capture_held "disk full") until a sweep sees room.
void Daemon::on_disk_full(std::uint64_t bytes) {
    const bool first = !disk_full_;
    disk_full_ = std::max(disk_full_.value_or(0), bytes);
    if (!first) return;
    spdlog::warn(
        "storage: disk full under {}: capture held until there is room again "
        "(checked every {} s; MQTT, telemetry and Status go on)",
        opt_.config.storage.root, kRetentionSweep.count());
    update_camera_hold();  // the failure's own record_error (posted next) publishes Status
}

// A write failed with EROFS: the filesystem is read-only (the kernel remounts ext4
// read-only after an I/O error, errors=remount-ro). Every frame would fail the same
// way, so capture is held (Status capture_held "storage read-only") until a sweep
// finds it writable again; nothing saved is touched.
void Daemon::on_storage_read_only() {
    if (read_only_) return;
    read_only_ = true;
    sweeps_while_read_only_ = 0;
    spdlog::error(
        "storage: the filesystem of {} is read-only: capture held until it is writable "
        "again (checked every {} s; MQTT, telemetry and Status go on)",
        opt_.config.storage.root, kRetentionSweep.count());
    update_camera_hold();
}

// The root deleted while running (rm -rf, or its filesystem unmounted and a repaired
// one mounted in its place): the open journal and lock file went with it, so CamEvents
// journaled from now on would be lost at the next start and a second daemon would not
// be refused. The root is recreated (the image writer already recreates camera folders),
// the journal written there again from memory and the lock taken again. Control thread.
void Daemon::check_storage_root() {
    const bool journal_lost = broker_ && broker_->journal().lost();
    const bool lock_lost = !locks_.empty() && locks_.front().lost();
    if (!journal_lost && !lock_lost) return;
    const std::string& root = opt_.config.storage.root;
    spdlog::error(
        "storage: {} (its outbox journal or instance lock) was deleted or replaced while running: "
        "recreating it, writing the journal again and taking the lock again",
        root);
    std::error_code ec;
    fs::create_directories(root, ec);
    if (ec) return record_error("storage: cannot recreate " + root + ": " + ec.message());
    if (journal_lost) broker_->rewrite_journal();
    if (!lock_lost) return;
    try {
        locks_.front() = InstanceLock(root);
    } catch (const std::exception& e) {
        record_error(std::string("storage: instance lock not taken again: ") + e.what());
    }
}

void Daemon::on_storage_swept(const StorageStats& stats) {
    const std::uint64_t min_free = retention_limits(opt_.config).min_free_bytes;
    if (!storage_checked_) {
        storage_checked_ = true;
        if (stats.free_bytes && *stats.free_bytes < min_free) {
            spdlog::warn(
                "storage: {} MiB free on the filesystem of {}, below [storage] "
                "min_free_mb = {}: retention deletes the oldest images under {} (never "
                "a camera's newest) until {} MiB are free; lower min_free_mb (0 = off) "
                "if that is not wanted",
                mib(*stats.free_bytes), opt_.config.storage.root, mib(min_free),
                opt_.config.storage.root, mib(min_free));
        }
    }
    // The first sweep may have looked before the failure: only a later one counts.
    if (read_only_ && ++sweeps_while_read_only_ >= 2 && stats.free_bytes && !stats.read_only) {
        spdlog::info("storage: the filesystem of {} is writable again: capture resumes",
                     opt_.config.storage.root);
        read_only_ = false;
        check_storage_root();  // a repaired filesystem mounted anew: the journal is not on it
        update_camera_hold();
        publish_status();
    }
    if (!disk_full_) return;
    // Room for a cycle (one frame per camera) and one more: resuming for a single frame
    // would only fill the disk again at once.
    const std::uint64_t wanted = *disk_full_ * (cameras_.size() + 1);
    if (stats.free_bytes && *stats.free_bytes < wanted) return;
    spdlog::info("storage: {} MiB free again under {}: capture resumes",
                 stats.free_bytes ? mib(*stats.free_bytes) : -1, opt_.config.storage.root);
    disk_full_.reset();
    update_camera_hold();
    publish_status();
}

void Daemon::arm_retention_timer() {
    retention_timer_.expires_after(kRetentionSweep);
    retention_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        check_storage_root();
        retention_->request_sweep(read_only_);
        arm_retention_timer();
    });
}

}  // namespace fg
