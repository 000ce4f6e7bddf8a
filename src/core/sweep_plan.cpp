#include "core/sweep_plan.hpp"

#include <cmath>
#include <stdexcept>

#include "core/config_values.hpp"
#include "core/sweep_plan_travel.hpp"

namespace fg {
namespace {

constexpr int kMaxCaptures = 100;

SweepPlanSettings validated(SweepPlanSettings s) {
    auto require = [](bool ok, const std::string& what) {
        if (!ok) throw std::invalid_argument("sweep plan: " + what);
    };
    require(std::isfinite(s.dwell_s) && s.dwell_s >= 0.0, "dwell must be >= 0 s");
    require(s.captures >= 1 && s.captures <= kMaxCaptures, "captures must be in [1, 100]");
    if (s.kind == SweepKind::Headings) {
        require(!s.stops.empty(), "a headings plan needs at least one heading");
    }
    for (SweepStop& stop : s.stops) {
        require(std::isfinite(stop.heading_deg), "headings must be finite");
        stop.heading_deg = normalize_heading(stop.heading_deg);
        require(!stop.dwell_s || (std::isfinite(*stop.dwell_s) && *stop.dwell_s >= 0.0),
                "dwell must be >= 0 s");
        require(!stop.captures || (*stop.captures >= 1 && *stop.captures <= kMaxCaptures),
                "captures must be in [1, 100]");
    }
    return s;
}

std::optional<std::string> parse_stop(const std::string& item, SweepStop& out) {
    const std::string bad = "heading item '" + item + "': ";
    const auto c1 = item.find(':');
    const auto c2 = c1 == std::string::npos ? std::string::npos : item.find(':', c1 + 1);
    if (c2 != std::string::npos && item.find(':', c2 + 1) != std::string::npos) {
        return bad + "too many ':': must be HEADING[:DWELL_S[:CAPTURES]]";
    }
    const std::string h = item.substr(0, c1);
    const auto heading = config::parse_number(h);
    if (!heading) return bad + "heading must be a decimal number of degrees";
    out.heading_deg = normalize_heading(*heading);
    if (c1 == std::string::npos) return std::nullopt;
    const std::string d = item.substr(c1 + 1, c2 == std::string::npos ? c2 : c2 - c1 - 1);
    if (!d.empty()) {
        const auto dwell = config::parse_number(d);
        if (!dwell || *dwell < 0.0) return bad + "dwell must be a number of seconds >= 0";
        out.dwell_s = *dwell;
    }
    if (c2 == std::string::npos) return std::nullopt;
    const auto n = config::parse_integer(item.substr(c2 + 1));
    if (!n || *n < 1 || *n > kMaxCaptures) return bad + "captures must be an integer in [1, 100]";
    out.captures = static_cast<int>(*n);
    return std::nullopt;
}

}  // namespace

SweepPlan::SweepPlan(SweepPlanSettings settings) : s_(validated(std::move(settings))) {}

std::optional<double> SweepPlan::heading() const {
    if (s_.kind == SweepKind::Firmware) return std::nullopt;
    return s_.stops[index_].heading_deg;
}

int SweepPlan::captures() const {
    if (s_.kind == SweepKind::Firmware) return 1;
    return s_.stops[index_].captures.value_or(s_.captures);
}

Millis SweepPlan::dwell() const {
    const double s =
        s_.kind == SweepKind::Firmware ? s_.dwell_s : s_.stops[index_].dwell_s.value_or(s_.dwell_s);
    return ms_from_seconds(s);
}

bool SweepPlan::on_captured() {
    if (++capture_ < captures()) return false;
    next_stop();
    return true;
}

void SweepPlan::skip() {
    next_stop();
}

void SweepPlan::next_stop() {
    capture_ = 0;
    if (s_.kind == SweepKind::Headings) index_ = (index_ + 1) % s_.stops.size();
}

std::vector<SweepStop> stepped_stops(double start_deg, double step_deg, int count) {
    std::vector<SweepStop> out;
    for (int i = 0; i < count; ++i)
        out.push_back(SweepStop{normalize_heading(start_deg + step_deg * i), {}, {}});
    return out;
}

std::variant<std::vector<SweepStop>, std::string> parse_sweep_stops(std::string_view text) {
    std::vector<SweepStop> stops;
    for (const std::string& item : config::split_list(text)) {
        SweepStop stop;
        if (auto problem = parse_stop(item, stop)) return *problem;
        stops.push_back(stop);
    }
    return stops;
}

std::string format_sweep_stops(const std::vector<SweepStop>& stops) {
    std::string out;
    for (const SweepStop& s : stops) {
        if (!out.empty()) out += ", ";
        out += config::format_number(s.heading_deg);
        if (s.dwell_s || s.captures)
            out += ":" + (s.dwell_s ? config::format_number(*s.dwell_s) : "");
        if (s.captures) out += ":" + std::to_string(*s.captures);
    }
    return out;
}

}  // namespace fg
