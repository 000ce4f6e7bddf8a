#include "tools/bench_table/bench_figures.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fg::bench {

std::string to_string(Verdict v) {
    switch (v) {
        case Verdict::Pass:
            return "pass";
        case Verdict::Fail:
            return "FAIL";
        case Verdict::NotMeasured:
            return "not measured";
    }
    return "?";
}

Figure judged(std::string key, std::string name, std::string goal_text, double value, double goal,
              bool at_most, std::string measured, std::string note) {
    Figure f{std::move(key),      std::move(name), std::move(goal_text), value,
             std::move(measured), Verdict::Fail,   std::move(note)};
    if (std::isfinite(value) && (at_most ? value <= goal : value >= goal))
        f.verdict = Verdict::Pass;
    return f;
}

Figure not_measured(std::string key, std::string name, std::string goal_text, std::string reason) {
    return Figure{std::move(key),       std::move(name),  std::move(goal_text), std::nullopt, "—",
                  Verdict::NotMeasured, std::move(reason)};
}

std::optional<double> percentile(std::vector<double> values, double p) {
    if (values.empty()) return std::nullopt;
    std::sort(values.begin(), values.end());
    // Nearest rank: the smallest value with at least p % of the values at or below it.
    const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
    const auto i = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
    return values[std::min(i, values.size() - 1)];
}

std::optional<double> linear_deviation(const std::vector<double>& megapixels,
                                       const std::vector<double>& seconds) {
    if (megapixels.size() < 2 || megapixels.size() != seconds.size()) return std::nullopt;
    std::vector<double> per_mp;
    for (std::size_t i = 0; i < megapixels.size(); ++i)
        per_mp.push_back(seconds[i] / megapixels[i]);
    double mean = 0.0;
    for (double v : per_mp)
        mean += v / static_cast<double>(per_mp.size());
    double worst = 0.0;
    for (double v : per_mp)
        worst = std::max(worst, std::abs(v / mean - 1.0));
    return worst;
}

namespace {

std::string load_text(const std::array<double, 3>& l) {
    std::ostringstream s;
    s << l[0] << " / " << l[1] << " / " << l[2];
    return s.str();
}

// A table cell: the separator would split it.
std::string cell(std::string s) {
    std::string out;
    for (char c : s)
        out += c == '|' ? std::string("\\|") : std::string(1, c);
    return out;
}

}  // namespace

std::string render_markdown(const Table& t) {
    const Machine& m = t.machine;
    std::ostringstream out;
    if (m.mode == "smoke")
        out << "Smoke pass (FG_BENCH_SMOKE): tiny frames, seconds-long runs; the numbers below "
               "prove the harness runs and mean nothing.\n\n";
    out << "| figure | measured | goal | verdict | how, and what it does not cover |\n"
        << "| --- | --- | --- | --- | --- |\n";
    for (const Figure& f : t.figures) {
        out << "| " << cell(f.name) << " | " << cell(f.measured) << " | " << cell(f.goal) << " | "
            << (f.verdict == Verdict::Fail ? "**FAIL**" : to_string(f.verdict)) << " | "
            << cell(f.note) << " |\n";
    }
    out << "\nMachine: " << m.nproc << " × " << m.cpu_model << "; load average (1/5/15 min) "
        << load_text(m.load_start) << " at the start, " << load_text(m.load_end) << " at the end; "
        << m.date_utc << "; git " << m.git_revision << "; mode " << m.mode << "; default encoder `"
        << m.encoder << "`.\n";
    if (!t.details.empty()) {
        out << "\nWhere the daemon's time went (the same run):\n\n";
        for (const auto& d : t.details)
            out << "- " << d << "\n";
    }
    return out.str();
}

nlohmann::json to_json(const Table& t) {
    const Machine& m = t.machine;
    nlohmann::json j;
    j["machine"] = {
        {"nproc", m.nproc},       {"cpu_model", m.cpu_model}, {"load_start", m.load_start},
        {"load_end", m.load_end}, {"date_utc", m.date_utc},   {"git_revision", m.git_revision},
        {"mode", m.mode},         {"encoder", m.encoder}};
    j["details"] = t.details;
    j["figures"] = nlohmann::json::array();
    for (const Figure& f : t.figures) {
        j["figures"].push_back({{"key", f.key},
                                {"name", f.name},
                                {"goal", f.goal},
                                {"value", f.value ? nlohmann::json(*f.value) : nlohmann::json()},
                                {"measured", f.measured},
                                {"verdict", to_string(f.verdict)},
                                {"note", f.note}});
    }
    return j;
}

}  // namespace fg::bench
