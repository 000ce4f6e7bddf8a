#pragma once
// The daemon's side of MQTT: the MqttLink, the Outbox that holds CamEvents
// until the broker acknowledges them, and retained Status publishing.
//
// Threads: every method and hook runs on the io_context's thread (the link
// posts its Paho callbacks there).

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>

#include "core/config.hpp"
#include "core/messages.hpp"
#include "core/outbox.hpp"
#include "io/mqtt_link.hpp"

namespace fg {

class BrokerSession {
  public:
    struct Hooks {
        std::function<void(const std::string& leaf, const std::string& payload, bool retained)>
            on_control;  ///< a message on a subscribed topic, by its leaf ("ControlCode")
        std::function<void(bool connected, const std::string& reason)> on_connection;
    };

    /// Reads [mqtt] password_file (throws ConfigError if unreadable).
    BrokerSession(boost::asio::io_context& io, const Config& config, Hooks hooks);
    ~BrokerSession();

    void start();
    void publish_event(const CamEvent& event);
    void publish_status(const std::string& json);
    /// A message that needs no outbox (an ack, a reply): sent now if connected, else dropped.
    void publish_direct(const std::string& leaf, const std::string& payload, int qos, bool retain);
    /// Calls `done` once every CamEvent is acknowledged, or after `max_wait`.
    void flush_then(std::chrono::milliseconds max_wait, std::function<void()> done);
    /// Publishes `offline` and disconnects (bounded wait).
    void stop();

    bool connected() const;
    std::size_t outbox_depth() const { return outbox_.size(); }
    std::uint64_t events_published() const { return events_published_; }
    std::uint64_t events_dropped() const { return outbox_.dropped(); }

  private:
    void pump();
    void on_delivered(std::uint64_t id);
    void on_failed(std::uint64_t id, const std::string& reason);
    void on_disconnected(const std::string& reason);
    void check_flushed();

    boost::asio::io_context& io_;
    std::string tower_;
    Hooks hooks_;
    Outbox outbox_;
    std::unique_ptr<MqttLink> link_;
    std::unordered_map<std::uint64_t, std::uint64_t> seq_by_publish_id_;
    std::uint64_t events_published_ = 0;
    std::function<void()> flushed_;
    boost::asio::steady_timer flush_timer_;
    boost::asio::steady_timer retry_timer_;
};

}  // namespace fg
