// Daemon construction: one builder per part, in the order the parts depend on
// each other. The configuration was checked before (app/startup_check), so a
// builder only turns it into settings (app/component_settings) and wires the
// part's callbacks; every callback here runs on the control thread unless it
// says otherwise.

#include <boost/asio/post.hpp>
#include <cerrno>
#include <csignal>
#include <filesystem>

#include "app/component_settings.hpp"
#include "app/daemon.hpp"
#include "app/panorama_settings.hpp"
#include "app/rendered_scene.hpp"
#include "core/backlog_wait.hpp"
#include "core/config_check.hpp"
#include "core/sweep_plan_config.hpp"
#include "io/camera/camera_factory.hpp"
#include "io/stored_file.hpp"

namespace fg {

Daemon::Daemon(DaemonOptions options)
    : opt_(std::move(options)),
      signals_(io_, SIGINT, SIGTERM),
      status_timer_(io_),
      retention_timer_(io_),
      started_(Clock::now()),
      log_limiter_(std::chrono::minutes(1), 256),
      hup_(io_, SIGHUP),
      clock_timer_(io_),
      clock_settings_(clock_settings(opt_.config)) {
    create_storage_root();
    lock_instance();  // before anything touches the root: temp files, journal, images
    if (opt_.sim) sim_ = std::make_unique<SimTower>(opt_.config);
    build_serial();
    build_capture();
    build_storage();
    build_encoder_pool();
    build_broker();
    control_ = std::make_unique<OperatorControl>(operator_settings(opt_.config));
    build_cameras();
    build_console();
    build_service();
}

// startup_check found the root creatable; creating it can still fail (a full
// disk, a race), and that is a configuration error too.
void Daemon::create_storage_root() {
    const std::string& root = opt_.config.storage.root;
    std::error_code ec;
    std::filesystem::create_directories(root, ec);
    if (ec)
        throw ConfigError("[storage] root = '" + root + "': cannot create (" + ec.message() + ")");
}

void Daemon::build_serial() {
    serial_device_ = sim_ ? sim_->device_path() : opt_.config.serial.device;
    serial_ = std::make_unique<SerialLink>(
        io_, serial_settings(opt_.config, serial_device_),
        SerialLink::Handlers{[this](std::string_view l) { on_line(l); },
                             [this](bool open, const std::string& r) { on_serial_state(open, r); },
                             [this] { on_overlong_line(); }});
}

void Daemon::build_capture() {
    const Config& c = opt_.config;
    auto send = [this](const std::string& line) { return serial_->send(line); };
    capture_ = std::make_unique<CaptureDriver>(
        io_, cycle_settings(c), health_settings(c),
        CaptureDriver::Hooks{send, [this](const TriggerTag& t) { return trigger_all(t); },
                             [this](std::uint64_t) { ++counters_.cycles_completed; },
                             [this](std::uint64_t cycle, const std::string& reason) {
                                 ++counters_.cycles_aborted;
                                 record_error("cycle " + std::to_string(cycle) + ": " + reason);
                             },
                             [this] { on_resumed_sweep(); },
                             [this](const HealthEvent& e) { on_health(e); },
                             [this] { run_homing(); },
                             [this, depth = static_cast<std::size_t>(c.storage.queue_depth)] {
                                 return pool_ && backlog_over_mark(pool_->queue_depths(), depth);
                             }});
    capture_->set_rehome_on_recovery(c.health.rehome_on_recovery);
    homing_ = std::make_unique<Homing>(io_, ms_from_seconds(c.homing.wait_s), send);
    homing_->set_on_progress([this] { publish_status(); });
}

void Daemon::build_encoder_pool() {
    if (opt_.display) display_ = std::make_unique<FrameDisplay>();
    // Threads: on_started runs on an encoder worker; offer() only shrinks the frame, and
    // the queue that just shrank may let a cycle waiting for the encoders start.
    auto on_started = [this, d = display_.get()](const Frame& f) {
        if (d) d->offer(f);
        boost::asio::post(io_, [this] { capture_->on_encoder_progress(); });
    };
    // Threads: every handler runs on an encoder worker; they only post, or call the
    // thread-safe retention (which deletes on this worker, not on the control thread).
    StorageRetention* retention = retention_.get();
    storage_root_ = opt_.config.storage.root;
    hash_saved_files_ = opt_.config.delivery.mode == DeliveryMode::Full;
    preview_ =
        std::make_unique<PreviewEncoder>(opt_.config.tower.name, preview_settings(opt_.config));
    panorama_ =
        std::make_unique<PanoramaMaker>(opt_.config.storage.root, panorama_settings(opt_.config));
    pool_ = std::make_unique<EncoderPool>(
        encoder_pool_settings(opt_.config, opt_.demo ? opt_.demo_file : std::string()),
        EncoderPool::Handlers{
            [this, retention](const SavedFrame& s) {
                retention->saved(s.camera, s.unix_ms, s.bytes);
                boost::asio::post(io_, [this, s] { on_saved(s); });
            },
            [this](const std::string& cam, const std::string& err) {
                boost::asio::post(io_, [this, cam, err] { on_encode_failed(cam, err); });
            },
            on_started, [retention](std::uint64_t bytes) { retention->make_room(bytes); },
            [this, retention](std::uint64_t bytes, int err) {
                retention->abandoned(bytes);
                if (err == ENOSPC || err == EDQUOT)
                    boost::asio::post(io_, [this, bytes] { on_disk_full(bytes); });
                if (err == EROFS) boost::asio::post(io_, [this] { on_storage_read_only(); });
            },
            // After the full file is saved, before it is reported: the CamEvent says
            // whether a preview exists (docs/delivery.md, "Order"). Then the frame's
            // panorama tile; a lap it completes is composed and saved here, on the worker.
            [this, p = preview_.get(), pano = panorama_.get()](const Frame& f, SavedFrame& s) {
                p->attach(f, s);
                if (hash_saved_files_.load()) hash_saved_file(s);
                if (auto made = pano->offer(f, s))
                    boost::asio::post(io_, [this, m = std::move(*made)] { on_panorama(m); });
            }});
}

// On an encoder worker, with the file just written (in the page cache): its SHA-256 for the
// chunks of full delivery, so the control thread never reads a whole file.
void Daemon::hash_saved_file(SavedFrame& s) const {
    auto opened = open_stored_file(storage_root_, s.relative_path);
    if (auto* error = std::get_if<std::string>(&opened)) {
        s.sha256_error = *error;
        return;
    }
    StoredRead hash = sha256_of_stored(std::get<StoredFile>(opened));
    s.sha256 = std::move(hash.bytes);
    s.sha256_error = std::move(hash.error);
}

void Daemon::build_broker() {
    broker_ = std::make_unique<BrokerSession>(
        io_, opt_.config,
        BrokerSession::Hooks{
            [this](const std::string& leaf, const std::string& p, bool r) {
                on_control(leaf, p, r);
            },
            [this](bool up, const std::string& reason) { on_broker(up, reason); },
            [this](const std::string& error) { record_error(error); },
            [this](const std::string& file, bool in_outbox) { set_undelivered(file, in_outbox); },
            [this](const std::string& file, bool pending) { set_undelivered(file, pending); }},
        paho_link_factory(io_));
    commands_ = std::make_unique<CommandHandler>(
        CommandHandler::Hooks{[this](const OperatorCommand& cmd, const std::string& source) {
                                  return execute(cmd, source);
                              },
                              [this](const std::string& ack) {
                                  broker_->publish_direct("CommandAck", ack, 1, false);
                              }},
        command_guard_settings(opt_.config));
}

void Daemon::build_cameras() {
    const Config& c = opt_.config;
    // Threads: the heading source is called on camera threads; both read atomics.
    std::function<double()> heading = [this] { return telemetry_heading_.load(); };
    if (sim_) heading = [sim = sim_.get()] { return sim->heading(); };
    const auto scene = make_rendered_scene(c.sim);
    for (const CameraConfig& cam : cameras_to_run(c, opt_.sim)) {
        const CameraBackend backend = effective_backend(cam, RunContext{.sim = opt_.sim});
        cameras_.push_back(
            make_camera(cam, backend, scene, heading, sim_ ? sim_->camera_power() : nullptr));
        cameras_online_[cam.name] = false;
    }
}

// systemd (Type=notify): READY once the serial link and every camera answered once.
void Daemon::build_service() {
    notifier_ = SystemdNotifier::from_environment();
    ServiceReporter::Settings s;
    s.enabled = notifier_.active();
    s.parts.push_back("serial");
    for (const auto& cam : cameras_)
        s.parts.push_back("camera " + cam->name());
    s.status_interval = ms_from_seconds(opt_.config.mqtt.status_interval_s);
    if (const auto usec = notifier_.watchdog_interval())
        s.watchdog_interval = std::chrono::duration_cast<Millis>(*usec);
    service_ = std::make_unique<ServiceReporter>(
        io_, std::move(s),
        ServiceReporter::Hooks{[this](const std::string& a) { return notifier_.notify(a); },
                               [this] { return status(); },
                               [this] {
                                   std::size_t waiting = 0;
                                   for (const auto& [cam, depth] : pool_->queue_depths())
                                       waiting += depth;
                                   return waiting;
                               }});
    hang_hook_ = std::make_unique<LoopHangHook>(io_);
}

void Daemon::build_console() {
    console_ = std::make_unique<Console>(
        io_, stdio_,
        Console::Hooks{[this](const OperatorCommand& cmd) { return execute(cmd, "console"); },
                       [this] { return status(); }, [this] { shutdown(); }});
}

}  // namespace fg
