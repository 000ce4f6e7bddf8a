#include "tools/soak/soak_options.hpp"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace fg::soak {

namespace {

std::optional<std::uint64_t> number(std::string_view s) {
    std::uint64_t v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

std::uint64_t int_in(const std::string& flag, const std::string& text, std::uint64_t lo,
                     std::uint64_t hi) {
    const auto v = number(text);
    if (!v || *v < lo || *v > hi)
        throw std::invalid_argument(flag + " = '" + text + "': allowed an integer in [" +
                                    std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return *v;
}

}  // namespace

std::chrono::seconds parse_duration(const std::string& text) {
    std::string_view s = text;
    std::uint64_t unit = 1;
    if (!s.empty() && (s.back() == 's' || s.back() == 'm' || s.back() == 'h')) {
        unit = s.back() == 's' ? 1 : s.back() == 'm' ? 60 : 3600;
        s.remove_suffix(1);
    }
    const auto v = number(s);
    constexpr std::uint64_t kWeek = 7 * 24 * 3600;
    if (!v || *v == 0 || *v > kWeek / unit)
        throw std::invalid_argument("--duration = '" + text +
                                    "': allowed a whole number with s, m or h (90s, 5m, 2h; "
                                    "no unit: seconds), from 1 s to 7 days");
    return std::chrono::seconds(*v * unit);
}

std::pair<Millis, Millis> parse_seconds_range(const std::string& flag, const std::string& text) {
    const auto dash = text.find('-');
    const std::string lo = text.substr(0, dash);
    const std::string hi = dash == std::string::npos ? lo : text.substr(dash + 1);
    const auto a = number(lo), b = number(hi);
    if (!a || !b || *a > *b || *b > 3600)
        throw std::invalid_argument(flag + " = '" + text +
                                    "': allowed seconds MIN-MAX (or one number), "
                                    "0 <= MIN <= MAX <= 3600, e.g. 4-12");
    return {Millis(*a * 1000), Millis(*b * 1000)};
}

bool wants_gige(const SoakOptions& o) {
    return std::any_of(o.schedule.kinds.begin(), o.schedule.kinds.end(), is_gige_fault);
}

SoakOptions parse_soak_args(const std::vector<std::string>& args) {
    SoakOptions o;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& flag = args[i];
        if (flag == "--help" || flag == "-h") {
            o.help = true;
            continue;
        }
        if (i + 1 >= args.size())
            throw std::invalid_argument(flag + ": unknown flag or missing value (see --help)");
        const std::string& v = args[++i];
        if (flag == "--duration") {
            o.duration = parse_duration(v);
        } else if (flag == "--seed") {
            o.seed = int_in(flag, v, 0, UINT64_MAX);
        } else if (flag == "--out") {
            o.out = v;
        } else if (flag == "--faults") {
            o.schedule.kinds = parse_fault_list(v);
        } else if (flag == "--gap") {
            std::tie(o.schedule.min_gap, o.schedule.max_gap) = parse_seconds_range(flag, v);
        } else if (flag == "--hold") {
            std::tie(o.schedule.min_hold, o.schedule.max_hold) = parse_seconds_range(flag, v);
        } else if (flag == "--cameras") {
            o.cameras = static_cast<int>(int_in(flag, v, 1, 8));
        } else if (flag == "--tmpfs-mib") {
            o.tmpfs_mib = int_in(flag, v, 16, 4096);
        } else {
            throw std::invalid_argument(flag + ": unknown flag (see --help)");
        }
    }
    return o;
}

std::string soak_usage() {
    return "usage: fg-soak [--duration 5m] [--seed N] [--out build/soak] [--faults a,b,...]\n"
           "               [--gap 3-8] [--hold 1-4] [--cameras 3] [--tmpfs-mib 64]\n"
           "Runs firegimbal --sim against a private mosquitto for --duration (90s, 5m, 2h),\n"
           "injecting faults from the seed (printed; --seed N repeats a soak), and writes\n"
           "report.md and report.json to --out. Exit 0: passed, 1: failed, 2: bad usage or\n"
           "setup. Needs root (private mount and network namespaces). Faults: "
           "serial_silence, serial_garble, serial_stall, camera_off, broker_kill,\n"
           "broker_stop, broker_freeze, disk_full, daemon_kill, daemon_term,\n"
           "credentials_revoked, storage_readonly, root_deleted, serial_removed,\n"
           "telemetry_flood, broker_down_restart, term_homing, camera_killed, camera_lossy,\n"
           "camera_absent_start (the last three add the GigE camera GIGE:\n"
           "arv-fake-gv-camera-0.8 on 127.0.0.2).\n"
           "docs/reliability.md, Soak.\n";
}

}  // namespace fg::soak
