#include "app/broker_session.hpp"

#include <spdlog/spdlog.h>

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <utility>

#include "app/component_settings.hpp"
#include "core/config_check.hpp"
#include "io/posix_file.hpp"
#include "io/wall_clock.hpp"

namespace fg {

namespace {

constexpr std::size_t kMaxInFlight = 1000;

std::unique_ptr<OutboxStore> open_store(const Config& c) {
    try {
        return std::make_unique<OutboxStore>(effective_outbox_dir(c));
    } catch (const std::runtime_error& e) {
        throw ConfigError(std::string("[mqtt] outbox_dir: ") + e.what());
    }
}

std::unique_ptr<ImageLane> open_image_lane(boost::asio::io_context& io, MqttLink& link,
                                           const Config& c, ImageLane::Hooks hooks) {
    ImageLaneSettings s;
    s.tower = c.tower.name;
    s.root = c.storage.root;
    s.journal_dir = std::filesystem::path(effective_outbox_dir(c)) / "images";
    s.chunk_bytes = static_cast<std::uint64_t>(c.delivery.chunk_kb) * 1024;
    s.bytes_per_second = static_cast<std::uint64_t>(c.delivery.max_kbps) * 1000 / 8;
    try {
        return std::make_unique<ImageLane>(io, link, std::move(s), std::move(hooks));
    } catch (const std::runtime_error& e) {
        throw ConfigError(std::string("[mqtt] outbox_dir (image lane): ") + e.what());
    }
}

}  // namespace

BrokerSession::BrokerSession(boost::asio::io_context& io, const Config& config, Hooks hooks,
                             const MqttLinkFactory& make_link)
    : io_(io),
      tower_(config.tower.name),
      hooks_(std::move(hooks)),
      outbox_(static_cast<std::size_t>(config.mqtt.outbox_max), kMaxInFlight,
              static_cast<std::size_t>(config.mqtt.outbox_max_bytes)),
      store_(open_store(config)),
      flush_timer_(io),
      retry_timer_(io) {
    if (!config.mqtt.password_file.empty()) {
        if (auto warning = readable_by_others_warning(config.mqtt.password_file); !warning.empty())
            spdlog::warn("[mqtt] password_file: {}", warning);
    }
    MqttLink::Handlers h;
    h.on_connected = [this] { on_connected(); };
    h.on_disconnected = [this](const std::string& reason) { on_disconnected(reason); };
    h.on_message = [this](const std::string& topic, const std::string& payload, bool retained) {
        const std::string prefix = topic_for(tower_, "");
        if (topic.starts_with(prefix))
            hooks_.on_control(topic.substr(prefix.size()), payload, retained);
    };
    h.on_delivered = [this](std::uint64_t id) { on_delivered(id); };
    h.on_failed = [this](std::uint64_t id, const std::string& reason) { on_failed(id, reason); };
    h.on_connect_failed = [this](const std::string& uri, const std::string& reason) {
        on_connect_failed(uri, reason);
    };
    try {
        link_ = make_link(mqtt_link_settings(config), std::move(h));
    } catch (const std::invalid_argument& e) {
        throw ConfigError(e.what());
    }
    ImageLane::Hooks lane_hooks;
    lane_hooks.on_error = [this](const std::string& error) {
        if (hooks_.on_error) hooks_.on_error(error);
    };
    lane_hooks.on_file = [this](const std::string& file, bool pending) {
        if (hooks_.on_image_file) hooks_.on_image_file(file, pending);
    };
    images_ = open_image_lane(io, *link_, config, std::move(lane_hooks));
    state_.uri = config.mqtt.uris.empty() ? "" : config.mqtt.uris.front();
    state_.disconnected_since = unix_now_ms();
    restore_from_journal();
}

BrokerSession::~BrokerSession() = default;

// CamEvents that were not acknowledged before the daemon stopped (or died)
// go out first, in their original order.
void BrokerSession::restore_from_journal() {
    const OutboxStore::Recovered& r = store_->recovered();
    for (const auto& m : r.messages) {
        outbox_.restore(m);
        const auto j = nlohmann::json::parse(m.payload, nullptr, false);
        if (j.is_object() && j.contains("file") && j["file"].is_string())
            track_file(m.seq, j["file"].get<std::string>());
    }
    outbox_.set_next_seq(r.next_seq);
    forget_evicted();
    if (!r.messages.empty()) {
        spdlog::info("mqtt: {} undelivered CamEvent(s) recovered from {}", outbox_.size(),
                     store_->path().string());
    }
    if (r.damaged_stretches > 0) {
        spdlog::warn(
            "mqtt: skipped {} damaged stretch(es) of the outbox journal {} ({} bytes, {} of them "
            "a torn last record); every valid record around them was kept",
            r.damaged_stretches, store_->path().string(), r.damaged_bytes, r.torn_bytes);
    }
}

void BrokerSession::start() {
    link_->start();
}

void BrokerSession::publish_event(CamEvent event) {
    event.seq = outbox_.next_seq();
    event.id = event_id(tower_, event.file);
    const std::string topic = topic_for(tower_, "CamEvent");
    std::string payload = to_json(event);
    const std::uint64_t seq = outbox_.push(topic, payload);
    track_file(seq, event.file);
    // Durable before it is published: a crash from here on cannot lose it.
    journal_result(store_->append(OutboxMessage{seq, topic, std::move(payload)}, event.camera,
                                  event.timestamp));
    forget_evicted();
    pump();
}

void BrokerSession::forget_evicted() {
    for (const auto seq : outbox_.take_evicted()) {
        settle_file(seq);
        journal_result(store_->remove(seq));
    }
    if (store_->wants_compaction())
        journal_result(store_->compact(outbox_.snapshot(), outbox_.next_seq()));
}

void BrokerSession::track_file(std::uint64_t seq, std::string file) {
    if (hooks_.on_event_file) hooks_.on_event_file(file, true);
    file_by_seq_[seq] = std::move(file);
}

void BrokerSession::settle_file(std::uint64_t seq) {
    const auto it = file_by_seq_.find(seq);
    if (it == file_by_seq_.end()) return;
    if (hooks_.on_event_file) hooks_.on_event_file(it->second, false);
    file_by_seq_.erase(it);
}

void BrokerSession::journal_result(const std::string& error) {
    if (error.empty()) return;
    if (hooks_.on_error) hooks_.on_error("mqtt outbox: " + error);
}

void BrokerSession::publish_status(const std::string& json) {
    if (!link_->connected()) return;  // retained: the next one after reconnect says it all
    link_->publish(topic_for(tower_, "Status"), json, 1, true);
}

void BrokerSession::publish_direct(const std::string& leaf, const std::string& payload, int qos,
                                   bool retain) {
    if (!link_->connected()) return;
    link_->publish(topic_for(tower_, leaf), payload, qos, retain);
}

bool BrokerSession::publish_preview(const std::string& camera, const std::string& payload,
                                    int qos) {
    if (!link_->connected()) return false;
    preview_ids_.insert(
        link_->publish(topic_for(tower_, "Preview/" + camera), payload, qos, false));
    return true;
}

void BrokerSession::publish_image(const std::string& file, std::uint64_t bytes,
                                  const std::string& sha256) {
    images_->queue_saved(file, bytes, sha256);
    pump();
}

CommandResult BrokerSession::fetch(const op::Fetch& request) {
    const std::string error = images_->fetch(request);
    if (!error.empty()) return CommandResult::failure("fetch: " + error);
    pump();
    return CommandResult::success();
}

void BrokerSession::set_image_limits(const Config& c) {
    images_->set_limits(static_cast<std::uint64_t>(c.delivery.chunk_kb) * 1024,
                        static_cast<std::uint64_t>(c.delivery.max_kbps) * 1000 / 8);
    pump();
}

// Sends queued CamEvents in order while the in-flight window allows; image chunks only
// when no CamEvent is left waiting (they always go first).
void BrokerSession::pump() {
    if (!link_->connected()) return;
    while (auto msg = outbox_.take_next()) {
        const std::uint64_t id = link_->publish(msg->topic, msg->payload, 1, false);
        seq_by_publish_id_[id] = msg->seq;
    }
    if (outbox_.size() == outbox_.in_flight()) images_->pump();
}

void BrokerSession::rewrite_journal() {
    journal_result(store_->rewrite(outbox_.snapshot(), outbox_.next_seq()));
}

void BrokerSession::on_connected() {
    state_.connected = true;
    state_.uri = link_->current_uri();
    state_.disconnected_since.reset();
    if (ever_connected_) ++state_.reconnects;
    ever_connected_ = true;
    hooks_.on_connection(true, "");
    pump();
}

void BrokerSession::on_delivered(std::uint64_t id) {
    if (preview_ids_.erase(id) != 0) {
        ++previews_sent_;
        return;
    }
    if (images_->on_delivered(id)) return pump();
    const auto it = seq_by_publish_id_.find(id);
    if (it == seq_by_publish_id_.end()) return;  // a Status publish, or stale
    if (outbox_.acknowledge(it->second)) {
        settle_file(it->second);
        journal_result(store_->remove(it->second));
        forget_evicted();
    }
    seq_by_publish_id_.erase(it);
    ++events_published_;
    pump();
    check_flushed();
}

void BrokerSession::on_failed(std::uint64_t id, const std::string& reason) {
    if (preview_ids_.erase(id) != 0) {  // best effort: never resent
        ++previews_lost_;
        spdlog::debug("mqtt: a preview was not sent ({})", reason);
        return;
    }
    if (images_->on_failed(id, reason)) return;
    const auto it = seq_by_publish_id_.find(id);
    if (it == seq_by_publish_id_.end()) return;
    spdlog::debug("mqtt: CamEvent {} not delivered ({}), will resend", it->second, reason);
    outbox_.retry(it->second);
    seq_by_publish_id_.erase(it);
    // Still connected: resend after a pause, so a message the broker keeps
    // refusing cannot spin the loop.
    if (!link_->connected()) return;
    retry_timer_.expires_after(std::chrono::seconds(1));
    retry_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (!ec) pump();
    });
}

