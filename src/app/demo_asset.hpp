#pragma once
// --demo: where the bundled image test_smoke.jxl is and what size it shows.
//
// Search order (the first existing file wins; docs/demo-and-display.md):
//   1. $FIREGIMBAL_DEMO_FILE, when set: that file and nothing else;
//   2. <dir of the running executable>/../share/firegimbal/test_smoke.jxl (installed);
//   3. <dir of the running executable>/test_smoke.jxl (a copy next to the binary);
//   4. FG_ASSETS_DIR/test_smoke.jxl, the source tree's assets/ (compile definition).
//
// Errors: a missing or unreadable file, or one that is not a JPEG XL image, throws
// ConfigError naming every place searched (main exits 78); nothing runs without it.

#include <cstdint>
#include <filesystem>
#include <vector>

namespace fg {

struct DemoAsset {
    std::filesystem::path path;
    std::uint32_t width = 0;  ///< as displayed, after the stored orientation
    std::uint32_t height = 0;
};

/// The places find_demo_asset() looks, in order, given the environment variable's
/// value (empty: unset) and the running executable's folder.
std::vector<std::filesystem::path> demo_asset_candidates(const std::string& env_value,
                                                         const std::filesystem::path& exe_dir);

/// Reads the JPEG XL header of `path`; throws ConfigError when it is not a readable JXL image.
DemoAsset probe_demo_asset(const std::filesystem::path& path);

/// The first candidate that exists, probed. Throws ConfigError listing the candidates.
DemoAsset find_demo_asset();

}  // namespace fg
