#include "tools/bench_table/daemon_run.hpp"

#include <csignal>
#include <fstream>
#include <map>
#include <stdexcept>
#include <thread>

#include "core/cycle_timing.hpp"
#include "io/wall_clock.hpp"
#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"
#include "tests/support/tower_config.hpp"
#include "tests/support/tower_under_test.hpp"
#include "tools/bench_table/bench_report.hpp"  // fmt
#include "tools/bench_table/encoder_run.hpp"
#include "tools/bench_table/machine_info.hpp"
#include "tools/bench_table/pty_controller.hpp"
#include "tools/soak/soak_tower.hpp"

namespace fg::bench {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using fg::test::Json;
using SteadyClock = std::chrono::steady_clock;

namespace {

double since(SteadyClock::time_point t0) {
    return std::chrono::duration<double>(SteadyClock::now() - t0).count();
}

}  // namespace

// The daemon and its broker and probe, for one run. Its files go into dir.
struct Tower {
    explicit Tower(const fs::path& d) : dir(d) {
        fs::create_directories(dir);
        broker.start();
        probe.connect(broker.uri());
        probe.subscribe(fg::test::topic("#"));
    }
    fg::test::TowerConfig config(std::uint32_t w, std::uint32_t h) const {
        auto c = fg::test::TowerConfig::simulated(dir / "images", broker.uri());
        c.cameras(tower_camera_names(), static_cast<int>(w), static_cast<int>(h));
        return c;
    }
    void start(const fg::test::TowerConfig& c, bool sim) {
        fg::test::write_file(dir / "firegimbal.ini", c.ini());
        std::vector<std::string> argv{fg::test::bin_path("firegimbal"), "-c",
                                      (dir / "firegimbal.ini").string(), "--log-level", "debug"};
        if (sim) argv.push_back("--sim");
        started = SteadyClock::now();
        process = fg::test::Process::spawn(argv, log());
    }
    fs::path log() const { return dir / "firegimbal.log"; }
    [[noreturn]] void fail(const std::string& what) const {
        throw std::runtime_error(what + " (daemon log: " + log().string() + ")");
    }
    Json status() {
        probe.clear();
        const auto s = fg::test::wait_status(
            probe, [](const Json&) { return true; }, 40s);
        if (!s) fail("no Status within 40 s");
        return *s;
    }
    void stop() {
        process.signal(SIGTERM);
        const auto code = process.wait_exit(30s);
        if (code != 0) fail("the daemon did not exit 0 after SIGTERM");
    }

