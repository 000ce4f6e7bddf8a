#include "tests/support/saved_images.hpp"

#include <algorithm>
#include <chrono>
#include <set>

#include "tests/support/process.hpp"

namespace fg::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

bool hidden(const fs::path& p) {
    return p.filename().string().starts_with(".");
}

// Calls f("CAM/name", is_final_image) for each file in the camera folders.
template <typename F>
void each_camera_file(const fs::path& root, F f) {
    std::error_code ec;
    if (!fs::is_directory(root, ec)) return;
    for (const auto& cam : fs::directory_iterator(root)) {
        if (!cam.is_directory() || hidden(cam.path())) continue;
        for (const auto& file : fs::directory_iterator(cam.path())) {
            const std::string rel =
                cam.path().filename().string() + "/" + file.path().filename().string();
            f(rel,
              file.is_regular_file() && !hidden(file.path()) && file.path().extension() == ".jxl");
        }
    }
}

}  // namespace

std::vector<std::string> saved_images(const fs::path& root) {
    std::vector<std::string> v;
    each_camera_file(root, [&](const std::string& rel, bool image) {
        if (image) v.push_back(rel);
    });
    std::sort(v.begin(), v.end());
    return v;
}

std::vector<std::string> stray_files(const fs::path& root) {
    std::vector<std::string> v;
    each_camera_file(root, [&](const std::string& rel, bool image) {
        if (!image) v.push_back(rel);
    });
    return v;
}

std::vector<std::string> undecodable(const fs::path& root, const std::vector<std::string>& files,
                                     const fs::path& scratch) {
    std::vector<std::string> bad;
    const fs::path log = scratch / "djxl-check.log";
    for (const auto& f : files) {
        fs::remove(log);
        // No output file: djxl decodes every pixel and discards them; a truncated or
        // damaged file is an error (exit 1).
        auto p = Process::spawn({"/usr/bin/djxl", (root / f).string(), "--num_threads=1"}, log);
        const auto rc = p.wait_exit(60s);
        if (!rc || *rc != 0) bad.push_back(f + ": " + read_file(log));
    }
    return bad;
}

std::vector<std::string> unannounced(const std::vector<std::string>& files,
                                     const std::vector<nlohmann::json>& events) {
    std::set<std::string> seen;
    for (const auto& e : events)
        seen.insert(e.at("file").get<std::string>());
    std::vector<std::string> v;
    for (const auto& f : files)
        if (!seen.count(f)) v.push_back(f);
    return v;
}

}  // namespace fg::test
