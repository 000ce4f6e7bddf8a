#include "io/panorama_maker.hpp"

#include <algorithm>
#include <exception>
#include <string_view>
#include <system_error>
#include <utility>

#include "core/panorama_message.hpp"
#include "io/atomic_writer.hpp"
#include "io/jxl_encoder.hpp"
#include "io/preview_encoder.hpp"  // kPreviewEffort

namespace fg {

namespace {

namespace fs = std::filesystem;

// Later names (<ms>+1, ...) tried when <ms>.jxl exists (only after a clock step back).
constexpr int kMaxPanoramaNames = 100;

std::optional<UnixMs> panorama_ms(const std::string& name) {
    if (!name.ends_with(".jxl") || name.size() <= 4 || name.size() > 23) return std::nullopt;
    UnixMs ms = 0;
    for (char c : std::string_view(name).substr(0, name.size() - 4)) {
        if (c < '0' || c > '9') return std::nullopt;
        ms = ms * 10 + (c - '0');
    }
    return ms;
}

}  // namespace

std::string prune_panoramas(const fs::path& folder, std::size_t keep) {
    std::vector<std::pair<UnixMs, fs::path>> files;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        std::error_code e;
        if (!entry.is_regular_file(e)) continue;
        if (auto ms = panorama_ms(entry.path().filename().string()))
            files.emplace_back(*ms, entry.path());
    }
    if (ec) return "cannot list " + folder.string() + ": " + ec.message();
    if (files.size() <= keep) return {};
    std::sort(files.begin(), files.end());
    std::string first_error;
    for (std::size_t i = 0; i + keep < files.size(); ++i) {
        std::error_code e;
        if (!fs::remove(files[i].second, e) && e && first_error.empty())
            first_error = "cannot delete " + files[i].second.string() + ": " + e.message();
    }
    return first_error;
}

PanoramaMaker::PanoramaMaker(fs::path root, PanoramaSettings settings, FileOps file_ops)
    : dir_(std::move(root) / kPanoramaFolder),
      file_ops_(std::move(file_ops)),
      settings_(std::move(settings)) {
    remove_stale_temp_files(dir_);  // the same <folder>/<camera>/ layout as the images
}

void PanoramaMaker::set(PanoramaSettings settings) {
    std::lock_guard lock(mu_);
    if (settings.stops != settings_.stops || settings.tile_height != settings_.tile_height ||
        !settings.enabled) {
        cameras_.clear();  // the laps' numbers start again too: "lap" is per layout
        ++generation_;
    }
    settings_ = std::move(settings);
}

PanoramaSettings PanoramaMaker::settings() const {
    std::lock_guard lock(mu_);
    return settings_;
}

std::optional<MadePanorama> PanoramaMaker::offer(const Frame& frame, const SavedFrame& saved) {
    try {
        PanoramaSettings s;
        std::uint64_t generation = 0;
        {
            std::lock_guard lock(mu_);
            s = settings_;
            generation = generation_;
        }
        if (!s.enabled || s.stops.empty()) return std::nullopt;
        const auto stop = nearest_stop(s.stops, saved.heading_deg);
        if (!stop) return std::nullopt;  // taken away from the plan's stops
        const DisplayedSize shown = displayed_size(frame);
        PanoramaTile tile = make_panorama_tile(
            frame, panorama_tile_size(shown.width, shown.height, s.tile_height, s.stops));
        tile.unix_ms = saved.unix_ms;  // the name the pool actually used
        std::map<std::size_t, PanoramaTile> lap_tiles;
        std::uint64_t lap = 0;
        {
            std::lock_guard lock(mu_);
            if (generation != generation_) return std::nullopt;  // a reload restarted the laps
            CameraLap& c = cameras_.try_emplace(saved.camera, s.stops.size()).first->second;
            switch (c.lap.on_tile(*stop)) {
                case LapStep::Drop:
                    return std::nullopt;
                case LapStep::Keep:
                    c.tiles.insert_or_assign(*stop, std::move(tile));
                    return std::nullopt;
                case LapStep::KeepThenCompose:
                    c.tiles.insert_or_assign(*stop, std::move(tile));
                    lap_tiles.swap(c.tiles);
                    break;
                case LapStep::ComposeThenKeep:
                    lap_tiles.swap(c.tiles);
                    c.tiles.insert_or_assign(*stop, std::move(tile));
                    break;
            }
            if (lap_tiles.empty()) return std::nullopt;
            lap = ++c.laps;
        }
        return finish(saved.camera, s, std::move(lap_tiles), lap);
    } catch (const std::exception& e) {  // OpenCV or an allocation: the worker must go on
        MadePanorama failed;
        failed.camera = saved.camera;
        failed.error = std::string("panorama: tile of ") + saved.relative_path + ": " + e.what();
        return failed;
    }
}

MadePanorama PanoramaMaker::finish(const std::string& camera, const PanoramaSettings& s,
                                   std::map<std::size_t, PanoramaTile> tiles, std::uint64_t lap) {
    MadePanorama made;
    made.camera = camera;
    made.lap = lap;
    made.tiles = tiles.size();
    Frame strip = compose_panorama(s.stops, tiles);
    strip.camera = camera;
    made.unix_ms = strip.tag.unix_ms;
    made.width = strip.width;
    made.height = strip.height;
    JxlFrameEncoder encoder;  // per strip: offer() runs on several workers at once
    std::vector<std::uint8_t> jxl;
    const JxlSettings settings{kPanoramaDistance, kPreviewEffort, JxlEncoderKind::Libjxl};
    if (std::string err = encoder.encode(strip, settings, jxl); !err.empty()) {
        made.error = "panorama: " + err;
        return made;
    }
    const fs::path folder = dir_ / camera;
    for (int attempt = 0; attempt < kMaxPanoramaNames && made.relative_path.empty(); ++attempt) {
        const std::string name = std::to_string(made.unix_ms + attempt) + ".jxl";
        const WriteOutcome out = write_file_atomically(folder / name, jxl, file_ops_);
        if (out.status == WriteStatus::Exists) continue;
        if (!out.ok()) {
            made.error = "panorama: " + out.error;
            return made;
        }
        made.unix_ms += attempt;
        made.relative_path = std::string(kPanoramaFolder) + "/" + camera + "/" + name;
        made.warning = out.warning;
    }
    if (made.relative_path.empty()) {
        made.error = "panorama: no free file name under " + folder.string();
        return made;
    }
    if (std::string err = prune_panoramas(folder, s.keep); !err.empty() && made.warning.empty())
        made.warning = err;
    PanoramaHeader h{camera, made.unix_ms, made.width, made.height, 0, s.stops, lap};
    made.payload = panorama_payload(
        std::move(h), std::string_view(reinterpret_cast<const char*>(jxl.data()), jxl.size()));
    return made;
}

}  // namespace fg
