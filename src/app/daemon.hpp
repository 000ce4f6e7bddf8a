#pragma once
// The tower daemon: wires the serial link, the capture cycle, the cameras,
// the encoder pool and the broker session onto ONE io_context thread that
// owns all live state. Library callbacks (cameras, encoder workers, Paho) are
// posted onto it; nothing polls, the thread sleeps until something happens.
//
// Error policy: start-up errors throw (ConfigError -> exit 78); at run time
// nothing throws out of a handler: failures become counters, Status fields
// and rate-limited log lines, and everything else keeps working.

#include <atomic>
#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/broker_session.hpp"
#include "app/capture_driver.hpp"
#include "app/command_handler.hpp"
#include "app/config_source.hpp"
#include "app/console.hpp"
#include "app/display.hpp"
#include "app/homing.hpp"
#include "app/loop_hang_hook.hpp"
#include "app/loop_lag_probe.hpp"
#include "app/service_reporter.hpp"
#include "app/sim_tower.hpp"
#include "core/clock_trust.hpp"
#include "core/config.hpp"
#include "core/file_naming.hpp"
#include "core/messages.hpp"
#include "core/operator_command.hpp"
#include "core/operator_control.hpp"
#include "core/pending_files.hpp"
#include "core/rate_limiter.hpp"
#include "io/camera/camera.hpp"
#include "io/encoder_pool.hpp"
#include "io/instance_lock.hpp"
#include "io/panorama_maker.hpp"
#include "io/preview_encoder.hpp"
#include "io/saved_file_scan.hpp"
#include "io/serial_link.hpp"
#include "io/storage_retention.hpp"
#include "io/systemd_notifier.hpp"

namespace fg {

struct DaemonOptions {
    Config config;
    bool sim = false;
    bool init = false;
    bool demo = false;
    std::string demo_file;          ///< --demo: the image written instead of encoding
    std::uint32_t demo_width = 0;   ///< --demo: demo_file's displayed size, sent in CamEvents
    std::uint32_t demo_height = 0;  ///< (0: the frame's size)
    bool display = false;           ///< --display: a window shows each saved frame
    /// SIGHUP: reads and checks the configuration again (app/config_source); empty: no reload.
    std::function<CheckedConfig()> reload;
};

class Daemon {
  public:
    /// Builds every component from a configuration that passed app/startup_check;
    /// throws ConfigError for what still cannot start (a folder that cannot be made).
    explicit Daemon(DaemonOptions options);
    ~Daemon();
    /// Runs until SIGINT/SIGTERM; returns the process exit code.
    int run();
    /// Carries out an operator command from any source (MQTT, console);
    /// control thread only. `source` names it in the log ("mqtt", "console").
    CommandResult execute(const OperatorCommand& command, const std::string& source);
    /// The Status report as published (also the console's `status`); control thread only.
    StatusReport status() const;

  private:
    // Construction, one builder per part (app/daemon_build.cpp).
    void create_storage_root();
    // Storage retention, a full disk and the instance locks (app/daemon_storage.cpp).
    void lock_instance();
    void build_storage();
    void check_serial_claimed();
    void on_disk_full(std::uint64_t bytes);
    void on_storage_swept(const StorageStats& stats);
    void on_storage_read_only();
    void check_storage_root();
    void arm_retention_timer();
    void build_serial();
    void build_capture();
    void build_encoder_pool();
    void build_broker();
    void build_cameras();
    void build_console();
    void build_service();
    void make_control_thread_realtime();
    void start();
    void begin_capture();
    void on_line(std::string_view line);
    void on_serial_state(bool open, const std::string& reason);
    void on_overlong_line();
    /// The names of the cameras that took the trigger.
    std::vector<std::string> trigger_all(const TriggerTag& tag);
    void on_frame(Frame frame);
    void on_camera_state(const std::string& camera, bool online, const std::string& reason);
    void on_saved(const SavedFrame& saved);
    /// [delivery] mode = preview: publishes the frame's preview; true when it was sent.
    bool send_preview(const SavedFrame& saved);
    void on_encode_failed(const std::string& camera, const std::string& error);
    /// Issue 14: a panorama an encoder worker made (app/daemon_panorama.cpp).
    void on_panorama(const MadePanorama& made);
    void on_control(const std::string& leaf, const std::string& payload, bool retained);
    /// Carries out what the operator policy decided.
    CommandResult apply(const ControlAction& action);
    CommandResult run_command(const op::Point& c);
    CommandResult run_command(const op::Sweep& c);
    CommandResult run_command(const op::Pause& c);
    CommandResult run_command(const op::Capture& c);
    CommandResult run_command(const op::Init& c);
    CommandResult run_command(const op::Raw& c);
    CommandResult run_command(const op::Fetch& c);
    CommandResult run_command(const op::Files& c);
    void hash_saved_file(SavedFrame& s) const;
    void send_image(const SavedFrame& s);
    void set_undelivered(const std::string& file, bool undelivered);
    /// The error when homing cannot start (the serial port is closed).
    std::optional<std::string> run_homing();
    void update_camera_hold();
    void on_resumed_sweep();
    void on_health(const HealthEvent& e);
    MotionStatus motion_status() const;
    void on_broker(bool connected, const std::string& reason);
    void record_error(const std::string& message);
    void publish_status();
    void arm_status_timer();
    void shutdown();
    // Issue 10 items 5-7 (app/daemon_live.cpp): clock trust and names, SIGHUP, metrics.
    void start_live();
    /// Re-reads the clock; a changed trust is logged and its hold update posted.
    const ClockTrust& check_clock();
    void arm_clock_timer();
    /// The kept trigger's per-camera tag: a never-repeating name, the clock's trust.
    TriggerTag name_kept(const TriggerTag& tag, const std::string& camera);
    void wait_for_hup();
    void reload_config();
    void apply_live(const Config& next);
    void write_metrics(const StatusReport& s);

