#include "staging_area.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <span>
#include <sstream>

#include "core/config_keys.hpp"
#include "core/config_values.hpp"
#include "io/posix_file.hpp"

namespace fg::ingest {
namespace {

namespace fs = std::filesystem;

WriteOutcome write_bytes(const fs::path& p, std::string_view bytes, bool replace) {
    const auto span = std::span(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
    return write_file_durably(DurableTarget{p, replace, true, 0644}, span, FileOps::system());
}

/// The chunk files of a folder: index -> file name (the first one seen of an index).
std::map<std::uint32_t, fs::path> chunk_files(const fs::path& dir) {
    std::map<std::uint32_t, fs::path> out;
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
        if (const auto c = parse_chunk_file_name(it->path().filename().string()))
            out.try_emplace(c->index, it->path());
    return out;
}

bool all_present(const fs::path& dir, std::uint32_t count) {
    const auto files = chunk_files(dir);
    std::uint32_t n = 0;
    for (const auto& [index, _] : files)
        if (index < count) ++n;
    return n == count;
}

void remove_chunks(const fs::path& dir) {
    std::error_code ec;
    for (const auto& [_, p] : chunk_files(dir))
        fs::remove(p, ec);
}

}  // namespace

std::optional<std::string> read_small_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) return std::nullopt;
    std::ostringstream s;
    s << in.rdbuf();
    if (in.bad()) return std::nullopt;
    return s.str();
}

UnixMs mtime_ms(const fs::path& p) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) return 0;
    return UnixMs{st.st_mtim.tv_sec} * 1000 + st.st_mtim.tv_nsec / 1'000'000;
}

StagingArea::StagingArea(fs::path archive) : archive_(std::move(archive)) {}

fs::path StagingArea::final_path(const ImageId& id) const {
    return archive_ / archive_path(id);
}

fs::path StagingArea::staging_dir(const ImageId& id) const {
    return archive_ / staging_path(id);
}

bool StagingArea::archived(const ImageId& id) const {
    std::error_code ec;
    return fs::exists(final_path(id), ec);
}

std::optional<ChunkHeader> StagingArea::read_layout(const fs::path& dir, const ImageId& id) const {
    const auto text = read_small_file(dir / kLayoutFile);
    if (!text) return std::nullopt;
    return parse_layout(*text, id.text());
}

StagingArea::StageResult StagingArea::stage_chunk(const ImageId& id, const ImageChunk& chunk) {
    StageResult r;
    const fs::path dir = staging_dir(id);
    // Two tries: a worker that claims the folder between our layout and chunk writes
    // renames it away under us; the second try stages into a fresh folder.
    for (int attempt = 0; attempt < 2; ++attempt) {
        if (archived(id)) return {Staged::Archived, false, false, {}};
        auto layout = read_layout(dir, id);
        if (!layout) {
            const auto out = write_bytes(dir / kLayoutFile, layout_text(chunk.header), false);
            if (out.status == WriteStatus::Failed) return {Staged::Failed, false, false, out.error};
            layout = read_layout(dir, id);
            if (!layout) continue;
        }
        if (!same_layout(*layout, chunk.header)) {
            // Another cut of the file (the tower's chunk_kb changed): start it over.
            remove_chunks(dir);
            const auto out = write_bytes(dir / kLayoutFile, layout_text(chunk.header), true);
            if (out.status == WriteStatus::Failed) return {Staged::Failed, false, false, out.error};
            r.restarted = true;
        }
        const fs::path file = dir / chunk_file_name(chunk.header.index, chunk.header.offset);
        const auto out = write_bytes(file, chunk.data, false);
        if (out.status == WriteStatus::Failed) {
            std::error_code ec;
            if (attempt == 0 && !fs::exists(dir / kLayoutFile, ec)) continue;
            return {Staged::Failed, r.restarted, false, out.error};
        }
        r.what = out.status == WriteStatus::Exists ? Staged::Duplicate : Staged::Added;
        r.complete = all_present(dir, chunk.header.count);
        return r;
    }
    return {Staged::Failed, r.restarted, false, "staging " + dir.string() + ": claimed away twice"};
}

std::string StagingArea::mark_expected(const ImageId& id, UnixMs now) {
    const auto out =
        write_bytes(staging_dir(id) / kExpectedFile, time_mark_text("seen_ms", now), false);
    return out.status == WriteStatus::Failed ? out.error : std::string();
}

std::optional<fs::path> StagingArea::claim(const ImageId& id, UnixMs now) {
    const fs::path from = staging_dir(id);
    const fs::path to = from.parent_path() / claim_name(id.ms, now);
    if (::rename(from.c_str(), to.c_str()) != 0) return std::nullopt;
    return to;
}

