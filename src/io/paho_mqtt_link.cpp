#include "io/paho_mqtt_link.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <fstream>
#include <thread>
#include <unordered_set>
#include <utility>

#include "io/paho_link_core.hpp"

namespace fg {

void PahoMqttLink::Core::install_callbacks() {
    // Threads: both handlers run on a Paho thread; they copy what they need and post.
    client->set_connection_lost_handler([this](const std::string& cause) {
        post([cause](Core& c) { c.on_connection_lost(cause); });
    });
    client->set_message_callback([this](mqtt::const_message_ptr msg) {
        post([topic = msg->get_topic(), payload = msg->to_string(),
              retained = msg->is_retained()](Core& c) {
            if (!c.stopping && c.handlers.on_message)
                c.handlers.on_message(topic, payload, retained);
        });
    });
}

void PahoMqttLink::Core::try_connect() {
    if (stopping) return;
    const std::string& uri = settings.uris[uri_index];
    ++attempt;
    try {
        client->connect(connect_options_for(uri), to_context(attempt), connect_listener);
    } catch (const mqtt::exception& e) {
        on_connect_done(attempt, false, e.what());
    }
}

void PahoMqttLink::Core::on_connect_done(std::uint64_t id, bool ok, std::string reason) {
    if (id != attempt || is_connected) return;  // a superseded attempt
    if (stopping) {
        // stop() ran while this attempt was under way: leave without `online`.
        if (ok) disconnect_quietly();
        return;
    }
    if (ok) {
        on_connected_now();
        return;
    }
    const std::string& uri = settings.uris[uri_index];
    if (is_tls(uri) && uri == diagnosed_uri && !tls_error.empty()) {
        reason += " (TLS: " + tls_error + ")";
    } else if (is_tls(uri)) {
        start_diagnosis(uri);
    }
    report_connect_failure(uri, reason);
    uri_index = (uri_index + 1) % settings.uris.size();
    schedule_retry();
}

void PahoMqttLink::Core::on_connected_now() {
    is_connected = true;
    diagnosed_uri.clear();
    tls_error.clear();
    failure_log = KeyedRateLimiter{std::chrono::minutes(1), 16};  // a new outage logs afresh
    failures_in_row = 0;
    backoff = settings.reconnect_min;
    spdlog::info("MQTT: connected to {} as {}", settings.uris[uri_index], settings.client_id);
    try {
        // Paho neither re-publishes nor resubscribes after a reconnect: do both here.
        client->publish(settings.availability_topic, "online", 6, kQos1, true, to_context(0),
                        publish_listener);
        for (std::size_t i = 0; i < settings.subscriptions.size(); ++i) {
            client->subscribe(settings.subscriptions[i], kQos1, to_context(i), subscribe_listener);
        }
    } catch (const mqtt::exception& e) {
        // The connection dropped again already; connection_lost follows.
        spdlog::warn("MQTT: setting up the session failed: {}", e.what());
    }
    if (handlers.on_connected) handlers.on_connected();
}

void PahoMqttLink::Core::on_connection_lost(std::string cause) {
    if (!is_connected || stopping) return;
    is_connected = false;
    if (cause.empty()) cause = "connection lost";
    spdlog::warn("MQTT: disconnected from {}: {}", settings.uris[uri_index], cause);
    // Paho may never complete these (DESIGN.md part 4): report them failed now.
    std::vector<std::uint64_t> lost(pending.begin(), pending.end());
    pending.clear();
    std::sort(lost.begin(), lost.end());
    for (const auto id : lost) {
        if (handlers.on_failed) handlers.on_failed(id, "connection lost: " + cause);
    }
    if (handlers.on_disconnected) handlers.on_disconnected(cause);
    backoff = settings.reconnect_min;
    schedule_retry();
}

void PahoMqttLink::Core::on_publish_done(std::uint64_t id, bool ok, std::string reason) {
    if (id == 0) {
        if (!ok) spdlog::warn("MQTT: publishing `online` failed: {}", reason);
        return;
    }
    if (pending.erase(id) == 0) return;  // already reported failed with the connection
    if (ok) {
        if (handlers.on_delivered) handlers.on_delivered(id);
    } else if (handlers.on_failed) {
        handlers.on_failed(id, reason);
    }
}

void PahoMqttLink::Core::on_subscribe_done(std::uint64_t index, bool ok, std::string reason) {
    if (ok || index >= settings.subscriptions.size()) return;
    spdlog::warn("MQTT: subscribing to {} failed: {}", settings.subscriptions[index], reason);
}

void PahoMqttLink::Core::schedule_retry() {
    if (stopping) return;
    retry_timer.expires_after(backoff);
    // Threads: the wait handler runs on the io thread.
    retry_timer.async_wait([weak = weak_from_this()](const boost::system::error_code& ec) {
        if (ec) return;  // cancelled by stop()
        if (auto self = weak.lock()) self->try_connect();
    });
    backoff = std::min(backoff * 2, settings.reconnect_max);
}

void PahoMqttLink::Core::disconnect_quietly() {
    try {
        client->disconnect(0);  // not waited on: its completion needs nobody
    } catch (const mqtt::exception&) {
        // Already disconnected.
    }
}

void PahoMqttLink::Core::fail_later(std::uint64_t id, std::string reason) {
    post([id, reason = std::move(reason)](Core& c) {
        if (c.handlers.on_failed) c.handlers.on_failed(id, reason);
    });
}

std::uint64_t PahoMqttLink::Core::publish(const std::string& topic, const std::string& payload,
                                          int qos, bool retain) {
    const std::uint64_t id = next_id++;
    if (stopping || !is_connected) {
        fail_later(id, "not connected to the broker");
        return id;
    }
    try {
        client->publish(topic, payload.data(), payload.size(), qos, retain, to_context(id),
                        publish_listener);
        pending.insert(id);
    } catch (const mqtt::exception& e) {
        fail_later(id, e.what());
    }
    return id;
}

void PahoMqttLink::Core::stop(std::chrono::milliseconds timeout) {
    if (stopping) return;
    stopping = true;
    retry_timer.cancel();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const auto left = [&] {
        return std::max(std::chrono::milliseconds(0),
                        std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now()));
    };
    if (client->is_connected()) {
        // Waiting is fine here: this is the control thread, and Paho completes
        // these tokens on its own threads.
        try {
            if (!client->publish(settings.availability_topic, "offline", 7, kQos1, true)
                     ->wait_for(left())) {
                spdlog::warn("MQTT: `offline` not acknowledged within {} ms", timeout.count());
            }
            client->disconnect(static_cast<int>(left().count()))->wait_for(left());
        } catch (const mqtt::exception& e) {
            spdlog::warn("MQTT: clean disconnect failed: {}", e.what());
        }
    }
    is_connected = false;
    pending.clear();
    spdlog::info("MQTT: stopped");
}

PahoMqttLink::PahoMqttLink(boost::asio::io_context& io, MqttSettings settings, Handlers handlers)
    : core_(std::make_shared<Core>(io, std::move(settings), std::move(handlers))) {
    core_->install_callbacks();
}

PahoMqttLink::~PahoMqttLink() = default;

void PahoMqttLink::start() {
    if (core_->started) return;
    core_->started = true;
    core_->try_connect();
}

bool PahoMqttLink::connected() const {
    return core_->is_connected;
}

std::string PahoMqttLink::current_uri() const {
    return core_->settings.uris[core_->uri_index];
}

std::uint64_t PahoMqttLink::publish(const std::string& topic, const std::string& payload, int qos,
                                    bool retain) {
    return core_->publish(topic, payload, qos, retain);
}

void PahoMqttLink::stop(std::chrono::milliseconds timeout) {
    core_->stop(timeout);
}

}  // namespace fg