    fs::path dir;
    fg::test::Mosquitto broker;
    fg::test::MqttProbe probe;
    fg::test::Process process;
    SteadyClock::time_point started;
};

namespace {

std::vector<CycleTimingRecord> timings(const fs::path& log, std::int64_t from_us,
                                       std::int64_t to_us) {
    std::ifstream in(log);
    std::vector<CycleTimingRecord> out;
    std::string line;
    while (std::getline(in, line)) {
        const auto r = parse_cycle_timing(line);
        if (r && r->trigger_unix_us >= from_us && r->trigger_unix_us <= to_us) out.push_back(*r);
    }
    return out;
}

std::uint64_t counter(const Json& status, const char* name) {
    return status.at("counters").at(name).get<std::uint64_t>();
}

// The largest sum of queued frames' bytes in the Status messages received so far.
double queued_mib_max(const fg::test::MqttProbe& probe, std::uint32_t w, std::uint32_t h) {
    double worst = 0.0;
    for (const auto& m : probe.messages()) {
        if (m.topic != fg::test::topic("Status")) continue;
        const auto j = fg::test::json_of(m);
        if (!j || !j->contains("queue_depths")) continue;
        double bytes = 0.0;
        for (const auto& [camera, depth] : j->at("queue_depths").items())
            bytes += depth.get<double>() * w * h * (camera == "RGB" ? 3.0 : 1.0);
        worst = std::max(worst, bytes / (1024.0 * 1024.0));
    }
    return worst;
}

// RSS once a second for `seconds`.
void sample_rss(Tower& t, double seconds, std::vector<soak::Sample>& out) {
    const auto end = SteadyClock::now() + std::chrono::duration_cast<SteadyClock::duration>(
                                              std::chrono::duration<double>(seconds));
    auto next = SteadyClock::now();
    while (SteadyClock::now() < end) {
        if (const auto rss = soak::rss_mib(t.process.pid()))
            out.push_back({since(t.started), *rss});
        next += 1s;
        std::this_thread::sleep_until(std::min(next, end));
        if (!t.process.running()) t.fail("the daemon exited during the run");
    }
}

// Waits until no file under root has appeared or gone for `quiet` (nothing in flight).
bool storage_quiet(const fs::path& root, std::chrono::milliseconds quiet,
                   std::chrono::milliseconds timeout) {
    auto count = [&] {
        std::size_t n = 0;
        std::error_code ec;
        for (auto it = fs::recursive_directory_iterator(root, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            ++n;
        return n;
    };
    std::size_t last = count();
    auto changed = SteadyClock::now();
    return fg::test::wait_until(
        [&] {
            const std::size_t n = count();
            if (n != last) {
                last = n;
                changed = SteadyClock::now();
            }
            return SteadyClock::now() - changed >= quiet;
        },
        timeout);
}

}  // namespace

ThroughputSession::ThroughputSession(std::uint32_t width, std::uint32_t height, int telemetry_hz,
                                     const fs::path& dir)
    : tower_(std::make_unique<Tower>(dir)), width_(width), height_(height) {
    auto c = tower_->config(width, height);
    // Pointed and still, a cycle reuses the rest ([motion] reuse_rest) and triggers at
    // once on a still line up to rest_line_max_age_ms old, else on the next line.
    c.set("sim", "telemetry_hz", static_cast<long long>(telemetry_hz));
    c.set("capture", "control_code", 1LL).set("capture", "target_heading", kHeadingDeg);
    // The simulated gimbal starts where it is pointed: start-up measures the daemon, not
    // the simulated motor's travel from 0 (0.9 s at the tests' 180 deg/s).
    c.set("sim", "start_heading_deg", kHeadingDeg);
    // Issue 12's run: back to back, no settle frames, and no spacing between triggers (the
    // tests' tower spaces them 50 ms apart; with settle_frames 0 there is one trigger per
    // cycle, so it is said here rather than relied on).
    c.set("capture", "interval_s", 0LL).set("capture", "settle_frames", 0LL);
    c.set("capture", "trigger_spacing_ms", 0LL);
    tower_->start(c, true);
    if (!fg::test::wait_event(
            tower_->probe, [](const Json&) { return true; }, 60s))
        tower_->fail("no CamEvent within 60 s of the start");
    r_.startup_s = since(tower_->started);
}

ThroughputSession::~ThroughputSession() = default;

void ThroughputSession::window(double warmup_s, double measure_s) {
    Tower& t = *tower_;
    if (paused_) {
        const auto ack = fg::test::send_command(
            t.probe, fmt("{\"cmd\":\"point\",\"heading\":%.1f}", kHeadingDeg));
        if (!ack || ack->payload.find("\"ok\":true") == std::string::npos)
            t.fail("point (resume) refused");
        paused_ = false;
    }
    sample_rss(t, warmup_s, r_.rss_mib);
    const Json s0 = t.status();
    const std::int64_t from_us = unix_now_us();
    const auto cpu0 = cpu_seconds(t.process.pid());
    const auto threads0 = thread_cpu_seconds(t.process.pid());
    sample_rss(t, measure_s, r_.rss_mib);
    windows_.emplace_back(from_us, unix_now_us());
    const auto cpu1 = cpu_seconds(t.process.pid());
    if (!cpu0 || !cpu1) t.fail("cannot read the daemon's /proc/<pid>/stat");
    r_.cpu_s += *cpu1 - *cpu0;
    for (const auto& [name, seconds] : thread_cpu_seconds(t.process.pid())) {
        const auto before = threads0.find(name);
        r_.thread_cpu_s[name] += seconds - (before == threads0.end() ? 0.0 : before->second);
    }
    r_.queued_mib_max = std::max(r_.queued_mib_max, queued_mib_max(t.probe, width_, height_));
    const Json s1 = t.status();
    const double seconds = s1.at("uptime_s").get<double>() - s0.at("uptime_s").get<double>();
    const std::uint64_t saved = counter(s1, "frames_saved") - counter(s0, "frames_saved");
    r_.seconds += seconds;
    r_.saved += saved;
    r_.dropped += counter(s1, "frames_dropped") - counter(s0, "frames_dropped");
    r_.dropped_total = counter(s1, "frames_dropped");
    r_.backlog_waits += counter(s1, "backlog_waits") - counter(s0, "backlog_waits");
    r_.window_fps.push_back(seconds > 0 ? static_cast<double>(saved) / seconds : 0.0);
    r_.frames_per_s = r_.seconds > 0 ? static_cast<double>(r_.saved) / r_.seconds : 0.0;
    if (counter(s1, "frames_failed") > 0) t.fail("frames failed to save");
}

void ThroughputSession::pause() {
    // A fresh id each time: the daemon answers a repeated id without running it again.
    const auto ack =
        fg::test::send_command(tower_->probe, fmt("{\"cmd\":\"pause\",\"id\":\"bench-pause-%.0f\"}",
                                                  static_cast<double>(windows_.size())));
    if (!ack || ack->payload.find("\"ok\":true") == std::string::npos)
        tower_->fail("pause refused");
    if (!storage_quiet(tower_->dir / "images", 2s, 60s))
        tower_->fail("frames still saved 60 s after pause");
    paused_ = true;
}

ThroughputResult ThroughputSession::finish() {
    tower_->stop();
    for (const auto& [from_us, to_us] : windows_) {
        const auto recs = timings(tower_->log(), from_us, to_us);
        for (std::size_t i = 0; i < recs.size(); ++i) {
            r_.overhead_ms.push_back(recs[i].overhead_ms);
            if (i > 0 && recs[i].cycle == recs[i - 1].cycle + 1)
                r_.cycle_period_ms.push_back(
                    static_cast<double>(recs[i].trigger_unix_us - recs[i - 1].trigger_unix_us) /
                    1e3);
        }
    }
    return r_;
}

ReactionResult run_reaction(const RunLengths& len, std::uint32_t width, std::uint32_t height,
                            const fs::path& dir) {
    // 20 lines/s, the simulator's default rate; 200 ms "moving" > stop_delay_ms (100) and
    // holds 4 lines >= stable_samples (3).
    PtyController controller(kHeadingDeg, 50ms, 200ms);
    Tower t(dir);
    auto c = t.config(width, height);
    for (const auto& name : tower_camera_names())
        c.set("camera." + name, "backend", "sim");
    c.set("serial", "device", controller.device());
    c.remove("mqtt", "status_interval_s");  // the default: idle is measured as deployed
    t.start(c, false);
    if (!fg::test::wait_event(
            t.probe, [](const Json&) { return true; }, 60s))
        t.fail("no CamEvent within 60 s of the start");
    const std::int64_t from_us = unix_now_us();
    std::this_thread::sleep_for(std::chrono::duration<double>(len.reaction_s));
    const std::int64_t to_us = unix_now_us();
    const auto ack = fg::test::send_command(t.probe, R"({"cmd":"pause","id":"bench"})");
    if (!ack || ack->payload.find("\"ok\":true") == std::string::npos) t.fail("pause refused");
    if (!storage_quiet(dir / "images", 2s, 60s)) t.fail("frames still saved 60 s after pause");
    ReactionResult r;
    const auto cpu0 = cpu_seconds(t.process.pid());
    const auto t0 = SteadyClock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(len.idle_s));
    const auto cpu1 = cpu_seconds(t.process.pid());
    r.idle_seconds = since(t0);
    if (!cpu0 || !cpu1) t.fail("cannot read the daemon's /proc/<pid>/stat");
    r.idle_cpu_percent = (*cpu1 - *cpu0) / r.idle_seconds * 100.0;
    t.stop();
    std::vector<std::int64_t> triggers;
    for (const auto& rec : timings(t.log(), from_us, to_us)) {
        triggers.push_back(rec.trigger_unix_us);
        r.in_daemon_ms.push_back(rec.reaction_ms);
    }
    r.reaction_ms = reaction_latencies_ms(controller.stationary_writes(), triggers);
    return r;
}

}  // namespace fg::bench
