#include "io/mqtt_link.hpp"

#include <array>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string_view>

#include "io/paho_mqtt_link.hpp"

namespace fg {

namespace {

// The schemes Paho C 1.3 accepts; ssl/mqtts/wss need the ca_file for a private CA.
constexpr std::array<std::string_view, 6> kSchemes = {"tcp://",   "ssl://", "mqtt://",
                                                      "mqtts://", "ws://",  "wss://"};

bool has_known_scheme(const std::string& uri) {
    for (const auto scheme : kSchemes) {
        if (uri.size() > scheme.size() && uri.compare(0, scheme.size(), scheme) == 0) return true;
    }
    return false;
}

void validate(const MqttSettings& s) {
    if (s.uris.empty()) {
        throw std::invalid_argument(
            "[mqtt] uri: no broker given; expected tcp://HOST:PORT or "
            "ssl://HOST:PORT, several separated by commas");
    }
    for (const auto& uri : s.uris) {
        if (!has_known_scheme(uri)) {
            throw std::invalid_argument("[mqtt] uri: '" + uri +
                                        "' has no known scheme; allowed: tcp://, ssl://, "
                                        "mqtt://, mqtts://, ws://, wss:// followed by HOST:PORT");
        }
    }
    if (s.reconnect_min.count() <= 0 || s.reconnect_max < s.reconnect_min) {
        throw std::invalid_argument(
            "MQTT reconnect backoff: need 0 < reconnect_min <= "
            "reconnect_max, got " +
            std::to_string(s.reconnect_min.count()) + " ms and " +
            std::to_string(s.reconnect_max.count()) + " ms");
    }
    if (s.keepalive_s < 1) {
        throw std::invalid_argument("[mqtt] keepalive_s: must be at least 1, got " +
                                    std::to_string(s.keepalive_s));
    }
    if (s.mqtt_version != 4 && s.mqtt_version != 5) {
        throw std::invalid_argument("[mqtt] version: must be 3.1.1 or 5, got protocol level " +
                                    std::to_string(s.mqtt_version));
    }
    if (!s.key_file.empty() && s.cert_file.empty()) {
        throw std::invalid_argument("[mqtt] key_file is set but cert_file is not: give both");
    }
    if (s.max_inflight < 1 || s.max_inflight > 65535) {
        throw std::invalid_argument("MQTT max_inflight: must be in [1, 65535], got " +
                                    std::to_string(s.max_inflight));
    }
    if (s.availability_topic.empty()) {
        throw std::invalid_argument(
            "MQTT availability_topic is empty (GGS/FWT/<tower>/Availability)");
    }
}

std::string random_client_id() {
    std::random_device rd;
    std::uniform_int_distribution<std::uint32_t> dist;
    char buf[16];
    std::snprintf(buf, sizeof buf, "%08x", dist(rd));
    return std::string("firegimbal-") + buf;
}

}  // namespace

std::unique_ptr<MqttLink> make_paho_link(boost::asio::io_context& io, MqttSettings settings,
                                         MqttLink::Handlers handlers) {
    validate(settings);
    if (settings.client_id.empty()) settings.client_id = random_client_id();
    return std::make_unique<PahoMqttLink>(io, std::move(settings), std::move(handlers));
}

MqttLinkFactory paho_link_factory(boost::asio::io_context& io) {
    return [&io](MqttSettings settings, MqttLink::Handlers handlers) {
        return make_paho_link(io, std::move(settings), std::move(handlers));
    };
}

}  // namespace fg
