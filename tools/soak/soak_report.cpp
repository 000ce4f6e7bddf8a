#include "tools/soak/soak_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

namespace fg::soak {

namespace {

using Json = nlohmann::ordered_json;

std::string fixed(double v, int digits = 1) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", digits, v);
    return buf;
}

std::string opt_s(const std::optional<double>& v) {
    return v ? fixed(*v) + " s" : std::string("never");
}

Json opt_json(const std::optional<double>& v) {
    return v ? Json(std::round(*v * 1000.0) / 1000.0) : Json(nullptr);
}

std::string verdict_text(const FlatVerdict& v, int digits) {
    if (!v.judged) return "too short to judge";
    return std::string(v.flat ? "flat" : "RISING") + " (rise " + fixed(v.rise, digits) +
           ", allowed " + fixed(v.allowed, digits) + ")";
}

Json verdict_json(const FlatVerdict& v) {
    return {{"judged", v.judged}, {"flat", v.flat},       {"slope_per_s", v.fit.slope},
            {"rise", v.rise},     {"allowed", v.allowed}, {"residual_sd", v.fit.residual_sd}};
}

void fault_tables(std::ostringstream& out, const std::vector<FaultRecord>& faults) {
    struct Sum {
        int n = 0, recovered = 0;
        double worst = 0.0;
    };
    std::map<std::string, Sum> by_kind;
    for (const auto& f : faults) {
        auto& s = by_kind[std::string(fault_name(f.kind))];
        ++s.n;
        if (const auto r = f.recovery_s()) {
            ++s.recovered;
            s.worst = std::max(s.worst, *r);
        }
    }
    out << "\n### Faults by kind\n\n| fault | injected | recovered | longest recovery |\n"
           "| --- | --- | --- | --- |\n";
    for (const auto& [kind, s] : by_kind)
        out << "| " << kind << " | " << s.n << " | " << s.recovered << " | " << fixed(s.worst)
            << " s |\n";
    out << "\n### Each fault\n\n| # | fault | at | held | next CamEvent | next new frame | "
           "Status healthy | recovery |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (std::size_t i = 0; i < faults.size(); ++i) {
        const auto& f = faults[i];
        out << "| " << i + 1 << " | " << fault_name(f.kind) << " | " << fixed(f.injected_s)
            << " s | " << fixed(f.cleared_s - f.injected_s) << " s | " << opt_s(f.to_event_s)
            << " | " << opt_s(f.to_frame_s) << " | " << opt_s(f.to_healthy_s) << " | "
            << opt_s(f.recovery_s()) << " |\n";
    }
    bool any = false;
    for (std::size_t i = 0; i < faults.size(); ++i) {
        if (faults[i].evidence.empty()) continue;
        if (!any) out << "\n### What Status showed of the faults\n\n";
        any = true;
        out << "- " << i + 1 << " " << fault_name(faults[i].kind) << ": " << faults[i].evidence
            << "\n";
    }
}

void lifetime_table(std::ostringstream& out, const std::vector<Lifetime>& lives) {
    out << "\n### Daemon lifetimes (RSS and open descriptors)\n\n"
           "| # | from | to | samples | RSS MiB first → last | RSS | fds first → last | fds | "
           "cycles | ended by |\n| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n";
    for (std::size_t i = 0; i < lives.size(); ++i) {
        const auto& l = lives[i];
        out << "| " << i + 1 << " | " << fixed(l.start_s) << " s | " << fixed(l.end_s) << " s | "
            << l.samples << " | " << fixed(l.rss_first_mib) << " → " << fixed(l.rss_last_mib)
            << " | " << verdict_text(l.rss, 2) << " | " << l.fds_first << " → " << l.fds_last
            << " | " << verdict_text(l.fds, 1) << " | " << l.cycles << " | " << l.end << " |\n";
    }
}

}  // namespace

std::uint64_t SoakReport::frames_failed() const {
    std::uint64_t n = 0;
    for (const auto& l : lifetimes)
        n += l.frames_failed;
    return n;
}

std::uint64_t SoakReport::cycles() const {
    std::uint64_t n = 0;
    for (const auto& l : lifetimes)
        n += l.cycles;
    return n;
}

