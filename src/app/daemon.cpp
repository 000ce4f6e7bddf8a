#include "app/daemon.hpp"

#include <spdlog/spdlog.h>

#include <boost/asio/post.hpp>
#include <csignal>
#include <filesystem>
#include <thread>

#include "app/rendered_scene.hpp"
#include "core/sweep_plan_config.hpp"
#include "core/telemetry_codec.hpp"
#include "fg/version.hpp"
#include "io/camera/camera_factory.hpp"

namespace fg {

namespace {

using std::chrono::milliseconds;

milliseconds ms_from_s(double s) {
    return milliseconds(static_cast<long>(s * 1000.0));
}

CycleSettings cycle_settings(const Config& c) {
    CycleSettings s;
    s.interval = ms_from_s(c.capture.interval_s);
    s.settle_frames = c.capture.settle_frames;
    s.trigger_spacing = milliseconds(c.capture.trigger_spacing_ms);
    s.stationary_is_moving = c.motion.stationary_is_moving;
    s.heading_tolerance_deg = c.motion.heading_tolerance_deg;
    s.stable_samples = c.motion.stable_samples;
    s.stop_delay = milliseconds(c.motion.stop_delay_ms);
    s.stop_timeout = ms_from_s(c.motion.stop_timeout_s);
    s.plan = sweep_plan_settings(c);
    s.travel = travel_settings(c);
    s.resume_after = ms_from_s(c.sweep.resume_after_s);
    return s;
}

// CaptureCycle refuses inconsistent timing (e.g. a stop timeout not longer
// than the stop delay); at start-up that is a configuration error.
CycleSettings checked_cycle_settings(const Config& c) {
    if (auto problem = sweep_config_problem(c)) throw ConfigError(*problem);
    const CycleSettings s = cycle_settings(c);
    try {
        CaptureCycle probe(s);
    } catch (const std::invalid_argument& e) {
        throw ConfigError(std::string("[motion]/[capture] timing: ") + e.what());
    }
    return s;
}

int worker_count(int configured) {
    if (configured > 0) return configured;
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

// With no [camera.*] section, --sim uses RGB, ACR and NIR simulated cameras.
std::vector<CameraConfig> cameras_to_run(const Config& c, bool sim) {
    if (!c.cameras.empty() || !sim) return c.cameras;
    std::vector<CameraConfig> v;
    for (const char* name : {"RGB", "ACR", "NIR"}) {
        CameraConfig cam;
        cam.name = name;
        cam.pixel_format = cam.name == "RGB" ? PixelFormat::RGB8 : PixelFormat::Mono8;
        v.push_back(cam);
    }
    return v;
}

}  // namespace

Daemon::Daemon(DaemonOptions options)
    : opt_(std::move(options)),
      signals_(io_, SIGINT, SIGTERM),
      status_timer_(io_),
      started_(Clock::now()),
      log_limiter_(milliseconds(60000), 256) {
    const Config& c = opt_.config;
    std::error_code ec;
    std::filesystem::create_directories(c.storage.root, ec);
    if (ec) {
        throw ConfigError("[storage] root = '" + c.storage.root + "': cannot create (" +
                          ec.message() + ")");
    }
    if (opt_.sim) sim_ = std::make_unique<SimTower>(c);
    if (cameras_to_run(c, opt_.sim).empty()) {
        throw ConfigError("no [camera.NAME] section: configure 1 to 4 cameras, or run with --sim");
    }
    SerialSettings ss;
    ss.device = sim_ ? sim_->device_path() : c.serial.device;
    serial_device_ = ss.device;
    ss.baud = c.serial.baud;
    ss.reopen_max = ms_from_s(c.serial.reopen_max_s);
    serial_ = std::make_unique<SerialLink>(
        io_, ss,
        SerialLink::Handlers{
            [this](std::string_view l) { on_line(l); },
            [this](bool open, const std::string& r) { on_serial_state(open, r); }});
    auto send = [this](const std::string& line) { serial_->send(line); };
    capture_ = std::make_unique<CaptureDriver>(
        io_, checked_cycle_settings(c), health_settings(c),
        CaptureDriver::Hooks{send, [this](const TriggerTag& t) { trigger_all(t); },
                             [this](std::uint64_t) { ++counters_.cycles_completed; },
                             [this](std::uint64_t cycle, const std::string& reason) {
                                 ++counters_.cycles_aborted;
                                 record_error("cycle " + std::to_string(cycle) + ": " + reason);
                             },
                             [this] { on_resumed_sweep(); },
                             [this](const HealthEvent& e) { on_health(e); },
                             [this] { run_homing(); }});
    capture_->set_rehome_on_recovery(c.health.rehome_on_recovery);
    homing_ = std::make_unique<Homing>(io_, ms_from_s(c.homing.wait_s), send);
    homing_->set_on_progress([this] { publish_status(); });
    EncoderPoolSettings ps;
    ps.root = c.storage.root;
    ps.workers = worker_count(c.jxl.workers);
    ps.queue_depth = c.storage.queue_depth;
    ps.jxl = JxlSettings{c.jxl.distance, c.jxl.effort,
                         resolve_jxl_encoder(c.jxl.encoder, c.jxl.distance, c.jxl.effort)};
    if (opt_.demo) ps.demo_file = opt_.demo_file;
    if (opt_.display) display_ = std::make_unique<FrameDisplay>();
    // Threads: on_started runs on an encoder worker; offer() only shrinks the frame.
    std::function<void(const Frame&)> on_started;
    if (display_) on_started = [d = display_.get()](const Frame& f) { d->offer(f); };
    pool_ = std::make_unique<EncoderPool>(
        ps, EncoderPool::Handlers{
                [this](const SavedFrame& s) { boost::asio::post(io_, [this, s] { on_saved(s); }); },
                [this](const std::string& cam, const std::string& err) {
                    boost::asio::post(io_, [this, cam, err] { on_encode_failed(cam, err); });
                },
                on_started});
    broker_ = std::make_unique<BrokerSession>(
        io_, c,
        BrokerSession::Hooks{[this](const std::string& leaf, const std::string& p, bool r) {
                                 on_control(leaf, p, r);
                             },
                             [this](bool up, const std::string& reason) { on_broker(up, reason); },
                             [this](const std::string& error) { record_error(error); }},
        paho_link_factory(io_));
    commands_ = std::make_unique<CommandHandler>(
        CommandHandler::Hooks{[this](const OperatorCommand& cmd, const std::string& source) {
                                  return execute(cmd, source);
                              },
                              [this](const std::string& ack) {
                                  broker_->publish_direct("CommandAck", ack, 1, false);
                              }},
        command_guard_settings(c));
    control_ = std::make_unique<OperatorControl>(operator_settings(c));
    build_cameras();
    console_ = std::make_unique<Console>(
        io_, stdio_,
        Console::Hooks{[this](const OperatorCommand& cmd) { return execute(cmd, "console"); },
                       [this] { return status(); }, [this] { shutdown(); }});
}

Daemon::~Daemon() = default;

void Daemon::build_cameras() {
    const Config& c = opt_.config;
    std::function<double()> heading = [this] { return telemetry_heading_.load(); };
    if (sim_) heading = [sim = sim_.get()] { return sim->heading(); };
    const auto scene = make_rendered_scene(c.sim);
    for (const CameraConfig& cam : cameras_to_run(c, opt_.sim)) {
        const CameraBackend backend =
            cam.backend.value_or(opt_.sim ? CameraBackend::Sim : CameraBackend::Aravis);
        cameras_.push_back(make_camera(cam, backend, scene, heading));
        cameras_online_[cam.name] = false;
    }
}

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

void Daemon::start() {
    spdlog::info("firegimbal {} starting: tower {}, {} camera(s), storage {}", kVersion,
                 opt_.config.tower.name, cameras_.size(), opt_.config.storage.root);
    broker_->start();
    serial_->start();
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
            }});
    }
    arm_status_timer();
    console_->start();
    if (opt_.init) run_homing();  // holds capture until the sequence is done
    begin_capture();
}

