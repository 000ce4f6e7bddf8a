#include "tools/soak/flat_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <sstream>
#include <stdexcept>

namespace fg::soak {

std::optional<LineFit> fit_line(const std::vector<Sample>& samples) {
    const auto n = static_cast<double>(samples.size());
    if (samples.size() < 2) return std::nullopt;
    double mt = 0.0, mv = 0.0;
    for (const auto& s : samples) {
        mt += s.t_s;
        mv += s.value;
    }
    mt /= n;
    mv /= n;
    double stt = 0.0, stv = 0.0;
    for (const auto& s : samples) {
        stt += (s.t_s - mt) * (s.t_s - mt);
        stv += (s.t_s - mt) * (s.value - mv);
    }
    if (stt <= 0.0) return std::nullopt;
    LineFit f;
    f.n = samples.size();
    f.slope = stv / stt;
    f.intercept = mv - f.slope * mt;
    double ss = 0.0;
    for (const auto& s : samples) {
        const double r = s.value - (f.intercept + f.slope * s.t_s);
        ss += r * r;
    }
    f.residual_sd = std::sqrt(ss / n);
    return f;
}

std::vector<Sample> envelope(const std::vector<Sample>& samples, double window_s, Envelope kind) {
    std::vector<Sample> out;
    out.reserve(samples.size());
    const auto by_value = [](const Sample& a, const Sample& b) { return a.value < b.value; };
    std::size_t first = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        while (samples[first].t_s < samples[i].t_s - window_s)
            ++first;
        const auto from = samples.begin() + static_cast<std::ptrdiff_t>(first);
        const auto to = samples.begin() + static_cast<std::ptrdiff_t>(i) + 1;
        const auto pick = kind == Envelope::Floor ? std::min_element(from, to, by_value)
                                                  : std::max_element(from, to, by_value);
        out.push_back({samples[i].t_s, pick->value});
    }
    return out;
}

namespace {

FlatVerdict judge_series(const std::vector<Sample>& series, const FlatRule& rule) {
    FlatVerdict v;
    std::vector<Sample> judged;
    std::copy_if(series.begin(), series.end(), std::back_inserter(judged),
                 [&](const Sample& s) { return s.t_s >= rule.warmup_s; });
    if (judged.size() < rule.min_samples) return v;
    const auto fit = fit_line(judged);
    if (!fit) return v;
    v.judged = true;
    v.fit = *fit;
    v.rise = fit->slope * (judged.back().t_s - judged.front().t_s);
    v.allowed = std::max(rule.floor, rule.noise_factor * fit->residual_sd);
    v.flat = v.rise <= v.allowed;
    return v;
}

}  // namespace

FlatVerdict judge_flat(const std::vector<Sample>& lifetime, const FlatRule& rule) {
    if (rule.envelope_s <= 0.0) return judge_series(lifetime, rule);
    // The envelopes are taken over the whole lifetime, so the first judged sample has its
    // window of warm-up samples behind it. Rising means both rise: the verdict is the one
    // further inside its allowance.
    const auto floor_v = judge_series(envelope(lifetime, rule.envelope_s, Envelope::Floor), rule);
    const auto ceiling_v =
        judge_series(envelope(lifetime, rule.envelope_s, Envelope::Ceiling), rule);
    return floor_v.rise - floor_v.allowed <= ceiling_v.rise - ceiling_v.allowed ? floor_v
                                                                                : ceiling_v;
}

namespace {

std::string number(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
}

}  // namespace

FlatRuleTexts flat_rule_texts(const FlatRule& rss, const FlatRule& fd) {
    if (rss.warmup_s != fd.warmup_s || rss.min_samples != fd.min_samples)
        throw std::invalid_argument("the RSS and descriptor rules differ in warm-up or samples");
    FlatRuleTexts t;
    t.rss =
        "RSS and open descriptors: a least-squares line through each daemon lifetime's "
        "once-a-second samples after its first " +
        number(rss.warmup_s) + " s (at least " + std::to_string(rss.min_samples) +
        " samples); its rise over that window must not exceed max(" + number(rss.floor) + " MiB, " +
        number(rss.noise_factor) + " x the residuals' standard deviation)";
    t.fd =
        "for RSS; for descriptors one line goes through each sample's floor and one through "
        "its ceiling (the smallest and largest count of the " +
        number(fd.envelope_s) +
        " s up to it: descriptors open or closed for a moment are not a leak), and the count "
        "rises only when both lines rise more than max(" +
        number(fd.floor) + ", " + number(fd.noise_factor) +
        " x their residuals' standard deviation).";
    return t;
}

}  // namespace fg::soak
