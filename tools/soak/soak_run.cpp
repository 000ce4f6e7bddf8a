#include "tools/soak/soak_run.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <iostream>
#include <thread>

#include "tests/support/mosquitto.hpp"
#include "tests/support/private_tmpfs.hpp"
#include "tests/support/process.hpp"
#include "tests/support/tower_config.hpp"
#include "tools/soak/broker_gate.hpp"
#include "tools/soak/image_ledger.hpp"
#include "tools/soak/soak_subscriber.hpp"
#include "tools/soak/soak_tower.hpp"

namespace fg::soak {

using namespace std::chrono_literals;
using std::chrono::milliseconds;
namespace fs = std::filesystem;

namespace {

constexpr const char* kTower = "T01";
constexpr int kKeepaliveS = 5;  // the smallest [mqtt] keepalive_s: a freeze is seen soonest
// A frozen link is noticed after about 2.6 x keepalive (docs/configuration.md).
constexpr milliseconds kFreezeBase{kKeepaliveS * 2600};
const FlatRule kRssRule{15.0, 15, 4.0, 3.0};  // MiB
const FlatRule kFdRule{15.0, 15, 3.0, 3.0};

std::vector<std::string> camera_names(int n) {
    static const std::vector<std::string> names{"RGB",  "NIR",  "ACR",  "CAM4",
                                                "CAM5", "CAM6", "CAM7", "CAM8"};
    return {names.begin(), names.begin() + n};
}

UnixMs wall_ms() {
    return std::chrono::duration_cast<milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

void say(const std::string& line) {
    std::cout << "fg-soak: " << line << std::endl;
}

}  // namespace

struct SoakRun::Parts {
    fg::test::TempDir dir{"fg-soak"};
    fg::test::Tmpfs disk;
    fg::test::Mosquitto broker;
    BrokerGate gate;
    SoakSubscriber subscriber;
    SoakTower tower;
    ImageLedger ledger;

    Parts(const SoakOptions& o, std::chrono::steady_clock::time_point epoch)
        : disk(dir.path() / "images", o.tmpfs_mib << 20),
          gate((broker.start(), broker.port())),
          subscriber(broker.uri(), kTower, epoch),
          tower(dir.path(), ini(o)),
          ledger(disk.path(), kTower) {}

