#pragma once
// The frames jxl_settings_bench compares codecs on: the simulator's scene with a faint smoke
// plume, and the same with sensor-like noise. Each comes with what the plume adds to it, so
// a decoded frame can be checked for what it kept of the plume (docs/performance.md, "JPEG
// XL settings for a smoke detector").
//
// Faint plume: the simulator's plume is bold (alpha up to 0.85). An early fire seen from
// 20-40 km is a few DN above the sky, which is what a lossy codec can smooth away. The
// plume is therefore blended at kPlumeStrength over the view without it (the same scene
// rendered with the plume's bearing turned 180 degrees, out of view).
//
// Noise: read noise (Gaussian, kReadNoiseDn) plus shot noise (Gaussian with variance
// kShotGainDn * signal, DN), seeded: the same bytes on every run.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "core/frame.hpp"
#include "sim/scene_renderer.hpp"

namespace fg::bench {

inline constexpr double kHeading = 118.0;  // the plume (123.4 deg) is in view
inline constexpr double kPlumeStrength = 0.25;
inline constexpr double kReadNoiseDn = 2.5;
inline constexpr double kShotGainDn = 0.04;  // sigma 2.8 DN of shot noise at 200 DN
inline constexpr std::uint32_t kNoiseSeed = 20261218;

/// One test image: `pixels` (what is encoded) and `background` (the same without the plume,
/// with the same noise), so pixels - background is the plume's signal.
struct SettingsFrame {
    PixelFormat format = PixelFormat::Mono8;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels;
    std::vector<std::uint8_t> background;
};

inline std::uint8_t clamp_dn(double v) {
    return static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

/// The scene with a faint plume; `noisy` adds seeded read and shot noise.
inline SettingsFrame make_settings_frame(PixelFormat format, std::uint32_t width,
                                         std::uint32_t height, bool noisy) {
    SceneParams with_plume;
    SceneParams without = with_plume;
    without.smoke_bearing_deg = with_plume.smoke_bearing_deg + 180.0;
    std::vector<std::uint8_t> plume;
    SettingsFrame f{format, width, height, {}, {}};
    render_scene(with_plume, kHeading, format, width, height, plume);
    render_scene(without, kHeading, format, width, height, f.background);
    f.pixels.resize(plume.size());
    std::mt19937 rng(kNoiseSeed);
    std::normal_distribution<double> gauss(0.0, 1.0);
    for (std::size_t i = 0; i < plume.size(); ++i) {
        const double bg = f.background[i];
        const double faint = bg + kPlumeStrength * (plume[i] - bg);
        double noise_read = 0;
        double noise_shot = 0;
        if (noisy) {
            noise_read = kReadNoiseDn * gauss(rng);
            noise_shot = gauss(rng);
        }
        // Shot noise scales with each image's own signal; both share the same draws.
        f.pixels[i] = clamp_dn(faint + noise_read + std::sqrt(kShotGainDn * faint) * noise_shot);
        f.background[i] = clamp_dn(bg + noise_read + std::sqrt(kShotGainDn * bg) * noise_shot);
    }
    return f;
}

/// How a decoded frame compares with what was encoded.
struct Fidelity {
    int max_error = 0;              ///< largest |decoded - original|, DN
    double rms_error = 0;           ///< over the whole frame, DN
    double plume_kept = 1;          ///< plume signal found in the decoded frame, 1 = all of it
    double plume_error = 0;         ///< RMS error over the plume / RMS plume signal
    double plume_error_4x4 = 0;     ///< the same on 4x4 block means (a detector's downscaled view)
    std::size_t plume_samples = 0;  ///< samples where the plume adds at least 2 DN
};

/// plume_error_4x4: a detector looks at a downscaled frame, where pixel noise (and a codec
/// that smooths it) averages out but a plume's lost contrast does not. Over the 4x4 blocks
/// whose mean plume signal is at least 1 DN, per channel.
inline double block_plume_error(const SettingsFrame& f, const std::vector<std::uint8_t>& decoded) {
    const std::size_t ch = f.format == PixelFormat::Mono8 ? 1 : 3;
    double signal_sq = 0, err_sq = 0;
    for (std::size_t by = 0; by + 4 <= f.height; by += 4) {
        for (std::size_t bx = 0; bx + 4 <= f.width; bx += 4) {
            for (std::size_t c = 0; c < ch; ++c) {
                double signal = 0, err = 0;
                for (std::size_t y = by; y < by + 4; ++y) {
                    for (std::size_t x = bx; x < bx + 4; ++x) {
                        const std::size_t i = (y * f.width + x) * ch + c;
                        signal += static_cast<int>(f.pixels[i]) - f.background[i];
                        err += static_cast<int>(decoded[i]) - f.pixels[i];
                    }
                }
                if (std::abs(signal / 16) < 1) continue;
                signal_sq += signal * signal;
                err_sq += err * err;
            }
        }
    }
    return signal_sq > 0 ? std::sqrt(err_sq / signal_sq) : 0;
}

/// Plume samples are those where the noise-free plume adds >= 2 DN; "kept" is the least-
/// squares gain of (decoded - background) on the plume's signal.
inline Fidelity measure_fidelity(const SettingsFrame& f, const std::vector<std::uint8_t>& decoded) {
    Fidelity r;
    double sq = 0, plume_sq = 0, plume_err_sq = 0, plume_dot = 0;
    for (std::size_t i = 0; i < f.pixels.size(); ++i) {
        const int err = static_cast<int>(decoded[i]) - f.pixels[i];
        r.max_error = std::max(r.max_error, std::abs(err));
        sq += double(err) * err;
        const int signal = static_cast<int>(f.pixels[i]) - f.background[i];
        if (std::abs(signal) < 2) continue;
        ++r.plume_samples;
        plume_sq += double(signal) * signal;
        plume_err_sq += double(err) * err;
        plume_dot += double(static_cast<int>(decoded[i]) - f.background[i]) * signal;
    }
    r.rms_error = std::sqrt(sq / static_cast<double>(f.pixels.size()));
    if (plume_sq > 0) {
        r.plume_kept = plume_dot / plume_sq;
        r.plume_error = std::sqrt(plume_err_sq / plume_sq);
    }
    r.plume_error_4x4 = block_plume_error(f, decoded);
    return r;
}

}  // namespace fg::bench
