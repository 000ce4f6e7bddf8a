#include "sim/scene_renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/heading.hpp"

namespace fg {
namespace {

// Speed: everything that depends only on the column (azimuth: skylines, noise
// lattice, plume offset) or only on the row (elevation: sky colour, haze,
// plume width) is computed once per column or row; a pixel costs a few
// multiplies and hashes, no trigonometry.

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;

// Noise lattices: an integer number of cells per 360° so textures wrap at 0/360.
constexpr std::uint32_t kCoarseCells = 240;  // 1.5° patches (vegetation, rock)
constexpr std::uint32_t kFineCells = 1920;   // 0.19° grain
constexpr std::uint32_t kPlumeCells = 900;   // 0.4° puffs in the smoke

// The camera looks slightly up, so the horizon sits below the middle row.
constexpr double kCentreElevationDeg = 3.0;

// The plume: base just below the skyline at its bearing, widening as it rises.
constexpr double kPlumeBelowSkylineDeg = 1.2;
constexpr double kPlumeHeightDeg = 12.0;
constexpr double kPlumeBaseHalfWidthDeg = 0.35;
constexpr double kPlumeSpreadPerDeg = 0.22;   // half-width growth per degree of rise
constexpr double kPlumeDriftPerDeg2 = 0.012;  // wind lean: offset grows with rise^2

struct Rgb {
    float r, g, b;
};

Rgb mix(Rgb a, Rgb b, float t) {
    return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

Rgb scale(Rgb a, float k) {
    return {a.r * k, a.g * k, a.b * k};
}

float smoothstep01(float t) {
    t = std::clamp(t, 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

double wrap180(double deg) {
    double d = normalize_heading(deg);
    return d >= 180.0 ? d - 360.0 : d;
}

std::uint64_t splitmix64(std::uint64_t& state) {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double unit_random(std::uint64_t& state) {
    return static_cast<double>(splitmix64(state) >> 11) * (1.0 / 9007199254740992.0);
}

/// Uniform value in [0, 1) for an integer lattice point.
float lattice_value(std::uint32_t ix, std::int32_t iy, std::uint32_t salt) {
    std::uint32_t h = ix * 0x8da6b343u ^ static_cast<std::uint32_t>(iy) * 0xd8163841u ^ salt;
    h ^= h >> 15;
    h *= 0x2c1b3c6du;
    h ^= h >> 12;
    h *= 0x297a2d39u;
    h ^= h >> 15;
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

struct Wave {
    int period;  // cycles per 360°: an integer, so the sum wraps seamlessly
    double amp_deg;
    double phase;
};

constexpr std::size_t kWaves = 8;

struct Ridge {
    double base_deg = 0;
    std::array<Wave, kWaves> waves{};
};

Ridge make_ridge(std::uint64_t& rng, double base_deg, const std::array<int, kWaves>& periods,
                 const std::array<double, kWaves>& amps) {
    Ridge r;
    r.base_deg = base_deg;
    for (std::size_t i = 0; i < kWaves; ++i) {
        double jitter = 0.6 + 0.4 * unit_random(rng);  // keeps sum(amp) <= the nominal
        r.waves[i] = {periods[i], amps[i] * jitter, 2.0 * kPi * unit_random(rng)};
    }
    return r;
}

double ridge_at(const Ridge& r, double az_deg) {
    double a = az_deg * kDegToRad;
    double e = r.base_deg;
    for (const Wave& w : r.waves)
        e += w.amp_deg * std::sin(w.period * a + w.phase);
    return e;
}

/// Everything the seed decides.
struct Terrain {
    Ridge near, far;
    std::uint32_t salt_coarse, salt_fine, salt_plume;
};

Terrain make_terrain(std::uint32_t seed) {
    std::uint64_t rng = 0x5eed0000ULL ^ seed;
    Terrain t;
    // Near: 4.5° +- 4.37° at most, so it always stays above the horizon.
    t.near = make_ridge(rng, 4.5, {1, 2, 3, 5, 8, 13, 21, 34},
                        {0.9, 0.8, 0.7, 0.6, 0.6, 0.4, 0.25, 0.12});
    // Far: higher and smoother, peeking over the near ridge in places.
    t.far = make_ridge(rng, 6.5, {1, 3, 4, 7, 11, 17, 29, 47},
                       {1.6, 1.0, 0.7, 0.5, 0.35, 0.2, 0.1, 0.05});
    t.salt_coarse = static_cast<std::uint32_t>(splitmix64(rng));
    t.salt_fine = static_cast<std::uint32_t>(splitmix64(rng));
    t.salt_plume = static_cast<std::uint32_t>(splitmix64(rng));
    return t;
}

/// One axis of a noise lookup: the two lattice indices and the eased fraction.
struct AzLattice {
    std::uint32_t i0, i1;
    float f;
};
struct ElLattice {
    std::int32_t i0;
    float f;
};

std::uint32_t wrap_cell(std::int64_t i, std::uint32_t cells) {
    std::int64_t m = i % static_cast<std::int64_t>(cells);
    return static_cast<std::uint32_t>(m < 0 ? m + cells : m);
}

AzLattice az_lattice(double az_deg, std::uint32_t cells) {
    double u = az_deg / 360.0 * cells;
    double fl = std::floor(u);
    std::uint32_t i0 = wrap_cell(static_cast<std::int64_t>(fl), cells);
    return {i0, (i0 + 1) % cells, smoothstep01(static_cast<float>(u - fl))};
}

ElLattice el_lattice(double el_deg, std::uint32_t cells) {
    double v = el_deg / 360.0 * cells;
    double fl = std::floor(v);
    return {static_cast<std::int32_t>(fl), smoothstep01(static_cast<float>(v - fl))};
}

float value_noise(const AzLattice& a, const ElLattice& e, std::uint32_t salt) {
    float v00 = lattice_value(a.i0, e.i0, salt);
    float v10 = lattice_value(a.i1, e.i0, salt);
    float v01 = lattice_value(a.i0, e.i0 + 1, salt);
    float v11 = lattice_value(a.i1, e.i0 + 1, salt);
    float top = v00 + (v10 - v00) * a.f;
    float bottom = v01 + (v11 - v01) * a.f;
    return top + (bottom - top) * e.f;
}

/// A noise octave across the view. The land textures are looked up per row:
/// the cells the view spans are interpolated vertically once per row, so a
/// pixel only interpolates horizontally between two cached values.
struct NoiseOctave {
    std::uint32_t cells = 0;  // per 360°
    std::uint32_t salt = 0;
    std::int64_t first = 0;  // unwrapped index of the cell under column 0
    std::size_t span = 0;    // cells the view touches, plus one
    std::vector<float> row;  // vertically interpolated values for the current row
};

/// Column-side lookup into a NoiseOctave: cell offset from `first` and fraction.
struct NoiseTap {
    std::uint32_t k;
    float f;
};

void fill_row(NoiseOctave& o, double el_deg) {
    ElLattice e = el_lattice(el_deg, o.cells);
    o.row.resize(o.span);
    for (std::size_t k = 0; k < o.span; ++k) {
        std::uint32_t i = wrap_cell(o.first + static_cast<std::int64_t>(k), o.cells);
        float a = lattice_value(i, e.i0, o.salt);
        float b = lattice_value(i, e.i0 + 1, o.salt);
        o.row[k] = a + (b - a) * e.f;
    }
}

float sample(const NoiseOctave& o, NoiseTap t) {
    float a = o.row[t.k];
    return a + (o.row[t.k + 1] - a) * t.f;
}

struct Column {
    float near_el, far_el;  // skyline elevations, degrees
    float plume_delta;      // azimuth minus smoke bearing, degrees in [-180, 180)
    NoiseTap coarse, fine;
    AzLattice plume;
};

struct Row {
    float el;    // degrees above the horizon
    Rgb sky;     // sky colour at this elevation
    float haze;  // how much distance haze the land gets here
    ElLattice plume;
    float plume_centre, plume_half, plume_alpha;  // alpha 0: no smoke on this row
};

/// The land texture octaves for one view.
struct LandNoise {
    NoiseOctave coarse, fine;
};

/// Sets o.first/o.span for the view and returns each column's tap.
std::vector<NoiseTap> make_taps(NoiseOctave& o, const std::vector<double>& az_unwrapped) {
    std::vector<NoiseTap> taps(az_unwrapped.size());
    for (std::size_t x = 0; x < taps.size(); ++x) {
        double u = az_unwrapped[x] / 360.0 * o.cells;
        double fl = std::floor(u);
        if (x == 0) o.first = static_cast<std::int64_t>(fl);
        auto k = static_cast<std::uint32_t>(static_cast<std::int64_t>(fl) - o.first);
        taps[x] = {k, smoothstep01(static_cast<float>(u - fl))};
        o.span = std::max<std::size_t>(o.span, k + 2);
    }
    return taps;
}

std::vector<Column> make_columns(const Terrain& t, const SceneParams& p, double heading,
                                 std::uint32_t w, LandNoise& noise) {
    const double px = p.fov_deg / w;
    const double bearing = normalize_heading(p.smoke_bearing_deg);
    std::vector<double> az(w);  // unwrapped, so lattice cells increase left to right
    for (std::uint32_t x = 0; x < w; ++x)
        az[x] = heading + (x + 0.5 - w / 2.0) * px;
    noise.coarse = {kCoarseCells, t.salt_coarse, 0, 0, {}};
    noise.fine = {kFineCells, t.salt_fine, 0, 0, {}};
    const auto coarse = make_taps(noise.coarse, az);
    const auto fine = make_taps(noise.fine, az);
    std::vector<Column> cols(w);
    for (std::uint32_t x = 0; x < w; ++x) {
        double a = normalize_heading(az[x]);
        cols[x] = {static_cast<float>(ridge_at(t.near, a)),
                   static_cast<float>(ridge_at(t.far, a)),
                   static_cast<float>(wrap180(a - bearing)),
                   coarse[x],
                   fine[x],
                   az_lattice(a, kPlumeCells)};
    }
    return cols;
}

Rgb sky_colour(double el) {
    constexpr Rgb horizon{188, 206, 226}, zenith{58, 104, 178};
    float t = static_cast<float>(std::clamp(el / 30.0, 0.0, 1.0));
    return mix(horizon, zenith, std::sqrt(t));
}

void set_plume(Row& r, double el, double base_el) {
    double rise = el - base_el;
    r.plume_alpha = 0;
    if (rise < 0 || rise > kPlumeHeightDeg) return;
    r.plume_half = static_cast<float>(kPlumeBaseHalfWidthDeg + kPlumeSpreadPerDeg * rise);
    r.plume_centre =
        static_cast<float>(kPlumeDriftPerDeg2 * rise * rise + 0.15 * std::sin(rise * 0.9));
    float fade_in = smoothstep01(static_cast<float>(rise / 0.6));
    float fade_out = 1.0f - smoothstep01(static_cast<float>((rise - (kPlumeHeightDeg - 5)) / 5));
    r.plume_alpha = 0.85f * fade_in * fade_out;
}

std::vector<Row> make_rows(const Terrain& t, const SceneParams& p, std::uint32_t w,
                           std::uint32_t h) {
    std::vector<Row> rows(h);
    const double px = p.fov_deg / w;
    const double base_el =
        ridge_at(t.near, normalize_heading(p.smoke_bearing_deg)) - kPlumeBelowSkylineDeg;
    for (std::uint32_t y = 0; y < h; ++y) {
        double el = kCentreElevationDeg + (h / 2.0 - y - 0.5) * px;
        Row& r = rows[y];
        r.el = static_cast<float>(el);
        r.sky = sky_colour(el);
        // Land near the skyline is kilometres away and hazy; the foreground is clear.
        r.haze = static_cast<float>(0.3 * std::exp(std::min(el, 0.0) / 6.0));
        r.plume = el_lattice(el, kPlumeCells);
        set_plume(r, el, base_el);
    }
    return rows;
}

/// Fraction of the pixel below an edge at `edge_el`: a one-pixel soft edge.
float coverage(float edge_el, float el, float inv_px) {
    return std::clamp((edge_el - el) * inv_px + 0.5f, 0.0f, 1.0f);
}

Rgb land_colour(const Column& c, const Row& r, const LandNoise& n) {
    constexpr Rgb forest{52, 78, 44}, earth{118, 100, 72}, haze{188, 206, 226};
    float patch = sample(n.coarse, c.coarse);
    float grain = sample(n.fine, c.fine);
    Rgb base = scale(mix(forest, earth, smoothstep01(patch * 1.3f - 0.15f)), 0.75f + 0.5f * grain);
    return mix(base, haze, r.haze);
}

Rgb shade(const Column& c, const Row& r, const LandNoise& n, std::uint32_t plume_salt,
          float inv_px) {
    constexpr Rgb far_ridge{155, 172, 198}, smoke{206, 204, 201};
    Rgb col = r.sky;
    float far = coverage(c.far_el, r.el, inv_px);
    if (far > 0) col = mix(col, far_ridge, far);
    float near = coverage(c.near_el, r.el, inv_px);
    if (near > 0) col = mix(col, land_colour(c, r, n), near);
    if (r.plume_alpha > 0) {
        float d = std::abs(c.plume_delta - r.plume_centre) / r.plume_half;
        if (d < 1.0f) {
            float body = (1.0f - d * d) * (1.0f - d * d);
            float puff = value_noise(c.plume, r.plume, plume_salt);
            col = mix(col, smoke, r.plume_alpha * body * (0.6f + 0.4f * puff));
        }
    }
    return col;
}

std::uint8_t to_byte(float v) {
    return static_cast<std::uint8_t>(std::clamp(v, 0.0f, 255.0f) + 0.5f);
}

void validate(const SceneParams& p, double heading, std::uint32_t w, std::uint32_t h) {
    auto fail = [](const std::string& what) {
        throw std::invalid_argument("render_scene: " + what);
    };
    if (w == 0 || h == 0 || w > kMaxSceneSide || h > kMaxSceneSide)
        fail("size " + std::to_string(w) + "x" + std::to_string(h) + ", allowed 1.." +
             std::to_string(kMaxSceneSide) + " per side");
    if (!(p.fov_deg > 0 && p.fov_deg <= 360))
        fail("fov_deg = " + std::to_string(p.fov_deg) + ", allowed (0, 360]");
    if (!std::isfinite(heading)) fail("heading_deg is not finite");
    if (!std::isfinite(p.smoke_bearing_deg)) fail("smoke_bearing_deg is not finite");
}

}  // namespace

double skyline_elevation_deg(std::uint32_t seed, double azimuth_deg) {
    return ridge_at(make_terrain(seed).near, normalize_heading(azimuth_deg));
}

void render_scene(const SceneParams& p, double heading_deg, PixelFormat fmt, std::uint32_t w,
                  std::uint32_t h, std::vector<std::uint8_t>& out) {
    validate(p, heading_deg, w, h);
    const Terrain terrain = make_terrain(p.seed);
    LandNoise noise;
    const auto cols = make_columns(terrain, p, normalize_heading(heading_deg), w, noise);
    const auto rows = make_rows(terrain, p, w, h);
    const float inv_px = static_cast<float>(w / p.fov_deg);
    const bool mono = fmt == PixelFormat::Mono8;
    out.resize(static_cast<std::size_t>(w) * h * static_cast<std::size_t>(channels(fmt)));
    std::uint8_t* dst = out.data();
    for (const Row& r : rows) {
        fill_row(noise.coarse, r.el);
        fill_row(noise.fine, r.el);
        for (const Column& c : cols) {
            Rgb v = shade(c, r, noise, terrain.salt_plume, inv_px);
            if (mono) {
                *dst++ = to_byte(0.299f * v.r + 0.587f * v.g + 0.114f * v.b);
            } else {
                *dst++ = to_byte(v.r);
                *dst++ = to_byte(v.g);
                *dst++ = to_byte(v.b);
            }
        }
    }
}

}  // namespace fg
