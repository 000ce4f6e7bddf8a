#include "tools/bench_table/machine_info.hpp"

#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>

#include "tools/soak/soak_tower.hpp"

namespace fg::bench {

std::array<double, 3> load_average() {
    std::array<double, 3> l{};
    std::ifstream in("/proc/loadavg");
    in >> l[0] >> l[1] >> l[2];
    return l;
}

std::string cpu_model() {
    std::ifstream in("/proc/cpuinfo");
    std::string line;
    while (std::getline(in, line)) {
        if (!line.starts_with("model name")) continue;
        const auto colon = line.find(':');
        if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
    return "unknown";
}

std::string git_revision(const std::filesystem::path& source_dir) {
    const std::string cmd =
        "git -C '" + source_dir.string() + "' describe --always --dirty 2>/dev/null";
    FILE* p = ::popen(cmd.c_str(), "r");
    if (p == nullptr) return "unknown";
    char buf[128] = {};
    const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
    ::pclose(p);
    std::string rev = got ? buf : "";
    while (!rev.empty() && (rev.back() == '\n' || rev.back() == '\r'))
        rev.pop_back();
    return rev.empty() ? "unknown" : rev;
}

std::string utc_now() {
    const std::time_t t = std::time(nullptr);
    std::tm tm{};
    ::gmtime_r(&t, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
    return buf;
}

namespace {

std::optional<double> stat_cpu_seconds(const std::filesystem::path& stat) {
    std::ifstream in(stat);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // The command name (field 2) may hold blanks: count fields after its closing paren.
    const auto paren = text.rfind(')');
    if (paren == std::string::npos) return std::nullopt;
    std::istringstream fields(text.substr(paren + 2));
    std::string skip;
    for (int i = 3; i < 14; ++i)
        fields >> skip;  // state .. cmajflt
    double utime = 0.0;
    double stime = 0.0;
    if (!(fields >> utime >> stime)) return std::nullopt;
    return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

}  // namespace

std::optional<double> cpu_seconds(int pid) {
    return stat_cpu_seconds("/proc/" + std::to_string(pid) + "/stat");
}

std::map<std::string, double> thread_cpu_seconds(int pid) {
    std::map<std::string, double> out;
    std::error_code ec;
    const std::filesystem::path tasks = "/proc/" + std::to_string(pid) + "/task";
    for (auto it = std::filesystem::directory_iterator(tasks, ec);
         !ec && it != std::filesystem::directory_iterator(); it.increment(ec)) {
        std::string name;
        std::getline(std::ifstream(it->path() / "comm"), name);
        if (const auto s = stat_cpu_seconds(it->path() / "stat")) out[name] += *s;
    }
    return out;
}

std::optional<double> own_peak_rss_mib() {
    return soak::proc_status_mib("/proc/self/status", "VmHWM:");
}

bool reset_own_peak_rss() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    return static_cast<bool>(out.flush());
}

}  // namespace fg::bench