void BrokerSession::on_disconnected(const std::string& reason) {
    outbox_.connection_lost();
    images_->on_disconnected();
    seq_by_publish_id_.clear();
    state_.connected = false;
    state_.disconnected_since = unix_now_ms();
    state_.last_error = reason;
    state_.last_error_at = state_.disconnected_since;
    hooks_.on_connection(false, reason);
}

// Every failed attempt is recorded, so a refused login shows in Status (and
// in the next Status after the connection succeeds) each time it recurs.
void BrokerSession::on_connect_failed(const std::string& uri, const std::string& reason) {
    ++state_.failed_connects;
    state_.uri = uri;
    state_.last_error = "cannot connect to " + uri + ": " + reason;
    state_.last_error_at = unix_now_ms();
    hooks_.on_connection(false, state_.last_error);
}

void BrokerSession::flush_then(std::chrono::milliseconds max_wait, std::function<void()> done) {
    flushed_ = std::move(done);
    flush_timer_.expires_after(max_wait);
    flush_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec || !flushed_) return;
        spdlog::warn("mqtt: {} CamEvent(s) not acknowledged before exit; kept in {}",
                     outbox_.size(), store_->path().string());
        std::exchange(flushed_, nullptr)();
    });
    check_flushed();
}

void BrokerSession::check_flushed() {
    if (!flushed_) return;
    if (outbox_.size() != 0 && link_->connected()) return;
    if (outbox_.size() != 0) {
        spdlog::warn("mqtt: broker unreachable, {} CamEvent(s) kept in {} for the next start",
                     outbox_.size(), store_->path().string());
    }
    flush_timer_.cancel();
    std::exchange(flushed_, nullptr)();
}

void BrokerSession::stop() {
    link_->stop(std::chrono::milliseconds(3000));
}

}  // namespace fg
