#include "core/metrics_format.hpp"

#include <charconv>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace fg {

namespace {

// Label values escape \, " and newline (exposition format 0.0.4).
std::string escape(const std::string& v) {
    std::string out;
    for (char c : v) {
        if (c == '\\' || c == '"') out += '\\';
        if (c == '\n') {
            out += "\\n";
            continue;
        }
        out += c;
    }
    return out;
}

// Shortest text that reads back as the same double (as Status's JSON prints it).
std::string number(double v) {
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, res.ptr);
}

class Writer {
  public:
    explicit Writer(const std::string& tower) : tower_("tower=\"" + escape(tower) + "\"") {}

    /// One family: `firegimbal_<name>`, its help and type, one sample per label value.
    void family(const std::string& name, const char* type, const std::string& help,
                const std::vector<std::pair<std::string, double>>& samples,
                const std::string& label = {}) {
        const std::string full = "firegimbal_" + name;
        out_ += "# HELP " + full + " " + help + "\n# TYPE " + full + " " + type + "\n";
        for (const auto& [value_label, value] : samples) {
            std::string labels = tower_;
            if (!label.empty()) labels += "," + label + "=\"" + escape(value_label) + "\"";
            out_ += full + "{" + labels + "} " + number(value) + "\n";
        }
    }
    void counter(const std::string& name, const std::string& help, double v) {
        family(name + "_total", "counter", help, {{"", v}});
    }
    void gauge(const std::string& name, const std::string& help, double v) {
        family(name, "gauge", help, {{"", v}});
    }
    std::string take() { return std::move(out_); }

  private:
    std::string tower_;
    std::string out_;
};

void add_counters(const Counters& c, Writer& w) {
    const std::pair<const char*, std::pair<std::uint64_t, const char*>> rows[] = {
        {"telemetry_lines", {c.telemetry_lines, "valid telemetry lines received"}},
        {"telemetry_rejected", {c.telemetry_rejected, "telemetry lines dropped as malformed"}},
        {"frames_saved", {c.frames_saved, "images written to disk"}},
        {"frames_dropped", {c.frames_dropped, "frames dropped from a full encoder queue"}},
        {"frames_failed", {c.frames_failed, "frames that could not be encoded or written"}},
        {"events_published", {c.events_published, "CamEvents acknowledged by the broker"}},
        {"events_dropped", {c.events_dropped, "CamEvents dropped from a full outbox"}},
        {"cycles_completed", {c.cycles_completed, "capture cycles completed"}},
        {"cycles_aborted", {c.cycles_aborted, "capture cycles aborted"}},
        {"serial_reopens", {c.serial_reopens, "serial port opens after the first"}},
        {"commands_refused", {c.commands_refused, "Command payloads refused before running"}},
        {"journal_records_skipped",
         {c.journal_records_skipped, "damaged outbox journal stretches skipped at start-up"}},
        {"serial_commands_dropped",
         {c.serial_commands_dropped, "motor commands not sent: serial port closed"}},
        {"backlog_waits", {c.backlog_waits, "capture cycles that waited for the encoder queues"}},
        {"backlog_waits_expired",
         {c.backlog_waits_expired, "backlog waits that ran out at backlog_wait_s"}},
        {"images_deleted", {c.images_deleted, "images deleted by storage retention"}},
        {"bytes_deleted", {c.bytes_deleted, "bytes of images deleted by storage retention"}},
        {"undelivered_deleted",
         {c.undelivered_deleted, "images retention deleted before their CamEvent was delivered"}},
        {"previews_sent", {c.previews_sent, "previews handed to the broker link"}},
        {"previews_failed", {c.previews_failed, "previews not made or not sent"}},
        {"chunks_sent", {c.chunks_sent, "image chunks the broker acknowledged"}},
        {"chunk_bytes_sent", {c.chunk_bytes_sent, "image bytes in acknowledged chunks"}},
        {"images_sent", {c.images_sent, "images whose last queued chunk was acknowledged"}},
        {"chunks_failed", {c.chunks_failed, "image chunks dropped: file gone or unreadable"}},
        {"panoramas_saved", {c.panoramas_saved, "panoramas saved under the storage root"}},
        {"panoramas_failed",
         {c.panoramas_failed, "panorama tiles or strips not made or saved, or not published"}},
    };
    for (const auto& [name, row] : rows)
        w.counter(name, row.second, static_cast<double>(row.first));
    // Status counts milliseconds; Prometheus wants base units (promtool refuses "_ms").
    w.counter("backlog_wait_seconds", "time capture cycles waited for the encoder queues",
              static_cast<double>(c.backlog_wait_ms) / 1000.0);
}

