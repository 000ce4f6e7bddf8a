#include "app/image_lane.hpp"

#include <spdlog/spdlog.h>

#include <limits>
#include <utility>

#include "core/image_chunk.hpp"
#include "core/messages.hpp"
#include "io/stored_file.hpp"

namespace fg {

namespace {

constexpr std::size_t kWindow = 1;  // chunks in flight: a CamEvent waits behind one at most

std::string camera_of(const std::string& file) {
    return file.substr(0, file.find('/'));
}

}  // namespace

ImageLane::ImageLane(boost::asio::io_context& io, MqttLink& link, ImageLaneSettings settings,
                     Hooks hooks)
    : io_(io),
      link_(link),
      s_(std::move(settings)),
      hooks_(std::move(hooks)),
      outbox_(s_.max_records, kWindow),
      store_(std::make_unique<OutboxStore>(s_.journal_dir)),
      pacer_(s_.bytes_per_second),
      pace_timer_(io),
      retry_timer_(io) {
    restore();
}

void ImageLane::restore() {
    const OutboxStore::Recovered& r = store_->recovered();
    std::size_t unreadable = 0;
    for (const auto& m : r.messages) {
        auto record = parse_chunk_record(m.payload);
        if (!record) {  // not a record this version wrote: drop it, do not resend garbage
            ++unreadable;
            journal_result(store_->remove(m.seq));
            continue;
        }
        outbox_.restore(m);
        track(record->file, +1);
        record_by_seq_[m.seq] = std::move(*record);
    }
    outbox_.set_next_seq(r.next_seq);
    forget_evicted();
    if (!r.messages.empty()) {
        spdlog::info("delivery: {} unsent image chunk(s) recovered from {}", outbox_.size(),
                     store_->path().string());
    }
    if (unreadable != 0)
        spdlog::warn("delivery: {} unreadable chunk record(s) in {} dropped", unreadable,
                     store_->path().string());
}

void ImageLane::queue_saved(const std::string& file, std::uint64_t bytes,
                            const std::string& sha256) {
    queue(chunk_records(file, bytes, s_.chunk_bytes, sha256));
}

std::string ImageLane::fetch(const op::Fetch& request) {
    auto opened = open_stored_file(s_.root, request.file);
    if (auto* error = std::get_if<std::string>(&opened)) return *error;
    const StoredFile& file = std::get<StoredFile>(opened);
    // On the control thread: a fetch is rare and hashing a few MB takes milliseconds.
    const StoredRead hash = sha256_of_stored(file);
    if (!hash.error.empty()) return "\"" + request.file + "\": " + hash.error;
    const auto records =
        chunk_records(request.file, file.size, s_.chunk_bytes, hash.bytes, request.chunks);
    if (records.empty()) {
        return "\"" + request.file + "\" has " +
               std::to_string(chunk_count(file.size, s_.chunk_bytes)) + " chunk(s) of " +
               std::to_string(s_.chunk_bytes) + " bytes; none of the chunks asked for exists";
    }
    queue(records);
    spdlog::info("delivery: fetch of {}: {} chunk(s) queued", request.file, records.size());
    return {};
}

void ImageLane::queue(const std::vector<ChunkRecord>& records) {
    if (records.empty()) return;
    const std::string topic = topic_for(s_.tower, "Image/" + camera_of(records.front().file));
    std::vector<OutboxMessage> messages;
    for (const auto& r : records) {
        std::string payload = encode_chunk_record(r);
        const std::uint64_t seq = outbox_.push(topic, payload);
        messages.push_back(OutboxMessage{seq, topic, std::move(payload)});
        record_by_seq_[seq] = r;
        track(r.file, +1);
    }
    journal_result(store_->append_all(messages));  // durable before any goes out
    forget_evicted();
}

void ImageLane::pump() {
    while (link_.connected() && outbox_.in_flight() < kWindow) {
        const TimePoint now = Clock::now();
        if (!pacer_.ready(now)) return arm_pacer();
        auto msg = outbox_.take_next();
        if (!msg) return;
        if (!send(*msg)) settle(msg->seq, false);
    }
}

// Reads the chunk's bytes from the file and publishes it; false when it cannot be read.
bool ImageLane::send(const OutboxMessage& msg) {
    const auto it = record_by_seq_.find(msg.seq);
    if (it == record_by_seq_.end()) return false;
    const ChunkRecord& r = it->second;
    const ChunkHeader header = chunk_header(r, s_.tower);
    const ChunkSpan span = chunk_span(r.index, r.bytes, r.chunk_bytes);
    auto opened = open_stored_file(s_.root, r.file);
    std::string error;
    StoredRead data;
    if (auto* e = std::get_if<std::string>(&opened)) {
        error = *e;
    } else {
        data = read_stored_range(std::get<StoredFile>(opened), span.offset, span.size);
        error = data.error;
        if (error.empty() && data.bytes.size() != span.size) error = "shorter than when queued";
    }
    if (!error.empty()) {
        if (hooks_.on_error)
            hooks_.on_error("delivery: chunk " + std::to_string(r.index) + " of " + r.file +
                            " not sent: " + error);
        return false;
    }
    const std::string payload = encode_chunk(header, data.bytes);
    seq_by_publish_id_[link_.publish(msg.topic, payload, 1, false)] = msg.seq;
    pacer_.sent(payload.size(), Clock::now());
    return true;
}

void ImageLane::arm_pacer() {
    if (pace_armed_) return;
    pace_armed_ = true;
    pace_timer_.expires_at(pacer_.next_at());
    pace_timer_.async_wait([this](const boost::system::error_code& ec) {
        pace_armed_ = false;
        if (!ec) pump();
    });
}

bool ImageLane::on_delivered(std::uint64_t publish_id) {
    const auto it = seq_by_publish_id_.find(publish_id);
    if (it == seq_by_publish_id_.end()) return false;
    const std::uint64_t seq = it->second;
    seq_by_publish_id_.erase(it);
    settle(seq, true);
    return true;
}

bool ImageLane::on_failed(std::uint64_t publish_id, const std::string& reason) {
    const auto it = seq_by_publish_id_.find(publish_id);
    if (it == seq_by_publish_id_.end()) return false;
    spdlog::debug("delivery: chunk {} not delivered ({}), will resend", it->second, reason);
    outbox_.retry(it->second);
    seq_by_publish_id_.erase(it);
    if (!link_.connected()) return true;
    retry_timer_.expires_after(std::chrono::seconds(1));  // a refused chunk cannot spin the loop
    retry_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) pump();
    });
    return true;
}

