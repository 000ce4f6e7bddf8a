#include "io/saved_file_scan.hpp"

#include <jxl/decode.h>
#include <jxl/decode_cxx.h>

#include <fstream>
#include <system_error>

#include "core/panorama_message.hpp"  // kPanoramaFolder

namespace fg {

namespace {

namespace fs = std::filesystem;

// The basic info sits in the first few hundred bytes; read more only if it does not.
constexpr std::size_t kFirstRead = 64 * 1024;

std::string read_prefix(const fs::path& file, std::size_t max) {
    std::ifstream in(file, std::ios::binary);
    std::string bytes(max, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(max));
    bytes.resize(static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
    return bytes;
}

/// Displayed size from the header in `bytes`; error text when it is not there.
std::string basic_info(const std::string& bytes, SavedFileInfo& out) {
    JxlDecoderPtr dec = JxlDecoderMake(nullptr);
    if (!dec) return "JxlDecoderCreate failed";
    if (JxlDecoderSubscribeEvents(dec.get(), JXL_DEC_BASIC_INFO) != JXL_DEC_SUCCESS)
        return "JxlDecoderSubscribeEvents failed";
    // Report the coded size and the orientation; the swap below is then ours to make.
    JxlDecoderSetKeepOrientation(dec.get(), JXL_TRUE);
    JxlDecoderSetInput(dec.get(), reinterpret_cast<const std::uint8_t*>(bytes.data()),
                       bytes.size());
    const JxlDecoderStatus status = JxlDecoderProcessInput(dec.get());
    if (status == JXL_DEC_NEED_MORE_INPUT) return "truncated JPEG XL header";
    if (status != JXL_DEC_BASIC_INFO) return "not a JPEG XL file";
    JxlBasicInfo info;
    if (JxlDecoderGetBasicInfo(dec.get(), &info) != JXL_DEC_SUCCESS)
        return "JxlDecoderGetBasicInfo failed";
    const bool transposed = info.orientation >= JXL_ORIENT_TRANSPOSE;  // 5..8 swap the axes
    out.width = transposed ? info.ysize : info.xsize;
    out.height = transposed ? info.xsize : info.ysize;
    return {};
}

}  // namespace

std::map<std::string, std::vector<std::string>> list_camera_folders(const fs::path& root) {
    return file_names(scan_camera_folders(root));
}

std::map<std::string, std::vector<ListedFile>> scan_camera_folders(const fs::path& root) {
    std::map<std::string, std::vector<ListedFile>> out;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(root, ec)) {
        std::error_code e;
        const std::string name = entry.path().filename().string();
        if (name.starts_with(".") || entry.is_symlink(e) || !entry.is_directory(e)) continue;
        if (name == kPanoramaFolder) continue;  // no camera has that name (config_check)
        auto& files = out[name];
        for (const auto& file : fs::directory_iterator(entry.path(), e)) {
            std::error_code fe;
            if (!file.is_regular_file(fe) || file.is_symlink(fe)) continue;
            const std::uint64_t bytes = file.file_size(fe);
            files.push_back({file.path().filename().string(), fe ? 0 : bytes});
        }
    }
    return out;
}

std::map<std::string, std::vector<std::string>> file_names(
    const std::map<std::string, std::vector<ListedFile>>& scan) {
    std::map<std::string, std::vector<std::string>> out;
    for (const auto& [camera, files] : scan) {
        auto& names = out[camera];
        for (const auto& f : files)
            names.push_back(f.name);
    }
    return out;
}

SavedFileInfo inspect_saved_file(const fs::path& file) {
    SavedFileInfo out;
    std::error_code ec;
    out.bytes = fs::file_size(file, ec);
    if (ec) {
        out.bytes = 0;
        out.error = "cannot read " + file.string() + ": " + ec.message();
        return out;
    }
    out.error = basic_info(read_prefix(file, kFirstRead), out);
    if (out.error == "truncated JPEG XL header" && out.bytes > kFirstRead)
        out.error = basic_info(read_prefix(file, out.bytes), out);
    if (!out.error.empty()) out.error = file.string() + ": " + out.error;
    return out;
}

}  // namespace fg