    ConsoleStdio stdio_ = Console::probe_stdio();  ///< first: before anything opens a file
    DaemonOptions opt_;
    /// One daemon per storage root and outbox folder: taken first, released last.
    std::vector<InstanceLock> locks_;
    boost::asio::io_context io_;
    boost::asio::signal_set signals_;
    boost::asio::steady_timer status_timer_;
    boost::asio::steady_timer retention_timer_;
    TimePoint started_;

    std::unique_ptr<SimTower> sim_;
    std::atomic<double> telemetry_heading_{0.0};  // for sim cameras on an external sim
    std::unique_ptr<SerialLink> serial_;
    std::unique_ptr<CaptureDriver> capture_;
    std::unique_ptr<Homing> homing_;
    std::vector<std::unique_ptr<Camera>> cameras_;
    std::map<std::string, bool> cameras_online_;
    /// The start-up listing of the root: the reconcile and the retention index use it once.
    std::map<std::string, std::vector<ListedFile>> startup_scan_;
    std::unique_ptr<StorageRetention> retention_;  // before pool_: its workers call it
    /// Set by a write that failed for want of space (the bytes it needed): capture is held
    /// until a sweep sees room again. Control thread.
    std::optional<std::uint64_t> disk_full_;
    /// Set by a write that failed with EROFS: capture is held until a sweep finds the
    /// filesystem writable again. Control thread.
    bool read_only_ = false;
    int sweeps_while_read_only_ = 0;
    bool storage_checked_ = false;             ///< the first sweep (the min_free warning) is done
    std::unique_ptr<FrameDisplay> display_;    // --display; before pool_: outlives its workers
    std::unique_ptr<PreviewEncoder> preview_;  // issue 14; before pool_: its workers call it
    /// [delivery] mode = full: the encoder workers hash each saved file for its chunks.
    std::atomic<bool> hash_saved_files_{false};
    std::filesystem::path storage_root_;  ///< [storage] root (restart-only): workers read it
    /// Files whose CamEvent or image chunks are still to be delivered (retention keeps
    /// such files longest while either is).
    PendingFiles pending_files_;
    std::unique_ptr<PanoramaMaker> panorama_;  // issue 14; before pool_: its workers call it
    std::unique_ptr<EncoderPool> pool_;
    std::unique_ptr<BrokerSession> broker_;
    std::unique_ptr<CommandHandler> commands_;  ///< the JSON Command topic
    std::unique_ptr<Console> console_;          ///< stdin commands, when stdin is a tty/pipe
    SystemdNotifier notifier_;                  ///< NOTIFY_SOCKET (inactive when unset)
    std::unique_ptr<ServiceReporter> service_;  ///< READY/STATUS/WATCHDOG/STOPPING for systemd
    std::unique_ptr<LoopHangHook> hang_hook_;   ///< test only (app/loop_hang_hook.hpp)
    LoopLagProbe loop_lag_{io_};                ///< Status `loop`: timer lateness

    /// The operator's standing orders (mode, target, pause, homing): core policy.
    std::unique_ptr<OperatorControl> control_;
    bool serial_open_ = false;
    std::string serial_device_;
    Counters counters_;
    std::string last_error_;
    KeyedRateLimiter log_limiter_;
    bool shutting_down_ = false;
    // Issue 10 items 5-7.
    boost::asio::signal_set hup_;
    boost::asio::steady_timer clock_timer_;
    ClockSettings clock_settings_;
    FileNamer namer_;
    LiveStatus live_;
};

}  // namespace fg