void ImageLane::on_disconnected() {
    outbox_.connection_lost();
    seq_by_publish_id_.clear();
}

void ImageLane::set_limits(std::uint64_t chunk_bytes, std::uint64_t bytes_per_second) {
    s_.chunk_bytes = chunk_bytes;
    pacer_.set_rate(bytes_per_second);
}

// The chunk left the lane: acknowledged (delivered) or dropped.
void ImageLane::settle(std::uint64_t seq, bool delivered) {
    outbox_.acknowledge(seq);
    journal_result(store_->remove(seq));
    const auto it = record_by_seq_.find(seq);
    if (it != record_by_seq_.end()) {
        const ChunkRecord r = std::move(it->second);
        record_by_seq_.erase(it);
        if (delivered) {
            ++counters_.chunks_sent;
            counters_.chunk_bytes_sent += chunk_span(r.index, r.bytes, r.chunk_bytes).size;
        } else {
            ++counters_.chunks_failed;
        }
        const auto pending = pending_by_file_.find(r.file);
        if (delivered && pending != pending_by_file_.end() && pending->second == 1)
            ++counters_.images_sent;
        track(r.file, -1);
    }
    if (store_->wants_compaction())
        journal_result(store_->compact(outbox_.snapshot(), outbox_.next_seq()));
}

void ImageLane::forget_evicted() {
    const auto evicted = outbox_.take_evicted();
    if (!evicted.empty()) {
        spdlog::warn("delivery: the image lane is full ({} chunks): {} oldest chunk(s) dropped",
                     s_.max_records, evicted.size());
    }
    for (const auto seq : evicted) {
        journal_result(store_->remove(seq));
        const auto it = record_by_seq_.find(seq);
        if (it == record_by_seq_.end()) continue;
        ++counters_.chunks_failed;
        track(it->second.file, -1);
        record_by_seq_.erase(it);
    }
}

void ImageLane::track(const std::string& file, int delta) {
    int& n = pending_by_file_[file];
    const bool was = n > 0;
    n += delta;
    const bool now = n > 0;
    if (!now) pending_by_file_.erase(file);
    if (was != now && hooks_.on_file) hooks_.on_file(file, now);
}

void ImageLane::journal_result(const std::string& error) {
    if (!error.empty() && hooks_.on_error) hooks_.on_error("image lane journal: " + error);
}

}  // namespace fg
