#include "app/broker_session.hpp"

#include <spdlog/spdlog.h>

#include <fstream>
#include <utility>

namespace fg {

namespace {

constexpr std::size_t kMaxInFlight = 1000;
const std::vector<std::string> kControlLeaves = {"ControlCode", "TargetHDG"};

std::string read_password(const std::string& path) {
    if (path.empty()) return {};
    std::ifstream in(path);
    if (!in) throw ConfigError("[mqtt] password_file = '" + path + "': cannot be read");
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

MqttSettings link_settings(const Config& c) {
    MqttSettings s;
    s.uris = c.mqtt.uris;
    s.client_id = c.mqtt.client_id.empty() ? "firegimbal-" + c.tower.name : c.mqtt.client_id;
    s.username = c.mqtt.username;
    s.password = read_password(c.mqtt.password_file);
    s.ca_file = c.mqtt.ca_file;
    s.keepalive_s = c.mqtt.keepalive_s;
    s.reconnect_max = std::chrono::milliseconds(static_cast<long>(c.mqtt.reconnect_max_s * 1000));
    s.availability_topic = topic_for(c.tower.name, "Availability");
    for (const auto& leaf : kControlLeaves)
        s.subscriptions.push_back(topic_for(c.tower.name, leaf));
    return s;
}

}  // namespace

BrokerSession::BrokerSession(boost::asio::io_context& io, const Config& config, Hooks hooks)
    : io_(io),
      tower_(config.tower.name),
      hooks_(std::move(hooks)),
      outbox_(static_cast<std::size_t>(config.mqtt.outbox_max), kMaxInFlight),
      flush_timer_(io),
      retry_timer_(io) {
    MqttLink::Handlers h;
    h.on_connected = [this] {
        hooks_.on_connection(true, "");
        pump();
    };
    h.on_disconnected = [this](const std::string& reason) { on_disconnected(reason); };
    h.on_message = [this](const std::string& topic, const std::string& payload, bool retained) {
        const std::string prefix = topic_for(tower_, "");
        if (topic.starts_with(prefix))
            hooks_.on_control(topic.substr(prefix.size()), payload, retained);
    };
    h.on_delivered = [this](std::uint64_t id) { on_delivered(id); };
    h.on_failed = [this](std::uint64_t id, const std::string& reason) { on_failed(id, reason); };
    link_ = make_paho_link(io, link_settings(config), std::move(h));
}

BrokerSession::~BrokerSession() = default;

void BrokerSession::start() {
    link_->start();
}

bool BrokerSession::connected() const {
    return link_->connected();
}

void BrokerSession::publish_event(const CamEvent& event) {
    outbox_.push(topic_for(tower_, "CamEvent"), to_json(event));
    pump();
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

// Sends queued CamEvents in order while the in-flight window allows.
void BrokerSession::pump() {
    if (!link_->connected()) return;
    while (auto msg = outbox_.take_next()) {
        const std::uint64_t id = link_->publish(msg->topic, msg->payload, 1, false);
        seq_by_publish_id_[id] = msg->seq;
    }
}

void BrokerSession::on_delivered(std::uint64_t id) {
    const auto it = seq_by_publish_id_.find(id);
    if (it == seq_by_publish_id_.end()) return;  // a Status publish, or stale
    outbox_.acknowledge(it->second);
    seq_by_publish_id_.erase(it);
    ++events_published_;
    pump();
    check_flushed();
}

void BrokerSession::on_failed(std::uint64_t id, const std::string& reason) {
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
    seq_by_publish_id_.clear();
    hooks_.on_connection(false, reason);
}

void BrokerSession::flush_then(std::chrono::milliseconds max_wait, std::function<void()> done) {
    flushed_ = std::move(done);
    flush_timer_.expires_after(max_wait);
    flush_timer_.async_wait([this](const boost::system::error_code& ec) {
        if (ec || !flushed_) return;
        spdlog::warn("mqtt: {} CamEvent(s) not acknowledged before exit", outbox_.size());
        std::exchange(flushed_, nullptr)();
    });
    check_flushed();
}

void BrokerSession::check_flushed() {
    if (!flushed_) return;
    if (outbox_.size() != 0 && link_->connected()) return;
    if (outbox_.size() != 0) {
        spdlog::warn("mqtt: broker unreachable, {} CamEvent(s) not delivered", outbox_.size());
    }
    flush_timer_.cancel();
    std::exchange(flushed_, nullptr)();
}

void BrokerSession::stop() {
    link_->stop(std::chrono::milliseconds(3000));
}

}  // namespace fg
