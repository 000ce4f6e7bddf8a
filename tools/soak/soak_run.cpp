#include "tools/soak/soak_run.hpp"

#include <algorithm>
#include <csignal>
#include <iostream>
#include <thread>

#include "tools/soak/soak_parts.hpp"

namespace fg::soak {

using namespace std::chrono_literals;
using std::chrono::milliseconds;
namespace fs = std::filesystem;

std::vector<std::string> camera_names(int n) {
    static const std::vector<std::string> names{"RGB",  "NIR",  "ACR",  "CAM4",
                                                "CAM5", "CAM6", "CAM7", "CAM8"};
    return {names.begin(), names.begin() + n};
}

std::filesystem::path write_passwords(const std::filesystem::path& dir) {
    const auto file = dir / "passwd";
    fg::test::Mosquitto::add_password(file, kTower, kTowerPassword);
    fg::test::Mosquitto::add_password(file, kStationUser, kStationPassword);
    return file;
}

UnixMs wall_ms() {
    return std::chrono::duration_cast<milliseconds>(
               std::chrono::system_clock::now().time_since_epoch())
        .count();
}

void say(const std::string& line) {
    std::cout << "fg-soak: " << line << std::endl;
}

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
    last_status_ = s;
    if (awaited_ && awaited_(s)) awaited_seen_ = true;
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
    // A fault that holds it already (root_deleted) keeps it held.
    const bool held = parts_->gate.held();
    parts_->gate.hold();
    try {
        parts_->subscriber.connect();
    } catch (const std::exception& e) {
        fail(e.what());
    }
    if (!held) parts_->gate.release();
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
        parts_->tower.sample(t, gige_fault_);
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
        check_aftermath();
        gige_fault_ = false;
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
    if (parts_->gige) r.cameras.push_back(kGigeCamera);
    r.recovery_rule =
        "Recovery: from the fault's clear (the serial line off, the camera on, the broker back and "
        "reachable, "
        "the ballast deleted, the daemon started again, the password restored, the read-only view "
        "detached, the root deleted, the serial device re-created, the GigE camera started again "
        "(without packet loss), the flood off) to the later of the first CamEvent of a frame "
        "triggered after the clear and the first Status with the serial port open, every "
        "camera online, no motor fault and capture not held; none within " +
        std::to_string(opt_.recovery_timeout.count()) + " s fails the soak.";
    const FlatRuleTexts rules = flat_rule_texts(kRssRule, kFdRule);
    r.rss_rule = rules.rss;
    r.fd_rule = rules.fd;
    r.faults = faults_;
    for (const auto kind : opt_.schedule.kinds)
        if (std::none_of(faults_.begin(), faults_.end(),
                         [kind](const FaultRecord& f) { return f.kind == kind; }))
            r.not_injected.emplace_back(fault_name(kind));
    r.lifetimes = parts_->tower.lifetimes();
    r.loop_lag_max_ms = loop_lag_max_ms_;
    r.failures = failures_;
    std::uint64_t drops = 0;
    for (const auto& l : r.lifetimes) {
        drops += l.events_dropped;
        if (!l.rss.flat)
            r.failures.push_back("RSS rises in the lifetime from " + std::to_string(l.start_s) +
                                 " s");
        if (!l.fds.flat)
            r.failures.push_back(
                "open descriptors rise in the lifetime from " + std::to_string(l.start_s) +
                " s (most: " + std::to_string(l.fds_most) + " at " +
                std::to_string(l.fds_most_at_s) + " s of it, beyond the first judged sample: " +
                (l.fds_beyond_judging.empty() ? "none" : l.fds_beyond_judging) + ")");
    }
    const auto& ledger = parts_->ledger;
    for (const auto& id : ledger.ids())  // <tower>/<camera>/<ms>.jxl
        if (const auto a = id.find('/'), b = id.find('/', a + 1); b != std::string::npos)
            ++r.files_by_camera[id.substr(a + 1, b - a - 1)];
    r.reconciliation =
        reconcile(event_ids_, ledger.ids(), drops,
                  {ledger.pruned(), ledger.deleted_with_root(), unannounced_when_deleted_});
    if (!r.reconciliation.ok) r.failures.push_back("reconciliation: " + r.reconciliation.verdict);
    if (const auto bad = parts_->subscriber.malformed(); bad > 0)
        r.failures.push_back(std::to_string(bad) + " CamEvent/Status payload(s) were not JSON");
    return r;
}

}  // namespace fg::soak
