#include "io/atomic_writer.hpp"

#include <algorithm>
#include <cctype>
#include <system_error>

namespace fg {
namespace {

namespace fs = std::filesystem;

bool all_digits(std::string_view s) {
    return !s.empty() &&
           std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

void sweep_camera_folder(const fs::path& folder, std::size_t& removed) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        std::error_code e;
        if (entry.is_regular_file(e) && !entry.is_symlink(e) &&
            is_temp_file_name(entry.path().filename().string()) && fs::remove(entry.path(), e)) {
            ++removed;
        }
    }
}

}  // namespace

WriteOutcome write_file_atomically(const fs::path& final_path, std::span<const std::uint8_t> bytes,
                                   const FileOps& ops) {
    return write_file_durably(DurableTarget{final_path, false, true, 0644}, bytes, ops);
}

bool is_temp_file_name(const std::string& name) {
    // "." <digits> ".jxl." <6 mkstemp characters> ".tmp"
    constexpr std::string_view kJxl = ".jxl.";
    constexpr std::string_view kTmp = ".tmp";
    constexpr std::size_t kRandom = 6;
    if (name.size() < 1 + 1 + kJxl.size() + kRandom + kTmp.size() || name.front() != '.' ||
        !name.ends_with(kTmp)) {
        return false;
    }
    const std::size_t jxl = name.size() - kTmp.size() - kRandom - kJxl.size();
    return std::string_view(name).substr(jxl, kJxl.size()) == kJxl &&
           all_digits(std::string_view(name).substr(1, jxl - 1));
}

std::size_t remove_stale_temp_files(const fs::path& root) {
    std::size_t removed = 0;
    std::error_code ec;
    if (!fs::is_directory(root, ec)) return 0;
    for (const auto& entry : fs::directory_iterator(root, ec)) {
        std::error_code e;
        const std::string name = entry.path().filename().string();
        if (entry.is_directory(e) && !entry.is_symlink(e) && !name.starts_with("."))
            sweep_camera_folder(entry.path(), removed);
    }
    return removed;
}

}  // namespace fg
