#include "core/config_keys_live.hpp"

#include "core/civil_date.hpp"
#include "core/config_key_kinds.hpp"
#include "fg/build_date.hpp"

namespace fg {

std::int64_t build_day() {
    // The configure step writes a valid date; 2026-01-01 only guards a hand-edited header.
    return parse_iso_date(kBuildDate).value_or(20454);
}

std::int64_t effective_earliest_day(const Config& c) {
    return c.clock.earliest_day.value_or(build_day());
}

}  // namespace fg

namespace fg::config {

namespace {

// [clock] earliest: "YYYY-MM-DD"; empty = the build date.
GlobalKey earliest_key() {
    auto spec = make_spec<Config>(
        {"clock", "earliest", "date",
         "a wall clock before this UTC date is not trusted (an RTC-less boot in 1970)"},
        "a date YYYY-MM-DD (1970 or later), or empty for the build date", "the build date");
    spec.set = [allowed = spec.allowed](Config& c,
                                        std::string_view v) -> std::optional<std::string> {
        if (v.empty()) {
            c.clock.earliest_day.reset();
            return std::nullopt;
        }
        const auto day = parse_iso_date(v);
        if (!day) return "must be " + allowed;
        c.clock.earliest_day = *day;
        return std::nullopt;
    };
    return spec;
}

using Bool = std::vector<std::pair<std::string, bool>>;

}  // namespace

std::vector<GlobalKey> live_keys() {
#define FG_CFG(path)          \
    [](Config & c) -> auto& { \
        return c.path;        \
    }
    std::vector<GlobalKey> keys = {
        earliest_key(),
        enum_key<Config>({"clock", "unsynced", "",
                          "while the clock is not trusted: hold capture, or capture and flag "
                          "the CamEvents clock_trusted = false"},
                         std::vector<std::pair<std::string, ClockPolicy>>{
                             {"hold", ClockPolicy::Hold}, {"flag", ClockPolicy::Flag}},
                         FG_CFG(clock.unsynced), "hold"),
        enum_key<Config>({"clock", "require_sync", "",
                          "also distrust the clock while the kernel reports it unsynchronised "
                          "(adjtimex STA_UNSYNC); needs an NTP daemon"},
                         Bool{{"true", true}, {"false", false}}, FG_CFG(clock.require_sync),
                         "false"),
        text_key<Config>({"metrics", "textfile", "path",
                          "Prometheus text file for node_exporter, rewritten every "
                          "status_interval_s; empty = off"},
                         false, FG_CFG(metrics.textfile)),
        enum_key<Config>(
            {"log", "level", "", "log level; --log-level wins over it"},
            std::vector<std::pair<std::string, std::string>>{{"trace", "trace"},
                                                             {"debug", "debug"},
                                                             {"info", "info"},
                                                             {"warn", "warn"},
                                                             {"error", "error"},
                                                             {"critical", "critical"},
                                                             {"off", "off"}},
            FG_CFG(log.level), "info"),
    };
#undef FG_CFG
    return keys;
}

}  // namespace fg::config
