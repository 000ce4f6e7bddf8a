#pragma once
// [delivery] panorama* and the [sweep] plan -> the panorama's settings (docs/delivery.md
// "Panorama"). Pure: a firmware plan has no known stops, so no panorama.

#include "core/config.hpp"
#include "io/panorama_maker.hpp"

namespace fg {

PanoramaSettings panorama_settings(const Config& c);

}  // namespace fg
