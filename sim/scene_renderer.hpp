#pragma once
// The simulated tower's view: a procedural 360° landscape with a smoke plume.
//
// Pure and deterministic: no clock, no file, no global state; the same
// parameters give the same bytes on every run. Geometry is cylindrical: each
// column is an azimuth (increasing to the right, like a compass), each row an
// elevation, with square pixels of fov_deg / width degrees. The horizon
// (elevation 0) is the image's middle row. Everything is periodic in azimuth,
// so heading 0 and 360 render the same and adjacent views join seamlessly.
// docs/simulator-scene.md describes the scene.

#include <cstdint>
#include <vector>

#include "core/frame.hpp"

namespace fg {

struct SceneParams {
    double fov_deg = 40;               ///< horizontal field of view, degrees (0, 360]
    double smoke_bearing_deg = 123.4;  ///< azimuth of the smoke plume, degrees, any finite value
    std::uint32_t seed = 1;            ///< picks the skyline shape and the textures
};

/// Largest width or height render_scene accepts.
inline constexpr std::uint32_t kMaxSceneSide = 16384;

/// Fills `out` (resized to w*h*channels(fmt), rows top to bottom, RGB
/// interleaved) with the view centred on heading_deg. Throws
/// std::invalid_argument naming the bad value (size 0 or above kMaxSceneSide,
/// fov outside (0, 360], non-finite heading or bearing).
void render_scene(const SceneParams& p, double heading_deg, PixelFormat fmt, std::uint32_t w,
                  std::uint32_t h, std::vector<std::uint8_t>& out);

/// Elevation in degrees of the near mountain skyline at an azimuth (seeded,
/// smooth, period 360°). Exposed for tests and for placing the plume.
double skyline_elevation_deg(std::uint32_t seed, double azimuth_deg);

}  // namespace fg