std::string StagingArea::release(const fs::path& claim_dir, const ImageId& id) {
    const fs::path dir = staging_dir(id);
    if (::rename(claim_dir.c_str(), dir.c_str()) == 0) return {};
    // Chunks arrived since the claim (a resend): merge what the claim holds into them.
    std::error_code ec;
    fs::create_directories(dir, ec);
    for (fs::directory_iterator it(claim_dir, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path target = dir / it->path().filename();
        if (!fs::exists(target)) ::rename(it->path().c_str(), target.c_str());
    }
    fs::remove_all(claim_dir, ec);
    return ec ? "releasing " + claim_dir.string() + ": " + ec.message() : std::string();
}

bool StagingArea::take_fetch(const ImageId& id, std::uint32_t attempt, UnixMs now) {
    const auto out = write_bytes(staging_dir(id) / fetch_mark_name(attempt),
                                 time_mark_text("sent_ms", now), false);
    return out.ok();
}

std::string StagingArea::give_up(const ImageId& id) {
    fs::path to = archive_ / failed_path(id);
    std::error_code ec;
    fs::create_directories(to.parent_path(), ec);
    if (fs::exists(to, ec)) to += "." + std::to_string(mtime_ms(staging_dir(id)));
    fs::rename(staging_dir(id), to, ec);
    return ec ? "moving " + staging_dir(id).string() + " to " + to.string() + ": " + ec.message()
              : std::string();
}

void StagingArea::remove(const fs::path& dir) {
    std::error_code ec;
    fs::remove_all(dir, ec);
}

std::optional<UnixMs> StagingArea::cursor(const std::string& tower) const {
    const auto text = read_small_file(archive_ / cursor_path(tower));
    return text ? parse_time_mark(*text, "until_ms") : std::nullopt;
}

std::string StagingArea::advance_cursor(const std::string& tower, UnixMs until) {
    if (const auto now = cursor(tower); now && *now >= until) return {};
    const auto out =
        write_bytes(archive_ / cursor_path(tower), time_mark_text("until_ms", until), true);
    return out.status == WriteStatus::Failed ? out.error : std::string();
}

std::vector<std::string> StagingArea::archived_towers() const {
    std::vector<std::string> towers;
    std::error_code ec;
    for (fs::directory_iterator t(archive_, ec), end; !ec && t != end; t.increment(ec)) {
        const std::string name = t->path().filename().string();
        // A tower's name, so it can be a topic level (not lost+found, not .ingest).
        if (config::is_name(name, config::kMaxTowerName) && t->is_directory(ec))
            towers.push_back(name);
    }
    return towers;
}

StagedFile StagingArea::inspect(const fs::path& dir, const ImageId& id) const {
    StagedFile f;
    if (const auto layout = read_layout(dir, id)) f.count = layout->count;
    f.last_activity = mtime_ms(dir);
    std::error_code ec;
    std::set<std::uint32_t> present;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        if (const auto c = parse_chunk_file_name(name)) {
            present.insert(c->index);
            f.last_activity = std::max(f.last_activity, mtime_ms(it->path()));
        } else if (const auto n = parse_fetch_mark_name(name); n && *n > f.fetches) {
            f.fetches = *n;
            const auto text = read_small_file(it->path());
            f.last_fetch_at = text ? parse_time_mark(*text, "sent_ms") : std::nullopt;
            if (!f.last_fetch_at) f.last_fetch_at = mtime_ms(it->path());
        } else if (name == kExpectedFile) {
            const auto text = read_small_file(it->path());
            f.expected_at = text ? parse_time_mark(*text, "seen_ms") : std::nullopt;
            if (!f.expected_at) f.expected_at = mtime_ms(it->path());
            f.last_activity = std::max(f.last_activity, *f.expected_at);
        }
    }
    f.present.assign(present.begin(), present.end());
    return f;
}

StagingArea::Scan StagingArea::scan() const {
    Scan out;
    const fs::path root = archive_ / kStagingDir;
    std::error_code ec;
    for (fs::directory_iterator t(root, ec), end; !ec && t != end; t.increment(ec)) {
        const std::string tower = t->path().filename().string();
        if (tower.starts_with(".") || !t->is_directory()) continue;
        std::error_code ec2;
        for (fs::directory_iterator c(t->path(), ec2); !ec2 && c != end; c.increment(ec2)) {
            const std::string camera = c->path().filename().string();
            std::error_code ec3;
            for (fs::directory_iterator e(c->path(), ec3); !ec3 && e != end; e.increment(ec3)) {
                const std::string name = e->path().filename().string();
                if (const auto ms = parse_staging_name(name)) {
                    const ImageId id{tower, camera, *ms};
                    out.files.push_back({id, e->path(), inspect(e->path(), id)});
                } else if (const auto claim = parse_claim_name(name)) {
                    out.claims.push_back({ImageId{tower, camera, claim->ms}, e->path(), claim->at});
                }
            }
        }
    }
    return out;
}

}  // namespace fg::ingest
