#include "app/daemon.hpp"

#include <spdlog/spdlog.h>

#include <boost/asio/post.hpp>
#include <cmath>

#include "app/startup_reconcile.hpp"
#include "core/control_message.hpp"
#include "core/sweep_plan_config.hpp"
#include "fg/version.hpp"
#include "io/thread_priority.hpp"

namespace fg {

using std::chrono::milliseconds;

Daemon::~Daemon() = default;

int Daemon::run() {
    signals_.async_wait([this](const boost::system::error_code& ec, int sig) {
        if (ec) return;
        spdlog::info("signal {}: finishing the frames being written, then exiting", sig);
        shutdown();
    });
    start();
    io_.run();
    spdlog::info("stopped");
    return 0;
}

// Before any thread is started from here: they (Paho's) begin at normal priority.
void Daemon::make_control_thread_realtime() {
    const int priority = opt_.config.capture.realtime_priority;
    if (priority == 0) return;
    if (auto refused = make_this_thread_capture(priority)) {
        spdlog::info(
            "capture threads: real-time priority refused ({}); they run at normal priority "
            "([capture] realtime_priority; the service unit grants it: docs/operations.md)",
            *refused);
        return;
    }
    spdlog::info("capture threads: control loop and cameras at SCHED_FIFO priority {}", priority);
}

void Daemon::start() {
    spdlog::info("firegimbal {} starting: tower {}, {} camera(s), storage {}", kVersion,
                 opt_.config.tower.name, cameras_.size(), opt_.config.storage.root);
    make_control_thread_realtime();
    serial_->start();
    check_serial_claimed();  // a second daemon on this port exits 75 before it does anything
    // A start on a full disk: the journal could not be compacted (io/outbox_store.hpp).
    if (const auto& why = broker_->journal().startup_error(); !why.empty())
        record_error("mqtt outbox: " + why);
    std::vector<std::string> camera_names;
    for (const auto& cam : cameras_)
        camera_names.push_back(cam->name());
    announce_unannounced_files(*broker_, opt_.config.tower.name, opt_.config.storage.root,
                               file_names(startup_scan_), camera_names);
    startup_scan_.clear();
    start_live();  // after reconcile: it seeds the file names from the journal
    broker_->start();
    const auto& jxl = opt_.config.jxl;
    const JxlEncoderKind kind = resolve_jxl_encoder(jxl.encoder, jxl.distance, jxl.effort);
    for (auto& cam : cameras_) {
        const std::string name = cam->name();
        spdlog::info("camera {}: JPEG XL encoder {} (distance {}, effort {})", name,
                     jxl_encoder_name(kind), jxl.distance, jxl.effort);
        cam->start(Camera::Handlers{
            [this](Frame f) {
                boost::asio::post(io_,
                                  [this, f = std::move(f)]() mutable { on_frame(std::move(f)); });
            },
            [this, name](bool online, const std::string& reason) {
                boost::asio::post(io_, [=, this] { on_camera_state(name, online, reason); });
            },
            [this, name](const TriggerTag& tag, const std::string&) {
                // A kept frame given up after its retries: the cycle stops waiting for it.
                boost::asio::post(io_, [=, this] { capture_->on_kept_answered(tag.cycle, name); });
            },
            // The control thread logged whether the kernel allows it.
            [priority = opt_.config.capture.realtime_priority] {
                (void)make_this_thread_capture(priority);
            }});
    }
    arm_status_timer();
    // Paused and no cycle running (a `capture` in pause mode runs one): the slow probe.
    loop_lag_.set_idle([this] {
        const CaptureCycle& c = capture_->cycle();
        return c.mode() == ControlMode::Pause && c.phase() == CaptureCycle::Phase::Waiting;
    });
    loop_lag_.start();
    retention_->request_sweep();  // the free-space gauge and the limits, at once
    arm_retention_timer();
    console_->start();
    if (opt_.init) run_homing();  // holds capture until the sequence is done
    begin_capture();
    service_->start();
}

void Daemon::begin_capture() {
    update_camera_hold();
    capture_->start(control_->mode(), control_->target());
    publish_status();
}

std::vector<std::string> Daemon::trigger_all(const TriggerTag& tag) {
    std::vector<std::string> took;
    for (auto& cam : cameras_) {
        // The kept frame is the one saved: it gets its camera's next unique name.
        const TriggerTag t = tag.keep ? name_kept(tag, cam->name()) : tag;
        if (cam->online() && cam->trigger(t)) took.push_back(cam->name());
    }
    return took;
}

// Runs on the control thread; the frame was posted from a camera thread.
void Daemon::on_frame(Frame frame) {
    if (!frame.tag.keep || shutting_down_) return;  // settle frames are dropped here
    const std::uint64_t cycle = frame.tag.cycle;
    const std::string camera = frame.camera;
    pool_->submit(std::move(frame));  // first: the cycle's end sees the frame in the backlog
    counters_.frames_dropped = pool_->frames_dropped();
    capture_->on_kept_answered(cycle, camera);
}

void Daemon::on_camera_state(const std::string& camera, bool online, const std::string& reason) {
    cameras_online_[camera] = online;
    service_->part_answered("camera " + camera);
    if (online) {
        spdlog::info("camera {}: online", camera);
    } else {
        capture_->on_camera_gone(camera);  // its pending kept frame will not come
        record_error("camera " + camera + ": " + reason);
    }
    update_camera_hold();
    publish_status();
}

void Daemon::on_saved(const SavedFrame& s) {
    ++counters_.frames_saved;
    service_->encoder_progress();
    CamEvent e;
    e.tower = opt_.config.tower.name;
    e.camera = s.camera;
    e.heading = heading_decidegrees(s.heading_deg);
    e.timestamp = s.unix_ms;
    e.file = s.relative_path;
    e.bytes = s.bytes;
    e.width = s.width;
    e.height = s.height;
    if (opt_.demo && opt_.demo_width > 0) {  // the file is the demo image, not the frame
        e.width = opt_.demo_width;
        e.height = opt_.demo_height;
    }
    e.cycle = s.cycle;
    e.clock_trusted = s.clock_trusted;
    if (!s.warning.empty()) record_error("camera " + s.camera + ": saved, but " + s.warning);
    spdlog::debug("saved {} ({} bytes, heading {})", s.relative_path, s.bytes, e.heading);
    e.preview = send_preview(s);  // first: a station sees the preview with or before the event
    broker_->publish_event(e);
    send_image(s);  // after its CamEvent: the lane sends chunks only behind the CamEvents
}

void Daemon::send_image(const SavedFrame& s) {
    if (opt_.config.delivery.mode != DeliveryMode::Full) return;
    if (!s.sha256_error.empty() || s.sha256.empty()) {
        record_error("camera " + s.camera + ": " + s.relative_path + " not queued for delivery: " +
                     (s.sha256_error.empty() ? "not hashed (mode changed)" : s.sha256_error));
        return;
    }
    broker_->publish_image(s.relative_path, s.bytes, s.sha256);
}

void Daemon::set_undelivered(const std::string& file, bool undelivered) {
    const bool changed = undelivered ? pending_files_.hold(file) : pending_files_.release(file);
    if (changed) retention_->set_undelivered(file, undelivered);
}

bool Daemon::send_preview(const SavedFrame& s) {
    if (!s.preview_error.empty()) {
        ++counters_.previews_failed;
        record_error("camera " + s.camera + ": no preview of " + s.relative_path + ": " +
                     s.preview_error);
        return false;
    }
    if (s.preview.empty()) return false;  // mode = none
    if (!broker_->publish_preview(s.camera, s.preview, opt_.config.delivery.preview_qos)) {
        ++counters_.previews_failed;  // best effort: never queued while the broker is away
        spdlog::debug("preview of {} not sent: broker not connected", s.relative_path);
        return false;
    }
    spdlog::debug("preview of {}: {} bytes", s.relative_path, s.preview.size());
    return true;
}

void Daemon::on_encode_failed(const std::string& camera, const std::string& error) {
    ++counters_.frames_failed;
    service_->encoder_progress();
    record_error("camera " + camera + ": frame not saved: " + error);
}

void Daemon::on_broker(bool connected, const std::string& reason) {
    if (connected) {
        spdlog::info("mqtt: connected");
        publish_status();
    } else {
        record_error("mqtt: " + reason);
    }
}

void Daemon::record_error(const std::string& message) {
    last_error_ = message;
    if (log_limiter_.allow(message.substr(0, 40), Clock::now())) spdlog::warn("{}", message);
    publish_status();
}

StatusReport Daemon::status() const {
    StatusReport s;
    s.tower = opt_.config.tower.name;
    s.version = kVersion;
    const CaptureCycle& cycle = capture_->cycle();
    s.mode = control_->status_mode(cycle.mode());
    s.target_heading = cycle.goal();  // point target, or the headings plan's current stop
    s.telemetry = cycle.last_telemetry();
    s.serial_open = serial_open_;
    s.cameras_online = cameras_online_;
    for (const auto& cam : cameras_)  // thread-safe snapshots of the camera threads' counters
        s.camera_counters[cam->name()] = cam->counters();
    s.queue_depths = pool_->queue_depths();
    for (const auto& [camera, queued] : s.queue_depths)
        s.encoder_backlog += queued;
    s.outbox_depth = broker_->outbox_depth();
    s.counters = counters_;
    s.counters.frames_dropped = pool_->frames_dropped();
    s.counters.events_published = broker_->events_published();
    s.counters.events_dropped = broker_->events_dropped();
    s.counters.commands_refused = commands_->refused();
    s.counters.journal_records_skipped = broker_->journal().recovered().damaged_stretches;
    s.counters.serial_reopens = serial_->reopen_count();  // opens after the first, not closes
    s.counters.serial_commands_dropped = serial_->commands_dropped();
    const BacklogWait& backlog = cycle.backlog();
    s.counters.backlog_waits = backlog.waits();
    s.counters.backlog_waits_expired = backlog.waits_expired();
    s.counters.backlog_wait_ms = static_cast<std::uint64_t>(backlog.waited(Clock::now()).count());
    s.last_error = last_error_;
    s.uptime_s = std::chrono::duration<double>(Clock::now() - started_).count();
    s.broker = broker_->broker_state();
    s.outbox_bytes = broker_->outbox_bytes();
    s.motion = motion_status();
    const StorageStats st = retention_->stats();
    s.counters.images_deleted = st.images_deleted;
    s.counters.bytes_deleted = st.bytes_deleted;
    s.counters.undelivered_deleted = st.undelivered_deleted;
    s.counters.previews_sent = broker_->previews_sent();
    s.counters.previews_failed = counters_.previews_failed + broker_->previews_lost();
    const ImageLaneCounters& lane = broker_->images().counters();
    s.counters.chunks_sent = lane.chunks_sent;
    s.counters.chunk_bytes_sent = lane.chunk_bytes_sent;
    s.counters.images_sent = lane.images_sent;
    s.counters.chunks_failed = lane.chunks_failed;
    s.image_backlog = broker_->images().backlog();
    constexpr double kMiB = 1024.0 * 1024.0;
    s.storage.used_mb = std::round(static_cast<double>(st.used_bytes) / kMiB * 100.0) / 100.0;
    if (st.free_bytes)
        s.storage.free_mb = std::round(static_cast<double>(*st.free_bytes) / kMiB * 100.0) / 100.0;
    s.storage.files = st.files;
    s.live = live_;
    s.loop = loop_lag_.lag();
    return s;
}

void Daemon::publish_status() {
    if (broker_) broker_->publish_status(to_json(status()));
}

void Daemon::arm_status_timer() {
    status_timer_.expires_after(ms_from_seconds(opt_.config.mqtt.status_interval_s));
    status_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        // One report for both, so the metrics file and this Status agree.
        const StatusReport report = status();
        if (broker_) broker_->publish_status(to_json(report));
        write_metrics(report);
        arm_status_timer();
    });
}

// SIGINT/SIGTERM: stop capturing, let the encoder finish the frames being
// written, announce them, publish `offline`, exit 0.
void Daemon::shutdown() {
    if (shutting_down_) return;
    shutting_down_ = true;
    service_->stopping();
    hang_hook_->stop();
    capture_->stop();
    homing_->cancel();
    console_->stop();
    status_timer_.cancel();
    loop_lag_.stop();
    retention_timer_.cancel();
    clock_timer_.cancel();
    hup_.cancel();
    for (auto& cam : cameras_)  // in parallel: a hung camera does not delay the others
        cam->request_stop();
    for (auto& cam : cameras_)
        cam->stop();
    const std::size_t discarded = pool_->shutdown();
    if (discarded > 0) spdlog::warn("{} queued frame(s) discarded at exit", discarded);
    serial_->stop();
    // The workers' on_saved posts are queued before this one: events first.
    boost::asio::post(io_, [this] {
        broker_->flush_then(milliseconds(3000), [this] {
            broker_->stop();
            io_.stop();
        });
    });
}

}  // namespace fg
