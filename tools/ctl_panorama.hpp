#pragma once
// `panorama [--camera NAME] -o FILE.png`: the newest panorama the tower keeps retained on
// Panorama/<camera> (docs/delivery.md "Panorama"), decoded with libjxl and written as PNG
// with OpenCV. Without --camera: the first camera's that the broker delivers.

#include <string>

#include "ctl_client.hpp"
#include "ctl_options.hpp"

namespace fg::ctl {

int run_panorama(const Options& options, Client& client);

}  // namespace fg::ctl