void Daemon::begin_capture() {
    update_camera_hold();
    capture_->start(control_->mode(), control_->target());
    publish_status();
}

void Daemon::on_line(std::string_view line) {
    ++counters_.telemetry_lines;
    const TelemetryParse parsed = parse_telemetry(line);
    if (const auto* bad = std::get_if<TelemetryRejection>(&parsed)) {
        ++counters_.telemetry_rejected;
        if (log_limiter_.allow("telemetry", Clock::now())) {
            spdlog::warn("serial: telemetry line dropped: {} (total dropped: {})", bad->message,
                         counters_.telemetry_rejected);
        }
        return;
    }
    const auto& t = std::get<MotorTelemetry>(parsed);
    telemetry_heading_.store(t.hdg);
    capture_->on_telemetry(t);
}

void Daemon::on_serial_state(bool open, const std::string& reason) {
    serial_open_ = open;
    if (open) {
        spdlog::info("serial: {} open", serial_device_);
    } else {
        ++counters_.serial_reopens;
        record_error("serial: " + reason);
    }
    publish_status();
}

void Daemon::trigger_all(const TriggerTag& tag) {
    for (auto& cam : cameras_) {
        if (cam->online()) cam->trigger(tag);
    }
}

// Runs on the control thread; the frame was posted from a camera thread.
void Daemon::on_frame(Frame frame) {
    if (!frame.tag.keep || shutting_down_) return;  // settle frames are dropped here
    pool_->submit(std::move(frame));
    counters_.frames_dropped = pool_->frames_dropped();
}

void Daemon::on_camera_state(const std::string& camera, bool online, const std::string& reason) {
    cameras_online_[camera] = online;
    if (online) {
        spdlog::info("camera {}: online", camera);
    } else {
        record_error("camera " + camera + ": " + reason);
    }
    update_camera_hold();
    publish_status();
}

void Daemon::on_saved(const SavedFrame& s) {
    ++counters_.frames_saved;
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
    spdlog::debug("saved {} ({} bytes, heading {})", s.relative_path, s.bytes, e.heading);
    broker_->publish_event(e);
}

void Daemon::on_encode_failed(const std::string& camera, const std::string& error) {
    ++counters_.frames_failed;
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
    s.outbox_depth = broker_->outbox_depth();
    s.counters = counters_;
    s.counters.frames_dropped = pool_->frames_dropped();
    s.counters.events_published = broker_->events_published();
    s.counters.events_dropped = broker_->events_dropped();
    s.counters.commands_refused = commands_->refused();
    s.last_error = last_error_;
    s.uptime_s = std::chrono::duration<double>(Clock::now() - started_).count();
    s.broker = broker_->broker_state();
    s.outbox_bytes = broker_->outbox_bytes();
    s.motion = motion_status();
    return s;
}

void Daemon::publish_status() {
    if (broker_) broker_->publish_status(to_json(status()));
}

void Daemon::arm_status_timer() {
    status_timer_.expires_after(ms_from_s(opt_.config.mqtt.status_interval_s));
    status_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec) return;
        publish_status();
        arm_status_timer();
    });
}

// SIGINT/SIGTERM: stop capturing, let the encoder finish the frames being
// written, announce them, publish `offline`, exit 0.
void Daemon::shutdown() {
    if (shutting_down_) return;
    shutting_down_ = true;
    capture_->stop();
    homing_->cancel();
    console_->stop();
    status_timer_.cancel();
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
