// Daemon: issue 10 items 5-7. The clock's trust and the never-repeating file
// names, the SIGHUP reload, and the Prometheus textfile. Everything here runs
// on the control thread (the signal and the timers are the io_context's).

#include <spdlog/spdlog.h>

#include <boost/asio/post.hpp>

#include "app/component_settings.hpp"
#include "app/daemon.hpp"
#include "app/panorama_settings.hpp"
#include "core/config_check.hpp"
#include "core/config_reload.hpp"
#include "core/metrics_format.hpp"
#include "core/sweep_plan_config.hpp"
#include "io/clock_reader.hpp"
#include "io/metrics_textfile.hpp"
#include "io/wall_clock.hpp"

namespace fg {

namespace {

// The clock has no event for "NTP synchronised" or "stepped": while it is not
// trusted it is re-read this often, so capture resumes soon after it is set;
// while trusted it is also re-read at every kept trigger (where it names files).
constexpr Millis kUntrustedRecheck{1000};
constexpr Millis kTrustedRecheck{30000};

std::string joined(const std::vector<std::string>& v, const char* sep) {
    std::string out;
    for (const auto& s : v)
        out += (out.empty() ? "" : sep) + s;
    return out;
}

}  // namespace

void Daemon::start_live() {
    // The last name of each camera survives restarts (and retention deleting the
    // files) in the outbox journal's per-camera watermark, which start-up reconcile
    // has just brought up to the newest file on disk.
    for (const auto& [camera, unix_ms] : broker_->journal().announced())
        namer_.seed(camera, unix_ms);
    live_.clock = judge_clock(clock_settings_, read_clock());
    if (!live_.clock.trusted) spdlog::warn("clock: not trusted: {}", live_.clock.reason);
    arm_clock_timer();
    wait_for_hup();
}

const ClockTrust& Daemon::check_clock() {
    ClockTrust now = judge_clock(clock_settings_, read_clock());
    if (now == live_.clock) return live_.clock;
    if (!now.trusted && now.reason != live_.clock.reason) {
        spdlog::warn("clock: not trusted: {}", now.reason);
    } else if (now.trusted && !live_.clock.trusted) {
        spdlog::info("clock: trusted again (was: {})", live_.clock.reason);
    }
    live_.clock = std::move(now);
    // Posted: the caller may be inside the capture driver's action loop.
    boost::asio::post(io_, [this] {
        if (shutting_down_) return;
        update_camera_hold();
        publish_status();
    });
    return live_.clock;
}

void Daemon::arm_clock_timer() {
    clock_timer_.expires_after(live_.clock.trusted ? kTrustedRecheck : kUntrustedRecheck);
    clock_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec || shutting_down_) return;
        check_clock();
        arm_clock_timer();
    });
}

TriggerTag Daemon::name_kept(const TriggerTag& tag, const std::string& camera) {
    TriggerTag named = tag;
    named.clock_trusted = check_clock().trusted;
    named.unix_ms = namer_.next(camera, tag.unix_ms);
    return named;
}

void Daemon::wait_for_hup() {
    hup_.async_wait([this](const boost::system::error_code& ec, int) {
        if (ec || shutting_down_) return;
        reload_config();
        wait_for_hup();
    });
}

// SIGHUP: the same file and overrides, the same checks as at start-up. A rejected
// file changes nothing; an accepted one applies its live keys and names the rest.
void Daemon::reload_config() {
    live_.reload.last_at = unix_now_ms();
    if (!opt_.reload) {
        spdlog::warn("reload: SIGHUP ignored: no configuration source");
        return;
    }
    const CheckedConfig checked = opt_.reload();
    std::vector<std::string> problems = checked.problems;
    Config merged;
    if (problems.empty()) {
        merged = merge_live(opt_.config, checked.loaded->config);
        // The live keys of the new file with the running restart-only keys must fit too.
        for (const auto& p : config_problems(merged, RunContext{.sim = opt_.sim}))
            problems.push_back(p.message + " (with the running values of restart-only keys)");
    }
    if (!problems.empty()) {
        ++live_.reload.failures;
        live_.reload.last_error = joined(problems, "; ");
        for (const auto& p : problems)
            spdlog::error("reload: configuration error: {}", p);
        record_error("reload rejected, running configuration kept: " + problems.front());
        return;
    }
    const ReloadPlan plan = plan_reload(opt_.config, checked.loaded->config);
    ++live_.reload.reloads;
    live_.reload.last_error.clear();
    live_.reload.restart_needed = plan.restart_needed;
    if (!plan.restart_needed.empty())
        spdlog::warn("reload: changed but applied only after a restart: {}",
                     joined(plan.restart_needed, ", "));
    spdlog::info("reload: applied: {}",
                 plan.live.empty() ? "nothing changed" : joined(plan.live, ", "));
    apply_live(merged);
    publish_status();
}

void Daemon::apply_live(const Config& next) {
    opt_.config = next;
    capture_->reconfigure(cycle_settings(next), health_settings(next));
    capture_->set_rehome_on_recovery(next.health.rehome_on_recovery);
    pool_->set_jxl(encoder_pool_settings(next, {}).jxl);
    preview_->set(preview_settings(next));  // [delivery]; the QoS is read per publish
    hash_saved_files_ = next.delivery.mode == DeliveryMode::Full;
    broker_->set_image_limits(next);
    panorama_->set(panorama_settings(next));
    if (retention_) retention_->set_limits(retention_limits(next));
    spdlog::default_logger()->set_level(spdlog::level::from_str(next.log.level));
    clock_settings_ = clock_settings(next);
    check_clock();
    // The status timer takes the new interval from its next round; re-armed now so a
    // long old interval does not delay it.
    arm_status_timer();
    service_->set_status_interval(ms_from_seconds(next.mqtt.status_interval_s));
}

void Daemon::write_metrics(const StatusReport& s) {
    const std::string& path = opt_.config.metrics.textfile;
    if (path.empty()) return;
    std::string error = write_metrics_textfile(path, prometheus_text(s));
    if (error == live_.metrics_error) return;
    if (!error.empty()) {
        record_error(error);
    } else {
        spdlog::info("metrics: writing {} again", path);
    }
    live_.metrics_error = std::move(error);
}

}  // namespace fg
