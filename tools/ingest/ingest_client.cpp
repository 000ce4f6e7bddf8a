#include "ingest_client.hpp"

#include <mqtt/async_client.h>
#include <spdlog/spdlog.h>

#include <fstream>

namespace fg::ingest {
namespace {

constexpr int kQos1 = 1;

bool is_tls(const std::string& uri) {
    return uri.starts_with("ssl://") || uri.starts_with("mqtts://") || uri.starts_with("wss://");
}

std::string read_password(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::string line;
    if (!in || !std::getline(in, line)) {
        spdlog::warn("MQTT: password_file {} cannot be read", file.string());
        return {};
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

mqtt::connect_options connect_options(const Settings& s) {
    mqtt::connect_options o;
    o.set_mqtt_version(MQTTVERSION_5);
    // A persistent session: the broker keeps the subscriptions and queues QoS 1 messages
    // (and the ones in flight) for this client id while the worker is away.
    o.set_clean_start(false);
    // Paho takes the 32-bit unsigned value as int32_t (4294967295 = never expires).
    o.set_properties(mqtt::properties{mqtt::property(
        mqtt::property::SESSION_EXPIRY_INTERVAL, static_cast<std::int32_t>(s.session_expiry_s))});
    o.set_keep_alive_interval(s.keepalive);
    o.set_connect_timeout(std::chrono::seconds(10));
    o.set_automatic_reconnect(std::chrono::seconds(1), std::chrono::seconds(30));
    o.set_servers(std::make_shared<mqtt::string_collection>(s.uris));
    if (!s.username.empty()) {
        o.set_user_name(s.username);
        if (!s.password_file.empty()) o.set_password(read_password(s.password_file));
    }
    const bool tls = std::any_of(s.uris.begin(), s.uris.end(), is_tls);
    if (tls) {
        mqtt::ssl_options ssl;
        if (!s.ca_file.empty()) ssl.set_trust_store(s.ca_file.string());
        ssl.set_enable_server_cert_auth(true);
        ssl.set_verify(true);
        o.set_ssl(ssl);
    }
    return o;
}

}  // namespace

// Logs a refused subscription (a broker without shared subscriptions, an ACL).
// Threads: Paho's.
class IngestClient::Listener final : public mqtt::iaction_listener {
  public:
    void on_success(const mqtt::token& tok) override {
        const mqtt::subscribe_response response = tok.get_subscribe_response();
        bool refused = false;
        for (const auto rc : response.get_reason_codes()) {
            if (rc < 0x80) continue;
            refused = true;
            spdlog::error("MQTT: a subscription was refused: reason code {}", int(rc));
        }
        // Tests wait for this line before they publish.
        if (!refused) spdlog::info("MQTT: subscribed");
    }
    void on_failure(const mqtt::token& tok) override {
        spdlog::error("MQTT: subscribing failed: Paho error {}", tok.get_return_code());
    }
};

IngestClient::IngestClient(const Settings& settings, OnMessage on_message)
    : settings_(settings),
      on_message_(std::move(on_message)),
      subscribe_listener_(std::make_unique<Listener>()) {
    client_ = std::make_unique<mqtt::async_client>(
        settings.uris.front(), settings.client_id, mqtt::create_options(MQTTVERSION_5),
        static_cast<mqtt::iclient_persistence*>(nullptr));
    // Threads: Paho's; the whole staging happens here (see the header).
    client_->set_message_callback([this](mqtt::const_message_ptr m) {
        on_message_(m->get_topic(), std::string_view(m->get_payload()));
    });
    // Threads: Paho's; subscribing is asynchronous (waiting here would block delivery).
    client_->set_connected_handler([this](const std::string&) {
        const auto subs = subscriptions(settings_.group);
        std::string list;
        for (const auto& sub : subs)
            list += (list.empty() ? "" : ", ") + sub;
        spdlog::info("MQTT: connected as {}; subscribing to {}", settings_.client_id, list);
        try {
            client_->subscribe(std::make_shared<mqtt::string_collection>(subs),
                               mqtt::iasync_client::qos_collection(subs.size(), kQos1), nullptr,
                               *subscribe_listener_);
        } catch (const mqtt::exception& e) {
            spdlog::error("MQTT: cannot subscribe: {}", e.what());
        }
    });
    client_->set_connection_lost_handler([](const std::string& cause) {
        spdlog::warn("MQTT: connection lost ({}); reconnecting", cause.empty() ? "closed" : cause);
    });
}

IngestClient::~IngestClient() {
    try {
        client_->disable_callbacks();
    } catch (const std::exception&) {
        // exiting anyway
    }
}

std::string IngestClient::connect_once(std::chrono::seconds timeout) {
    try {
        auto tok = client_->connect(connect_options(settings_));
        if (!tok->wait_for(timeout + std::chrono::seconds(2))) return "no answer in time";
        return {};
    } catch (const mqtt::exception& e) {
        return e.what();
    }
}

void IngestClient::stop(std::chrono::milliseconds timeout) {
    try {
        if (client_->is_connected()) client_->disconnect()->wait_for(timeout);
    } catch (const mqtt::exception& e) {
        spdlog::debug("MQTT: disconnect: {}", e.what());
    }
    // No callback may start after this (one running now finishes: IngestWorker::wait_idle).
    try {
        client_->disable_callbacks();
    } catch (const mqtt::exception& e) {
        spdlog::debug("MQTT: disable_callbacks: {}", e.what());
    }
}

bool IngestClient::send(const std::string& topic, const std::string& payload) {
    try {
        if (!client_->is_connected()) return false;
        client_->publish(topic, payload.data(), payload.size(), kQos1, false);
        return true;
    } catch (const mqtt::exception& e) {
        spdlog::warn("MQTT: cannot publish to {}: {}", topic, e.what());
        return false;
    }
}

}  // namespace fg::ingest
