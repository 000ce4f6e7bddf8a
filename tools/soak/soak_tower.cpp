#include "tools/soak/soak_tower.hpp"

#include <fstream>
#include <sstream>

#include "tools/soak/descriptor_census.hpp"

namespace fg::soak {

namespace fs = std::filesystem;

std::optional<double> proc_status_mib(const std::string& status_path, std::string_view field) {
    std::ifstream in(status_path);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.starts_with(field)) continue;
        std::istringstream fields(line.substr(field.size()));
        double kib = 0.0;
        if (fields >> kib) return kib / 1024.0;
    }
    return std::nullopt;
}

std::optional<double> rss_mib(int pid) {
    return proc_status_mib("/proc/" + std::to_string(pid) + "/status", "VmRSS:");
}

std::optional<std::vector<std::string>> open_fds(int pid) {
    std::error_code ec;
    fs::directory_iterator it("/proc/" + std::to_string(pid) + "/fd", ec);
    if (ec) return std::nullopt;
    std::vector<std::string> kinds;
    for (; it != fs::directory_iterator(); it.increment(ec)) {
        if (ec) return std::nullopt;
        std::error_code link_ec;
        const auto target = fs::read_symlink(it->path(), link_ec);
        kinds.push_back(link_ec ? "(closed while read)" : descriptor_kind(target.string()));
    }
    return kinds;
}

SoakTower::SoakTower(fs::path dir, std::string ini) : dir_(std::move(dir)), ini_(std::move(ini)) {}

void SoakTower::start(double t_s) {
    fg::test::write_file(config_path(), ini_);
    process_ = fg::test::Process::spawn(
        {fg::test::bin_path("firegimbal"), "--sim", "-c", config_path().string()}, log_path());
    Life life;
    life.summary.start_s = t_s;
    life.summary.end_s = t_s;
    lives_.push_back(std::move(life));
    live_ = true;
}

bool SoakTower::running() {
    return live_ && process_.running();
}

std::optional<int> SoakTower::stop(int sig, std::chrono::milliseconds timeout, double t_s,
                                   const std::string& why) {
    if (!live_) return std::nullopt;
    if (process_.running()) process_.signal(sig);
    const auto code = process_.wait_exit(timeout);
    auto& s = lives_.back().summary;
    s.end_s = t_s;
    s.end = why + (code ? " (exit " + std::to_string(*code) + ")" : " (did not exit)");
    live_ = false;
    return code;
}

void SoakTower::sample(double t_s, bool baseline_moved) {
    if (!running() || baseline_moved) return;
    const auto rss = rss_mib(process_.pid());
    const auto fds = open_fds(process_.pid());
    if (!rss || !fds) return;
    auto& life = lives_.back();
    const double t = t_s - life.summary.start_s;
    if (t < 1.0) return;  // still exec'ing and loading: not the daemon's own memory yet
    life.rss_mib.push_back({t, *rss});
    const auto count = static_cast<double>(fds->size());
    if (t >= kFdRule.warmup_s) {  // only the judged window's descriptors name a rise
        if (life.fds_at_judging.empty()) life.fds_at_judging = *fds;
        if (fds->size() > life.fds_at_most.size()) {
            life.fds_at_most = *fds;
            life.fds_most_at_s = t;
        }
    }
    life.fds.push_back({t, count});
    life.summary.end_s = t_s;
}

void SoakTower::on_status(const nlohmann::json& status) {
    if (!live_) return;
    const auto c = status.find("counters");
    if (c == status.end() || !c->is_object()) return;
    auto& s = lives_.back().summary;
    s.cycles = c->value("cycles_completed", s.cycles);
    s.frames_saved = c->value("frames_saved", s.frames_saved);
    s.frames_failed = c->value("frames_failed", s.frames_failed);
    s.events_dropped = c->value("events_dropped", s.events_dropped);
    s.journal_records_skipped = c->value("journal_records_skipped", s.journal_records_skipped);
}

std::vector<Lifetime> SoakTower::lifetimes() const {
    std::vector<Lifetime> out;
    for (const auto& life : lives_) {
        Lifetime l = life.summary;
        l.samples = life.rss_mib.size();
        if (!life.rss_mib.empty()) {
            l.rss_first_mib = life.rss_mib.front().value;
            l.rss_last_mib = life.rss_mib.back().value;
            l.fds_first = static_cast<int>(life.fds.front().value);
            l.fds_last = static_cast<int>(life.fds.back().value);
        }
        l.rss = judge_flat(life.rss_mib, kRssRule);
        l.fds = judge_flat(life.fds, kFdRule);
        l.fds_most = static_cast<int>(life.fds_at_most.size());
        l.fds_most_at_s = life.fds_most_at_s;
        l.fds_beyond_judging = descriptors_beyond(life.fds_at_judging, life.fds_at_most);
        if (l.end.empty()) l.end = "running";
        out.push_back(std::move(l));
    }
    return out;
}

}  // namespace fg::soak
