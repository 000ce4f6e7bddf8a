#pragma once
// The broker connection: Paho C++ async client behind a small interface.
// Connects with its own reconnect backoff (Paho's automatic reconnect does not
// cover a failed first connect), sets the retained Availability Last Will,
// re-subscribes and re-publishes `online` on every (re)connect.
//
// Threads: Paho calls back on its own threads; the link only asio::post()s
// onto the given io_context and returns, so every Handlers member runs on the
// control loop thread. No call here waits on a Paho token.

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fg {

struct MqttSettings {
    std::vector<std::string> uris;  ///< tcp://host:port ...; tried in turn (failover)
    std::string client_id;
    std::string username;
    std::string password;         ///< used when password_file is empty
    std::string password_file;    ///< re-read on every attempt (rotated credentials work)
    std::string ca_file;          ///< PEM trust store for ssl://; empty = the system's
    std::string cert_file;        ///< PEM client certificate (optional)
    std::string key_file;         ///< PEM client key; empty = inside cert_file
    bool verify_hostname = true;  ///< the broker certificate must name the URI's host
    int mqtt_version = 4;         ///< 4 = MQTT 3.1.1, 5 = MQTT 5
    /// false = persistent session: the broker keeps subscriptions and queued
    /// QoS 1 messages for this client id while it is away.
    bool clean_session = false;
    int max_inflight = 65535;  ///< Paho's window: a backlog drains at line speed
    int keepalive_s = 30;
    std::chrono::milliseconds reconnect_min{500};
    std::chrono::milliseconds reconnect_max{30000};
    /// How long one attempt waits for CONNACK (a frozen broker accepts TCP but never answers).
    std::chrono::milliseconds connect_timeout{10000};
    std::string availability_topic;          ///< GGS/FWT/<tower>/Availability
    std::vector<std::string> subscriptions;  ///< QoS 1
};

class MqttLink {
  public:
    struct Handlers {
        std::function<void()> on_connected;
        std::function<void(const std::string& reason)> on_disconnected;
        std::function<void(const std::string& topic, const std::string& payload, bool retained)>
            on_message;
        /// The broker acknowledged the publish with this id (QoS 1 PUBACK).
        std::function<void(std::uint64_t id)> on_delivered;
        /// The publish with this id failed or was lost with the connection.
        std::function<void(std::uint64_t id, const std::string& reason)> on_failed;
        /// A connect attempt to `uri` failed (refused login, TLS, unreachable): every
        /// attempt, not only the first of a kind.
        std::function<void(const std::string& uri, const std::string& reason)> on_connect_failed;
    };

    virtual ~MqttLink() = default;
    /// Begin connecting (and keep reconnecting with backoff). Call once, on the io thread.
    virtual void start() = 0;
    /// Whether the broker session is up (as last seen by the io thread); any thread.
    virtual bool connected() const = 0;
    /// The broker URI connected to, or being tried; io thread.
    virtual std::string current_uri() const { return {}; }
    /// Non-blocking; the outcome arrives as on_delivered / on_failed with the returned id.
    /// Ids increase from 1. While disconnected it fails at once (on_failed is posted,
    /// never called inside publish). Call on the io thread.
    virtual std::uint64_t publish(const std::string& topic, const std::string& payload, int qos,
                                  bool retain) = 0;
    /// Publish retained `offline`, disconnect; waits at most `timeout` (call off any Paho thread).
    virtual void stop(std::chrono::milliseconds timeout) = 0;
};

/// Throws std::invalid_argument naming the setting when `settings` cannot work
/// (no URI, an unknown scheme, backoff bounds out of order).
std::unique_ptr<MqttLink> make_paho_link(boost::asio::io_context& io, MqttSettings settings,
                                         MqttLink::Handlers handlers);

/// How the daemon's BrokerSession gets its link: the daemon's wiring passes
/// paho_link_factory(io); unit tests pass one that builds a fake
/// (tests/support/fake_mqtt_link.hpp). Called once, on the io thread; may throw
/// std::invalid_argument like make_paho_link.
using MqttLinkFactory =
    std::function<std::unique_ptr<MqttLink>(MqttSettings settings, MqttLink::Handlers handlers)>;

/// make_paho_link on `io` (which must outlive every link it makes).
MqttLinkFactory paho_link_factory(boost::asio::io_context& io);

}  // namespace fg
