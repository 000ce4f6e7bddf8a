#include "ingest_worker.hpp"

#include <spdlog/spdlog.h>

namespace fg::ingest {

IngestWorker::IngestWorker(const Settings& settings, FetchSender& sender, Counters& counters)
    : settings_(settings), sender_(sender), counters_(counters), staging_(settings.archive) {}

void IngestWorker::on_message(const std::string& topic, std::string_view payload, UnixMs now) {
    std::lock_guard lock(busy_);
    if (stopped_) return;
    const Topic t = parse_topic(topic);
    if (t.kind == Topic::Kind::CamEvent || t.kind == Topic::Kind::Image ||
        t.kind == Topic::Kind::Availability) {
        std::lock_guard soon(soon_mutex_);
        towers_seen_.insert(t.tower);
    }
    switch (t.kind) {
        case Topic::Kind::Image:
            on_chunk(t, payload, now);
            break;
        case Topic::Kind::CamEvent:
            on_cam_event(payload, now);
            break;
        case Topic::Kind::CommandAck:
            on_ack(t, payload, now);
            break;
        case Topic::Kind::Availability:  // the tower is known now: catch_up lists it
        case Topic::Kind::Other:
            break;
    }
}

void IngestWorker::wait_idle() {
    std::lock_guard lock(busy_);
    stopped_ = true;
}

void IngestWorker::reject(const std::string& why, TimePoint now) {
    ++counters_.chunks_rejected;
    if (reject_log_.allow(now))
        spdlog::warn("{} (refused; {} similar suppressed)", why, reject_log_.take_suppressed());
}

void IngestWorker::on_chunk(const Topic& topic, std::string_view payload, UnixMs now) {
    auto parsed = parse_chunk(payload);
    if (auto* why = std::get_if<std::string>(&parsed)) return reject(*why, Clock::now());
    const ImageChunk& chunk = std::get<ImageChunk>(parsed);
    const ImageId id = *parse_image_id(chunk.header.id);
    if (auto why = chunk_topic_problem(topic, id); !why.empty()) return reject(why, Clock::now());
    using Staged = StagingArea::Staged;
    const auto r = staging_.stage_chunk(id, chunk);
    switch (r.what) {
        case Staged::Archived:
        case Staged::Duplicate:
            ++counters_.duplicates;
            break;
        case Staged::Failed:
            spdlog::error("{}: chunk {} not staged: {}", id.text(), chunk.header.index, r.error);
            return;
        case Staged::Added:
            ++counters_.chunks_received;
            break;
    }
    if (r.restarted)
        spdlog::info("{}: a chunk with another layout started the file over", id.text());
    if (r.complete) complete(id, now);
}

void IngestWorker::on_cam_event(std::string_view payload, UnixMs now) {
    auto parsed = parse_cam_event(payload);
    if (auto* why = std::get_if<std::string>(&parsed)) return reject(*why, Clock::now());
    const ImageId& id = std::get<ImageId>(parsed);
    if (staging_.archived(id)) return;  // a resent CamEvent of an image we have
    if (auto err = staging_.mark_expected(id, now); !err.empty())
        spdlog::error("{}: CamEvent not noted: {}", id.text(), err);
}

void IngestWorker::on_ack(const Topic& topic, std::string_view payload, UnixMs now) {
    if (const auto files = parse_files_ack(payload)) return on_files_ack(topic.tower, *files, now);
    on_fetch_ack(payload);
}

// Whichever worker gets the answer acts on it: what it notes is on the shared disk.
void IngestWorker::on_files_ack(const std::string& tower, const FilesAck& ack, UnixMs now) {
    if (!ack.ok) {
        if (listing_log_.allow(Clock::now()))
            spdlog::warn(
                "{}: the tower did not list its images: {} (asked again in "
                "catch_up_interval_s; a tower older than the files Command answers "
                "'unknown cmd'; {} similar suppressed)",
                tower, ack.error, listing_log_.take_suppressed());
        return;
    }
    std::size_t found = 0;
    for (const std::string& file : ack.files) {
        const auto id = parse_image_id(tower + "/" + file);
        std::error_code ec;
        if (!id || staging_.archived(*id) || std::filesystem::exists(staging_.staging_dir(*id), ec))
            continue;
        if (auto err = staging_.mark_expected(*id, now); !err.empty()) {
            spdlog::error("{}: listed by the tower, not noted: {}", id->text(), err);
            continue;
        }
        spdlog::info("{}: the tower holds it and it never came: expecting it", id->text());
        ++found;
    }
    counters_.caught_up += found;
    if (const auto rest = next_page(ack)) {
        std::lock_guard lock(soon_mutex_);
        pages_soon_.emplace_back(tower, *rest);
        return;
    }
    if (ack.next)
        spdlog::warn("{}: its listing's next page {} is outside the span", tower, *ack.next);
    if (auto err = staging_.advance_cursor(tower, ack.span.until); !err.empty())
        spdlog::error("{}: catch-up cursor not saved: {}", tower, err);
}

bool IngestWorker::send_listing(const std::string& tower, const Span& span, UnixMs now) {
    if (!sender_.send("GGS/FWT/" + tower + "/Command", files_command(span, now))) return false;
    ++counters_.listings_sent;
    spdlog::debug("{}: asked for its images captured in [{}, {})", tower, span.since, span.until);
    return true;
}

void IngestWorker::catch_up(UnixMs now) {
    std::vector<std::pair<std::string, Span>> pages;
    std::set<std::string> towers;
    {
        std::lock_guard lock(soon_mutex_);
        pages.swap(pages_soon_);
        towers = towers_seen_;
    }
    for (const auto& [tower, span] : pages)
        send_listing(tower, span, now);
    if (!settings_.catch_up.enabled()) return;
    const bool due = now >= next_catch_up_;
    if (due)
        for (const std::string& t : staging_.archived_towers())
            towers.insert(t);
    bool all_sent = true;
    for (const std::string& tower : towers) {
        if (!due && listed_.contains(tower)) continue;  // a tower first seen is asked at once
        const auto span = catch_up_span(staging_.cursor(tower), settings_.catch_up, now);
        const bool sent = !span || send_listing(tower, *span, now);
        if (sent) listed_.insert(tower);
        all_sent = all_sent && sent;
    }
    // Not connected: try again at the next scan rather than an interval later.
    if (due) next_catch_up_ = all_sent ? now + settings_.catch_up.interval.count() : now;
}

void IngestWorker::on_fetch_ack(std::string_view payload) {
    const auto ack = parse_fetch_ack(payload);
    if (!ack || ack->ok) return;
    // Another worker may have given it up already, or its chunks came after all.
    std::error_code ec;
    if (staging_.archived(ack->id) || !std::filesystem::exists(staging_.staging_dir(ack->id), ec))
        return;
    give_up(ack->id, "the tower refused the fetch: " + ack->error);
}

void IngestWorker::complete(const ImageId& id, UnixMs now) {
    const auto claim = staging_.claim(id, now);
    if (!claim) return;  // another worker claimed it first
    using Outcome = Assembled::Outcome;
    const Assembled a = assemble_claim(*claim, id, staging_.final_path(id));
    switch (a.outcome) {
        case Outcome::Archived:
            ++counters_.images_archived;
            counters_.bytes_archived += a.bytes;
            if (!a.error.empty()) spdlog::warn("{}: {}", id.text(), a.error);
            spdlog::debug("{}: archived, {} bytes", id.text(), a.bytes);
            staging_.remove(*claim);
            return;
        case Outcome::Duplicate:
            ++counters_.duplicates;
            staging_.remove(*claim);
            return;
        case Outcome::BadFile: {
            ++counters_.hash_failures;
            spdlog::warn("{}: dropped, fetching it again: {}", id.text(), a.error);
            // The attempts so far carry over, so a tower that keeps sending a bad file
            // is given up like one that sends nothing.
            const std::uint32_t prior = staging_.inspect(*claim, id).fetches;
            staging_.remove(*claim);
            if (auto err = staging_.mark_expected(id, now); !err.empty())
                spdlog::error("{}: {}", id.text(), err);
            if (prior >= settings_.fetch.attempts)
                give_up(id, std::to_string(prior) + " fetches brought no file with the right hash");
            else if (settings_.fetch.enabled)
                fetch_soon(id, Fetch{{}, prior + 1});
            return;
        }
        case Outcome::Failed:
            spdlog::error("{}: not archived, will retry: {}", id.text(), a.error);
            if (auto err = staging_.release(*claim, id); !err.empty()) spdlog::error("{}", err);
            return;
    }
}

void IngestWorker::fetch_soon(const ImageId& id, const Fetch& f) {
    std::lock_guard lock(soon_mutex_);
    soon_.emplace_back(id, f);
}

void IngestWorker::fetch(const ImageId& id, const Fetch& f, UnixMs now) {
    // Take the attempt first, so of several workers scanning at once only one asks.
    if (!staging_.take_fetch(id, f.attempt, now)) return;
    const std::string topic = "GGS/FWT/" + id.tower + "/Command";
    if (!sender_.send(topic, fetch_command(id, f.chunks, f.attempt))) {
        staging_.remove(staging_.staging_dir(id) / fetch_mark_name(f.attempt));
        return;
    }
    ++counters_.fetches_sent;
    spdlog::info(
        "{}: fetch {} of {} sent ({})", id.text(), f.attempt, settings_.fetch.attempts,
        f.chunks.empty() ? std::string("whole file") : std::to_string(f.chunks.size()) + " chunks");
}

void IngestWorker::give_up(const ImageId& id, const std::string& why) {
    if (auto err = staging_.give_up(id); !err.empty()) {
        spdlog::error("{}: {}", id.text(), err);
        return;
    }
    ++counters_.files_given_up;
    spdlog::error("{}: given up ({}); its chunks are in {}", id.text(), why,
                  (settings_.archive / failed_path(id)).string());
}

void IngestWorker::act(const StagingArea::Scanned& s, UnixMs now) {
    if (staging_.archived(s.id)) {  // chunks resent after it was archived
        staging_.remove(s.dir);
        return;
    }
    const ScanAction a = decide(s.file, settings_.fetch, now);
    if (std::holds_alternative<Claim>(a)) complete(s.id, now);
    if (const auto* f = std::get_if<Fetch>(&a)) fetch(s.id, *f, now);
    if (const auto* g = std::get_if<GiveUp>(&a)) give_up(s.id, g->why);
}

void IngestWorker::scan(UnixMs now) {
    std::vector<std::pair<ImageId, Fetch>> soon;
    {
        std::lock_guard lock(soon_mutex_);
        soon.swap(soon_);
    }
    for (const auto& [id, f] : soon)
        fetch(id, f, now);
    catch_up(now);
    const StagingArea::Scan found = staging_.scan();
    for (const auto& c : found.claims) {
        if (now - c.at < settings_.claim_timeout.count()) continue;
        if (staging_.archived(c.id)) {
            staging_.remove(c.dir);
            continue;
        }
        spdlog::warn("{}: claim {} is {} s old (its worker died?): put back", c.id.text(),
                     c.dir.filename().string(), (now - c.at) / 1000);
        if (auto err = staging_.release(c.dir, c.id); !err.empty()) spdlog::error("{}", err);
    }
    std::uint64_t staged = 0;
    for (const auto& s : found.files) {
        act(s, now);
        std::error_code ec;
        if (std::filesystem::exists(s.dir, ec)) ++staged;
    }
    counters_.staged_files = staged;
}

}  // namespace fg::ingest
