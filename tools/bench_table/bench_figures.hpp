#pragma once
// fg-bench-table: the table `make bench` writes (docs/performance.md, The bench table):
// one row per figure of issue 12, each measured value beside its goal with a verdict, and
// the machine it ran on. Pure: the runs fill it in, this renders it as Markdown and JSON.
//
// A figure that was not measured says why (reason) and has no value: never a made-up one.

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace fg::bench {

enum class Verdict { Pass, Fail, NotMeasured };
std::string to_string(Verdict v);

struct Figure {
    std::string key;              ///< stable JSON name: "pipeline_ratio"
    std::string name;             ///< the table's first column
    std::string goal;             ///< "≥ 0.95"
    std::optional<double> value;  ///< the headline number; nullopt: not measured
    std::string measured;         ///< the value with its unit and what it came from
    Verdict verdict = Verdict::NotMeasured;
    std::string note;  ///< how, n, what the goal's wording asks that this run did not
};

struct Machine {
    int nproc = 0;
    std::string cpu_model;
    std::array<double, 3> load_start{};  ///< /proc/loadavg 1, 5, 15 min at the start
    std::array<double, 3> load_end{};
    std::string date_utc;  ///< ISO 8601, when the run started
    std::string git_revision;
    std::string mode;     ///< "full", "quick" or "smoke"
    std::string encoder;  ///< the default encoder measured: "fast"
};

struct Table {
    Machine machine;
    std::vector<Figure> figures;
    /// Where the daemon's time went in the same run (cycle spacing, CPU by thread): what
    /// names the bottleneck behind the figures; a bullet list after the table.
    std::vector<std::string> details;
};

/// A figure whose goal is value >= goal (or <= when at_most).
Figure judged(std::string key, std::string name, std::string goal_text, double value, double goal,
              bool at_most, std::string measured, std::string note);
Figure not_measured(std::string key, std::string name, std::string goal_text, std::string reason);

/// The p-th percentile (0..100) of `values`, nearest rank; nullopt when empty.
std::optional<double> percentile(std::vector<double> values, double p);

/// Growth: per-pixel encode time at each size against their mean; the largest deviation as a
/// fraction (0.1 = 10 %). nullopt when fewer than two sizes.
std::optional<double> linear_deviation(const std::vector<double>& megapixels,
                                       const std::vector<double>& seconds);

std::string render_markdown(const Table& t);
nlohmann::json to_json(const Table& t);

}  // namespace fg::bench