    std::string ini(const SoakOptions& o) const {
        auto c = fg::test::TowerConfig::simulated(disk.path(),
                                                  "tcp://127.0.0.1:" + std::to_string(gate.port()));
        c.cameras(camera_names(o.cameras), 160, 120);
        c.set("mqtt", "keepalive_s", static_cast<long long>(kKeepaliveS));
        c.set("sim", "control_fifo", (dir.path() / "control").string());
        return c.ini();
    }
};

SoakRun::SoakRun(SoakOptions options, std::uint64_t seed) : opt_(std::move(options)), seed_(seed) {}
SoakRun::~SoakRun() = default;

double SoakRun::now_s() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
}

void SoakRun::fail(const std::string& why) {
    say("FAILURE: " + why);
    failures_.push_back(why);
}

void SoakRun::handle_event(const nlohmann::json& e, double t_s) {
    const std::string id = e.value("id", std::string());
    event_ids_.push_back(id);
    announced_.insert(id);
    if (watch_) watch_->on_event(t_s, e.value("timestamp", UnixMs{0}));
}

void SoakRun::handle_status(const nlohmann::json& s, double t_s) {
    parts_->tower.on_status(s);
    if (const auto l = s.find("loop"); l != s.end() && l->is_object()) {
        const double lag = l->value("lag_max_ms", 0.0);
        loop_lag_max_ms_ = std::max(loop_lag_max_ms_.value_or(0.0), lag);
    }
    healthy_ = status_is_healthy(s);
    if (watch_) watch_->on_status(t_s, healthy_);
    drained_ = s.value("mode", std::string()) == "pause" && s.value("encoder_backlog", 1) == 0 &&
               s.value("outbox_depth", 1) == 0;
}

void SoakRun::check_daemon() {
    if (!daemon_expected_ || parts_->tower.running()) return;
    const auto code = parts_->tower.stop(SIGKILL, 1s, now_s(), "exited by itself");
    fail("the daemon exited by itself at " + std::to_string(now_s()) + " s (code " +
         (code ? std::to_string(*code) : std::string("?")) + "); restarted; log " +
         parts_->tower.log_path().string());
    parts_->tower.start(now_s());
}

void SoakRun::reconnect_subscriber() {
    // The gate holds the daemon back meanwhile: nothing is published while we are away.
    parts_->gate.hold();
    try {
        parts_->subscriber.connect();
    } catch (const std::exception& e) {
        fail(e.what());
    }
    parts_->gate.release();
}

void SoakRun::pump() {
    for (auto& o : parts_->subscriber.take()) {
        if (o.kind == Observation::Kind::Event) {
            handle_event(o.body, o.t_s);
        } else {
            handle_status(o.body, o.t_s);
        }
    }
    const double t = now_s();
    if (t - last_sample_s_ >= 1.0) {
        last_sample_s_ = t;
        parts_->tower.sample(t);
        check_daemon();
        if (!broker_down_ && !parts_->subscriber.connected()) reconnect_subscriber();
    }
    if (t - last_scan_s_ >= 2.0) {
        last_scan_s_ = t;
        parts_->ledger.scan();
        parts_->ledger.prune(announced_);
    }
}

void SoakRun::wait(milliseconds d) {
    wait_until([] { return false; }, d);
}

bool SoakRun::wait_until(const std::function<bool()>& done, milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (true) {
        pump();
        if (done()) return true;
        if (std::chrono::steady_clock::now() >= end) return false;
        std::this_thread::sleep_for(20ms);  // a driver's poll, not a test's synchronisation
    }
}

void SoakRun::fifo(const std::string& line) {
    const fs::path path = parts_->dir.path() / "control";
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    const std::string text = line + "\n";
    if (fd < 0 || ::write(fd, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        fail("cannot write '" + line + "' to the simulator's control FIFO " + path.string());
    if (fd >= 0) ::close(fd);
}

void SoakRun::serial_fault(const std::string& what, milliseconds hold) {
    fifo(what + " on");
    wait(hold);
    fifo(what + " off");
}

void SoakRun::broker_fault(FaultKind kind, milliseconds hold) {
    auto& broker = parts_->broker;
    parts_->gate.hold();
    if (kind == FaultKind::BrokerFreeze) {
        broker.pause();
        wait(kFreezeBase + hold);
        broker.resume();
    } else {
        broker_down_ = true;
        kind == FaultKind::BrokerKill ? broker.kill() : broker.stop();
        wait(hold);
        broker.start();
        broker_down_ = false;
    }
    if (!parts_->subscriber.connected()) {
        try {
            parts_->subscriber.connect();
        } catch (const std::exception& e) {
            fail(e.what());
        }
    }
    parts_->gate.release();
}

void SoakRun::daemon_fault(FaultKind kind, milliseconds hold) {
    daemon_expected_ = false;
    const bool term = kind == FaultKind::DaemonTerm;
    const auto code = parts_->tower.stop(term ? SIGTERM : SIGKILL, term ? 30s : 10s, now_s(),
                                         std::string(fault_name(kind)));
    if (term && code != 0)
        fail("SIGTERM: the daemon " +
             (code ? "exited " + std::to_string(*code) : std::string("did not exit in 30 s")) +
             ", expected exit 0; log " + parts_->tower.log_path().string());
    wait(hold);
    parts_->tower.start(now_s());
    daemon_expected_ = true;
}

RecoveryWatch SoakRun::inject(const PlannedFault& f) {
    FaultRecord r;
    r.kind = f.kind;
    r.injected_s = now_s();
    say("fault " + std::to_string(faults_.size() + 1) + ": " + std::string(fault_name(f.kind)) +
        " at " + std::to_string(static_cast<int>(r.injected_s)) + " s for " +
        std::to_string(f.hold.count()) + " ms");
    switch (f.kind) {
        case FaultKind::SerialSilence:
            serial_fault("silence", f.hold);
            break;
        case FaultKind::SerialGarble:
            serial_fault("garble", f.hold);
            break;
        case FaultKind::SerialStall:
            serial_fault("stall", f.hold);
            break;
        case FaultKind::CameraOff: {
            const auto cams = camera_names(opt_.cameras);
            const std::string camera = cams[faults_.size() % cams.size()];
            fifo("camera " + camera + " off");
            wait(f.hold);
            fifo("camera " + camera + " on");
            break;
        }
        case FaultKind::BrokerKill:
        case FaultKind::BrokerStop:
        case FaultKind::BrokerFreeze:
            broker_fault(f.kind, f.hold);
            break;
        case FaultKind::DiskFull:
            parts_->ledger.fill();
            wait(f.hold);
            parts_->ledger.free();
            break;
        case FaultKind::DaemonKill:
        case FaultKind::DaemonTerm:
            daemon_fault(f.kind, f.hold);
            break;
    }
    return RecoveryWatch(r, now_s(), wall_ms());  // cleared: now
}

void SoakRun::drain_and_stop() {
    const std::string pause =
        "{\"cmd\":\"pause\",\"id\":\"fg-soak-end\",\"ts\":" + std::to_string(wall_ms()) + "}";
    try {
        parts_->subscriber.publish("Command", pause);
    } catch (const std::exception& e) {
        fail(std::string("cannot send the final pause: ") + e.what());
    }
    drained_ = false;
    if (!wait_until([this] { return drained_; }, 60s))
        fail(
            "no Status with mode pause, encoder_backlog 0 and outbox_depth 0 within 60 s "
            "of the final pause");
    daemon_expected_ = false;
    const auto code = parts_->tower.stop(SIGTERM, 30s, now_s(), "end of soak");
    if (code != 0) fail("the final SIGTERM: expected exit 0");
    wait(1s);  // CamEvents of frames finished during the shutdown
    parts_->ledger.scan();
}

SoakReport SoakRun::run() {
    epoch_ = std::chrono::steady_clock::now();
    parts_ = std::make_unique<Parts>(opt_, epoch_);
    parts_->subscriber.connect();
    parts_->tower.start(now_s());
    daemon_expected_ = true;
    if (!wait_until([this] { return healthy_; }, 60s))
        throw std::runtime_error("the tower sent no healthy Status within 60 s of its start; log " +
                                 parts_->tower.log_path().string());
    say("tower healthy after " + std::to_string(now_s()) + " s; faults from seed " +
        std::to_string(seed_));
    const double end_s = static_cast<double>(opt_.duration.count());
    const std::size_t most = static_cast<std::size_t>(opt_.duration.count()) + 1;
    for (const auto& f : plan_faults(seed_, opt_.schedule, most)) {
        const double gap_s = std::chrono::duration<double>(f.gap).count();
        if (now_s() + gap_s >= end_s) break;
        wait(f.gap);
        watch_.emplace(inject(f));
        wait_until([this] { return watch_->done(); }, opt_.recovery_timeout);
        faults_.push_back(watch_->record());
        watch_.reset();
        const auto& done = faults_.back();
        if (!done.recovered())
            fail("fault " + std::to_string(faults_.size()) + " (" +
                 std::string(fault_name(done.kind)) + "): no recovery within " +
                 std::to_string(opt_.recovery_timeout.count()) + " s of its clear");
    }
    wait(milliseconds(std::max<long long>(0, static_cast<long long>((end_s - now_s()) * 1000))));
    drain_and_stop();
    return report();
}

SoakReport SoakRun::report() {
    SoakReport r;
    r.seed = seed_;
    r.planned_s = static_cast<double>(opt_.duration.count());
    r.actual_s = now_s();
    r.cameras = camera_names(opt_.cameras);
    r.recovery_rule =
        "Recovery: from the fault's clear (the serial line off, the camera on, the broker back and "
        "reachable, "
        "the ballast deleted, the daemon started again) to the later of the first CamEvent of a "
        "frame triggered after the clear and the first Status with the serial port open, every "
        "camera online, no motor fault and capture not held; none within " +
        std::to_string(opt_.recovery_timeout.count()) + " s fails the soak.";
    r.rss_rule =
        "RSS and open descriptors: a least-squares line through each daemon lifetime's "
        "once-a-second samples after its first 15 s (at least 15 samples); its rise over "
        "that window must not exceed max(4 MiB, 3 x the residuals' standard deviation)";
    r.fd_rule = "for RSS, max(3, 3 x the residuals' standard deviation) for descriptors.";
    r.faults = faults_;
    r.lifetimes = parts_->tower.lifetimes(kRssRule, kFdRule);
    r.loop_lag_max_ms = loop_lag_max_ms_;
    r.failures = failures_;
    std::uint64_t drops = 0;
    for (const auto& l : r.lifetimes) {
        drops += l.events_dropped;
        if (!l.rss.flat)
            r.failures.push_back("RSS rises in the lifetime from " + std::to_string(l.start_s) +
                                 " s");
        if (!l.fds.flat)
            r.failures.push_back("open descriptors rise in the lifetime from " +
                                 std::to_string(l.start_s) + " s");
    }
    r.reconciliation = reconcile(event_ids_, parts_->ledger.ids(), drops);
    if (!r.reconciliation.ok) r.failures.push_back("reconciliation: " + r.reconciliation.verdict);
    if (const auto bad = parts_->subscriber.malformed(); bad > 0)
        r.failures.push_back(std::to_string(bad) + " CamEvent/Status payload(s) were not JSON");
    return r;
}

}  // namespace fg::soak