template <class F>
std::vector<std::pair<std::string, double>> per_camera(const StatusReport& s, F value) {
    std::vector<std::pair<std::string, double>> v;
    for (const auto& [name, c] : s.camera_counters)
        v.emplace_back(name, static_cast<double>(value(c)));
    return v;
}

void add_cameras(const StatusReport& s, Writer& w) {
    std::vector<std::pair<std::string, double>> online;
    for (const auto& [name, up] : s.cameras_online)
        online.emplace_back(name, up ? 1.0 : 0.0);
    w.family("camera_online", "gauge", "1 while the camera is online", online, "camera");
    std::vector<std::pair<std::string, double>> queued;
    for (const auto& [name, depth] : s.queue_depths)
        queued.emplace_back(name, static_cast<double>(depth));
    w.family("queue_depth_frames", "gauge", "frames waiting for the encoder", queued, "camera");
    using C = CameraCounters;
    w.family("camera_frames_delivered_total", "counter", "kept frames handed to the encoder",
             per_camera(s, [](const C& c) { return c.frames_delivered; }), "camera");
    w.family("camera_triggers_dropped_total", "counter", "triggers refused by the camera",
             per_camera(s, [](const C& c) { return c.triggers_dropped; }), "camera");
    w.family("camera_frame_timeouts_total", "counter", "triggers with no frame in time",
             per_camera(s, [](const C& c) { return c.frame_timeouts; }), "camera");
    w.family("camera_frames_failed_total", "counter", "kept frames given up after every retry",
             per_camera(s, [](const C& c) { return c.frames_failed; }), "camera");
    w.family("camera_reopens_total", "counter", "camera opens after it was lost",
             per_camera(s, [](const C& c) { return c.reopens; }), "camera");
}

void add_state(const StatusReport& s, Writer& w) {
    auto flag = [](bool b) { return b ? 1.0 : 0.0; };
    w.gauge("uptime_seconds", "seconds since the daemon started", s.uptime_s);
    w.gauge("serial_open", "1 while the motor controller's serial port is open",
            flag(s.serial_open));
    w.gauge("broker_connected", "1 while connected to the MQTT broker", flag(s.broker.connected));
    w.counter("broker_failed_connects", "failed broker connect attempts",
              static_cast<double>(s.broker.failed_connects));
    w.counter("broker_reconnects", "broker connects after the first",
              static_cast<double>(s.broker.reconnects));
    w.gauge("outbox_events", "CamEvents waiting for the broker",
            static_cast<double>(s.outbox_depth));
    w.gauge("image_backlog", "image chunks waiting for the broker",
            static_cast<double>(s.image_backlog));
    w.gauge("outbox_bytes", "bytes of CamEvent JSON waiting for the broker",
            static_cast<double>(s.outbox_bytes));
    w.gauge("capture_held", "1 while capture is held (homing, fault, clock, no camera)",
            flag(!s.motion.capture_held.empty()));
    w.gauge("position_trusted", "1 while the gimbal's position is trusted",
            flag(s.motion.position_trusted));
    w.gauge("motor_faults", "active motor controller faults",
            static_cast<double>(s.motion.faults.size()));
    w.gauge("clock_trusted", "1 while the wall clock is trusted ([clock])",
            flag(s.live.clock.trusted));
    w.gauge("restart_needed", "1 when a reloaded config file changed keys only a restart applies",
            flag(!s.live.reload.restart_needed.empty()));
    w.counter("reloads", "SIGHUP reloads accepted", static_cast<double>(s.live.reload.reloads));
    w.counter("reload_failures", "SIGHUP reloads rejected (invalid file)",
              static_cast<double>(s.live.reload.failures));
}

void add_telemetry(const StatusReport& s, Writer& w) {
    if (!s.telemetry) return;  // no sample rather than a made-up value
    const MotorTelemetry& t = *s.telemetry;
    w.gauge("heading_degrees", "gimbal heading from the last telemetry line", t.hdg);
    w.gauge("temperature_celsius", "controller temperature", t.temp);
    w.gauge("humidity_percent", "controller humidity", t.humid);
    w.gauge("fan_pwm", "controller fan duty", static_cast<double>(t.fan_pwm));
    w.gauge("position_error_counts", "|Xerr| from the last telemetry line",
            std::fabs(static_cast<double>(t.Xerr)));
}

}  // namespace

std::string prometheus_text(const StatusReport& s) {
    Writer w(s.tower);
    w.family("info", "gauge", "always 1; the version is a label", {{s.version, 1.0}}, "version");
    add_counters(s.counters, w);
    add_cameras(s, w);
    add_state(s, w);
    add_telemetry(s, w);
    return w.take();
}

}  // namespace fg
