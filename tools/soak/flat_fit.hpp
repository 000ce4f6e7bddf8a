#pragma once
// fg-soak: is a resource (RSS, open descriptors) flat across one daemon lifetime? Pure.
//
// A least-squares line through the samples after a warm-up (allocator arenas, the
// encoder pool and Paho's buffers grow at first; that is not a leak). The fitted rise
// over the judged window, slope x window length, must not exceed
// max(floor, noise_factor x the residuals' standard deviation): a trend no larger than
// the noise around it, or than a small absolute floor, is flat. A falling line is flat.
//
// Descriptors are judged on their envelopes: each sample is replaced by the smallest
// (the floor) or the largest (the ceiling) value of the `envelope_s` seconds up to it, a
// line is fitted through each, and the count rises only if both lines rise. A leaked
// descriptor stays open, so it lifts the floor and the ceiling at its full slope. One open
// for a moment lifts the ceiling only. Four closed for a moment (a dip a soak showed once
// with no fault injected; 4 is the GigE camera's count) lower the floor only. A few such samples
// early or late in a short lifetime tilted a line through the raw samples: a CI soak failed on it,
// with 26 descriptors first and last, "rise" 3.5 and RSS flat.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace fg::soak {

struct Sample {
    double t_s = 0.0;  ///< seconds since the lifetime began
    double value = 0.0;
};

struct LineFit {
    double slope = 0.0;  ///< value per second
    double intercept = 0.0;
    double residual_sd = 0.0;
    std::size_t n = 0;
};

/// nullopt for fewer than 2 samples or all at the same time.
std::optional<LineFit> fit_line(const std::vector<Sample>& samples);

struct FlatRule {
    double warmup_s = 30.0;        ///< samples before this are not judged
    std::size_t min_samples = 20;  ///< fewer judged samples: too short to judge
    double floor = 0.0;            ///< a rise up to this is flat (bytes, descriptors)
    double noise_factor = 3.0;
    double envelope_s = 0.0;  ///< > 0: judge the envelopes over this many seconds (above)
};

struct FlatVerdict {
    bool judged = false;  ///< false: too few samples after the warm-up (then flat is true)
    bool flat = true;
    double rise = 0.0;     ///< slope x judged window
    double allowed = 0.0;  ///< max(floor, noise_factor x residual sd)
    LineFit fit;
};

enum class Envelope { Floor, Ceiling };

/// Each sample's value replaced by the smallest (Floor) or largest (Ceiling) value of the
/// samples in the `window_s` seconds up to and including it (samples in time order).
std::vector<Sample> envelope(const std::vector<Sample>& samples, double window_s, Envelope kind);

FlatVerdict judge_flat(const std::vector<Sample>& lifetime, const FlatRule& rule);

/// The report's words for the RSS rule (MiB) and the descriptor rule (on envelopes), built
/// from the rules themselves so the text cannot drift from what is judged. The text names
/// the warm-up and the minimum of samples once: std::invalid_argument when they differ.
struct FlatRuleTexts {
    std::string rss;
    std::string fd;  ///< continues the sentence of `rss`
};
FlatRuleTexts flat_rule_texts(const FlatRule& rss, const FlatRule& fd);

}  // namespace fg::soak
