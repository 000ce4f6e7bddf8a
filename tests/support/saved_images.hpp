#pragma once
// Test support: what the daemon left under its storage root, checked the way a
// ground station would after a fault: every final image decodes with the real
// decoder (`djxl`), nothing else (temp or partial file) is in a camera folder,
// and every image has a CamEvent.
//
//   const auto files = saved_images(tower.storage());      // "RGB/1765....jxl", ...
//   EXPECT_EQ(undecodable(tower.storage(), files, dir), std::vector<std::string>{});
//   EXPECT_EQ(unannounced(files, events(station)), std::vector<std::string>{});

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fg::test {

/// Every final image `<root>/<CAM>/<ms>.jxl` as "CAM/<ms>.jxl", sorted by name
/// (oldest first per camera). Hidden folders (the outbox) and hidden files (the
/// writer's `.<ms>.jxl.XXXXXX.tmp`) are not images. A missing root has none.
std::vector<std::string> saved_images(const std::filesystem::path& root);

/// Everything else in the camera folders ("CAM/name"): temp files, partial files.
std::vector<std::string> stray_files(const std::filesystem::path& root);

/// The files (relative to root) that `djxl` cannot decode, each with djxl's
/// complaint; empty when every one decodes whole.
std::vector<std::string> undecodable(const std::filesystem::path& root,
                                     const std::vector<std::string>& files,
                                     const std::filesystem::path& scratch);

/// The files with no CamEvent (by its "file" field) among `events`.
std::vector<std::string> unannounced(const std::vector<std::string>& files,
                                     const std::vector<nlohmann::json>& events);

}  // namespace fg::test
