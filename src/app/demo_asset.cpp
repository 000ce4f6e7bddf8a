#include "app/demo_asset.hpp"

#include <jxl/decode.h>

#include <cstdlib>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "core/config.hpp"  // ConfigError

#ifndef FG_ASSETS_DIR
#define FG_ASSETS_DIR ""
#endif

namespace fg {

namespace {

namespace fs = std::filesystem;

constexpr const char* kAssetName = "test_smoke.jxl";
constexpr const char* kEnvVar = "FIREGIMBAL_DEMO_FILE";

struct DecoderDeleter {
    void operator()(JxlDecoder* d) const { JxlDecoderDestroy(d); }
};

fs::path executable_dir() {
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    return ec ? fs::path() : exe.parent_path();
}

std::vector<std::uint8_t> read_all(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError("--demo: cannot read " + path.string());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The basic info event carries the size before orientation; 5..8 transpose it.
DemoAsset size_from_header(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
    const auto bad = [&](const std::string& why) {
        return ConfigError("--demo: " + path.string() + " is not a usable JPEG XL image (" + why +
                           "); regenerate it with scripts/make-test-smoke.sh");
    };
    if (JxlSignatureCheck(bytes.data(), bytes.size()) < JXL_SIG_CODESTREAM) {
        throw bad("no JPEG XL signature");
    }
    std::unique_ptr<JxlDecoder, DecoderDeleter> dec(JxlDecoderCreate(nullptr));
    if (!dec) throw bad("JxlDecoderCreate failed");
    if (JxlDecoderSubscribeEvents(dec.get(), JXL_DEC_BASIC_INFO) != JXL_DEC_SUCCESS ||
        JxlDecoderSetInput(dec.get(), bytes.data(), bytes.size()) != JXL_DEC_SUCCESS) {
        throw bad("decoder set-up failed");
    }
    JxlDecoderCloseInput(dec.get());
    if (JxlDecoderProcessInput(dec.get()) != JXL_DEC_BASIC_INFO) throw bad("header unreadable");
    JxlBasicInfo info;
    if (JxlDecoderGetBasicInfo(dec.get(), &info) != JXL_DEC_SUCCESS) throw bad("no basic info");
    const bool transposed = info.orientation > JXL_ORIENT_FLIP_VERTICAL;
    return DemoAsset{path, transposed ? info.ysize : info.xsize,
                     transposed ? info.xsize : info.ysize};
}

}  // namespace

std::vector<fs::path> demo_asset_candidates(const std::string& env_value, const fs::path& exe_dir) {
    if (!env_value.empty()) return {fs::path(env_value)};
    std::vector<fs::path> v;
    if (!exe_dir.empty()) {
        v.push_back(exe_dir.parent_path() / "share" / "firegimbal" / kAssetName);
        v.push_back(exe_dir / kAssetName);
    }
    if (const std::string src = FG_ASSETS_DIR; !src.empty())
        v.push_back(fs::path(src) / kAssetName);
    return v;
}

DemoAsset probe_demo_asset(const fs::path& path) {
    const std::vector<std::uint8_t> bytes = read_all(path);
    if (bytes.empty()) throw ConfigError("--demo: " + path.string() + " is empty");
    return size_from_header(path, bytes);
}

DemoAsset find_demo_asset() {
    const char* env = std::getenv(kEnvVar);
    const std::vector<fs::path> candidates =
        demo_asset_candidates(env ? env : "", executable_dir());
    std::string searched;
    for (const fs::path& p : candidates) {
        std::error_code ec;
        if (fs::is_regular_file(p, ec)) return probe_demo_asset(p);
        searched += (searched.empty() ? "" : ", ") + p.string();
    }
    throw ConfigError(std::string("--demo: the bundled image ") + kAssetName +
                      " was not found; looked in: " + searched + " (set " + kEnvVar +
                      "=PATH, or install it to <prefix>/share/firegimbal/)");
}

}  // namespace fg
