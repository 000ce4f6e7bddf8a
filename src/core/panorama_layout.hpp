#pragma once
// The panorama's geometry (issue 14, docs/delivery.md "Panorama"): where each stop of a
// [sweep] headings plan goes in one 360-degree strip per camera. Pure.
//
//   spacing     the smallest angle between two adjacent plan headings, around the circle
//   tile        a stop's frame as displayed, shrunk to `tile_height` rows (aspect kept)
//   px_per_deg  tile width / spacing: the closest two stops' tiles just touch
//   strip       round(360 x px_per_deg) columns; a tile is centred at heading x px_per_deg
//               and wraps across 0/360 degrees; columns no tile covers stay black
//
// A strip wider than kMaxPanoramaWidth (a plan of many close stops) shrinks every tile
// by the same factor so it fits.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace fg {

/// Widest strip made, px: 360 stops 1 degree apart at 256 px tiles would be ~77 000.
inline constexpr std::uint32_t kMaxPanoramaWidth = 32768;

/// The smallest angle (degrees, (0, 360]) between two adjacent distinct headings around
/// the circle; 360 for a single heading (or all the same). Headings in [0, 360).
double panorama_spacing(const std::vector<double>& headings);

struct TileSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    bool operator==(const TileSize&) const = default;
};

/// The tile of a frame shown `shown_width` x `shown_height`: `tile_height` rows, the
/// width rounded to the nearest pixel (at least 1), both shrunk together when the strip
/// would pass kMaxPanoramaWidth. {0, 0} for an empty frame or plan.
TileSize panorama_tile_size(std::uint32_t shown_width, std::uint32_t shown_height,
                            std::uint32_t tile_height, const std::vector<double>& headings);

struct PanoramaLayout {
    double px_per_deg = 0.0;
    std::uint32_t width = 0;   ///< strip columns
    std::uint32_t height = 0;  ///< strip rows (the tile height)
    /// Per plan stop: the column of its tile's left edge, in [0, width); a tile whose
    /// right edge passes `width` continues at column 0.
    std::vector<std::uint32_t> left;
};

/// The strip for `headings` (the plan's stops, in plan order) with tiles of `tile`.
PanoramaLayout panorama_layout(const std::vector<double>& headings, TileSize tile);

/// The plan stop (index) nearest `heading_deg`, if it is within half the spacing of it
/// (a frame taken elsewhere, e.g. an operator's `point`, belongs to no stop).
std::optional<std::size_t> nearest_stop(const std::vector<double>& headings, double heading_deg);

}  // namespace fg