std::string to_markdown(const SoakReport& r) {
    const auto& c = r.reconciliation;
    std::ostringstream out;
    const auto row = [&out](const std::string& key, const std::string& value) {
        out << "| " << key << " | " << value << " |\n";
    };
    out << "## Soak report: " << (r.passed() ? "PASSED" : "FAILED") << "\n\n| | |\n| --- | --- |\n";
    row("duration", fixed(r.actual_s) + " s (planned " + fixed(r.planned_s) + " s)");
    row("seed", std::to_string(r.seed));
    row("cameras", std::to_string(r.cameras.size()));
    row("cycles", std::to_string(r.cycles()));
    row("frames saved (files)", std::to_string(c.files));
    std::string by_camera;
    for (const auto& [cam, n] : r.files_by_camera)
        by_camera += (by_camera.empty() ? "" : ", ") + cam + " " + std::to_string(n);
    if (!by_camera.empty()) row("files by camera", by_camera);
    row("frames failed (counted by the daemon)", std::to_string(r.frames_failed()));
    row("CamEvents delivered (distinct ids)",
        std::to_string(c.events_unique) + " (" + std::to_string(c.events_received) + " received)");
    row("counted drops", std::to_string(c.counted_drops));
    row("images the soak deleted (still owed their CamEvent)",
        std::to_string(c.deleted_pruned) + " as fetched by the station, " +
            std::to_string(c.deleted_with_root) + " with the root (" +
            std::to_string(c.deleted_unannounced) + " of these before their CamEvent came)");
    row("reconciliation", c.verdict);
    std::string missing;
    for (const auto& kind : r.not_injected)
        missing += (missing.empty() ? "" : ", ") + kind;
    row("faults injected",
        std::to_string(r.faults.size()) +
            (missing.empty() ? std::string(" (every enabled kind)")
                             : "; not injected (the soak ended first): " + missing));
    row("largest control-loop latency",
        r.loop_lag_max_ms ? fixed(*r.loop_lag_max_ms) + " ms" : std::string("not reported"));
    row("daemon lifetimes", std::to_string(r.lifetimes.size()));
    fault_tables(out, r.faults);
    lifetime_table(out, r.lifetimes);
    out << "\nRules: " << r.recovery_rule << " " << r.rss_rule << " " << r.fd_rule << "\n";
    if (!r.failures.empty()) {
        out << "\n### Failures\n\n";
        for (const auto& f : r.failures)
            out << "- " << f << "\n";
    }
    return out.str();
}

Json to_json(const SoakReport& r) {
    const auto& c = r.reconciliation;
    Json faults = Json::array();
    for (const auto& f : r.faults)
        faults.push_back({{"kind", fault_name(f.kind)},
                          {"injected_s", f.injected_s},
                          {"cleared_s", f.cleared_s},
                          {"to_event_s", opt_json(f.to_event_s)},
                          {"to_frame_s", opt_json(f.to_frame_s)},
                          {"to_healthy_s", opt_json(f.to_healthy_s)},
                          {"recovery_s", opt_json(f.recovery_s())},
                          {"evidence", f.evidence.empty() ? Json(nullptr) : Json(f.evidence)}});
    Json lives = Json::array();
    for (const auto& l : r.lifetimes)
        lives.push_back({{"start_s", l.start_s},
                         {"end_s", l.end_s},
                         {"samples", l.samples},
                         {"rss_mib", verdict_json(l.rss)},
                         {"fds", verdict_json(l.fds)},
                         {"fds_most", l.fds_most},
                         {"fds_most_at_s", l.fds_most_at_s},
                         {"fds_beyond_first_judged", l.fds_beyond_judging},
                         {"cycles", l.cycles},
                         {"frames_saved", l.frames_saved},
                         {"frames_failed", l.frames_failed},
                         {"events_dropped", l.events_dropped},
                         {"journal_records_skipped", l.journal_records_skipped},
                         {"end", l.end}});
    return {{"passed", r.passed()},
            {"seed", r.seed},
            {"planned_s", r.planned_s},
            {"duration_s", r.actual_s},
            {"cameras", r.cameras},
            {"cycles", r.cycles()},
            {"frames_saved", c.files},
            {"files_by_camera", r.files_by_camera},
            {"frames_failed", r.frames_failed()},
            {"events_received", c.events_received},
            {"events_unique", c.events_unique},
            {"counted_drops", c.counted_drops},
            {"deleted_pruned", c.deleted_pruned},
            {"deleted_with_root", c.deleted_with_root},
            {"deleted_unannounced", c.deleted_unannounced},
            {"files_without_event", c.files_without_event},
            {"events_without_file", c.events_without_file},
            {"reconciliation", c.verdict},
            {"loop_lag_max_ms", opt_json(r.loop_lag_max_ms)},
            {"faults", faults},
            {"not_injected", r.not_injected},
            {"lifetimes", lives},
            {"rules", {{"recovery", r.recovery_rule}, {"rss", r.rss_rule}, {"fds", r.fd_rule}}},
            {"failures", r.failures}};
}

}  // namespace fg::soak
