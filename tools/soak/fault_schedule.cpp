#include "tools/soak/fault_schedule.hpp"

#include <array>
#include <stdexcept>
#include <utility>

namespace fg::soak {

namespace {

constexpr std::array<std::pair<FaultKind, std::string_view>, 20> kNames{{
    {FaultKind::SerialSilence, "serial_silence"},
    {FaultKind::SerialGarble, "serial_garble"},
    {FaultKind::SerialStall, "serial_stall"},
    {FaultKind::CameraOff, "camera_off"},
    {FaultKind::BrokerKill, "broker_kill"},
    {FaultKind::BrokerStop, "broker_stop"},
    {FaultKind::BrokerFreeze, "broker_freeze"},
    {FaultKind::DiskFull, "disk_full"},
    {FaultKind::DaemonKill, "daemon_kill"},
    {FaultKind::DaemonTerm, "daemon_term"},
    {FaultKind::CredentialsRevoked, "credentials_revoked"},
    {FaultKind::StorageReadOnly, "storage_readonly"},
    {FaultKind::RootDeleted, "root_deleted"},
    {FaultKind::SerialRemoved, "serial_removed"},
    {FaultKind::CameraKilled, "camera_killed"},
    {FaultKind::TelemetryFlood, "telemetry_flood"},
    {FaultKind::CameraLossy, "camera_lossy"},
    {FaultKind::BrokerDownRestart, "broker_down_restart"},
    {FaultKind::CameraAbsentStart, "camera_absent_start"},
    {FaultKind::TermHoming, "term_homing"},
}};

std::string allowed_names() {
    std::string s;
    for (const auto& [kind, name] : kNames)
        s += (s.empty() ? "" : ", ") + std::string(name);
    return s;
}

}  // namespace

bool is_gige_fault(FaultKind kind) {
    return kind == FaultKind::CameraKilled || kind == FaultKind::CameraLossy ||
           kind == FaultKind::CameraAbsentStart;
}

const std::vector<FaultKind>& all_fault_kinds() {
    static const std::vector<FaultKind> kinds = [] {
        std::vector<FaultKind> k;
        for (const auto& [kind, name] : kNames)
            k.push_back(kind);
        return k;
    }();
    return kinds;
}

std::string_view fault_name(FaultKind kind) {
    for (const auto& [k, name] : kNames)
        if (k == kind) return name;
    return "unknown";
}

std::optional<FaultKind> fault_from_name(std::string_view name) {
    for (const auto& [kind, n] : kNames)
        if (n == name) return kind;
    return std::nullopt;
}

std::vector<FaultKind> parse_fault_list(std::string_view list) {
    std::vector<FaultKind> kinds;
    while (!list.empty()) {
        const auto comma = list.find(',');
        const std::string_view name = list.substr(0, comma);
        const auto kind = fault_from_name(name);
        if (!kind)
            throw std::invalid_argument("fault '" + std::string(name) +
                                        "' unknown; allowed: " + allowed_names());
        kinds.push_back(*kind);
        list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    }
    if (kinds.empty()) throw std::invalid_argument("no fault named; allowed: " + allowed_names());
    return kinds;
}

std::uint64_t SplitMix64::next() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

std::int64_t SplitMix64::between(std::int64_t lo, std::int64_t hi) {
    const auto span = static_cast<std::uint64_t>(hi - lo) + 1;
    return lo + static_cast<std::int64_t>(next() % span);
}

std::vector<PlannedFault> plan_faults(std::uint64_t seed, const ScheduleSettings& s,
                                      std::size_t count) {
    if (s.kinds.empty()) throw std::invalid_argument("plan_faults: no fault kind enabled");
    if (s.min_gap > s.max_gap || s.min_hold > s.max_hold || s.min_gap.count() < 0 ||
        s.min_hold.count() < 0)
        throw std::invalid_argument("plan_faults: a range is reversed or negative");
    SplitMix64 rng(seed);
    std::vector<PlannedFault> plan;
    std::vector<FaultKind> round;
    while (plan.size() < count) {
        if (round.empty()) {  // a new round: every kind once, Fisher-Yates shuffled
            round = s.kinds;
            for (std::size_t i = round.size(); i > 1; --i)
                std::swap(round[i - 1], round[static_cast<std::size_t>(
                                            rng.between(0, static_cast<std::int64_t>(i) - 1))]);
        }
        PlannedFault f;
        f.kind = round.back();
        round.pop_back();
        f.gap = Millis(rng.between(s.min_gap.count(), s.max_gap.count()));
        f.hold = Millis(rng.between(s.min_hold.count(), s.max_hold.count()));
        plan.push_back(f);
    }
    return plan;
}

}  // namespace fg::soak
