#pragma once
// firegimbal-ingest's MQTT 5 connection (Paho C++ async): a persistent session under a
// stable client id (clean start off, session expiry [mqtt] session_expiry_s), so the
// broker queues a worker's messages while it restarts; the subscriptions of
// ingest_plan (shared with --group) renewed on every connect; reconnects on its own.
//
// Acknowledgement (docs/ingest.md "When a message is acknowledged"): Paho C 1.3.12 sends
// a QoS 1 PUBACK when the message callback returns (measured: no manual acks in Paho
// C++ 1.2). The callback therefore stages the message synchronously: it is acknowledged
// only once on disk, and Paho reads no further message meanwhile (back-pressure).
//
// Threads: the message callback and connected/lost handlers run on Paho's threads; the
// callback calls OnMessage and blocks while it runs. connect_once/stop from the main
// thread; send from any thread.

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "ingest_config.hpp"
#include "ingest_worker.hpp"

namespace mqtt {
class async_client;
}

namespace fg::ingest {

class IngestClient final : public FetchSender {
  public:
    using OnMessage = std::function<void(const std::string& topic, std::string_view payload)>;
    IngestClient(const Settings& settings, OnMessage on_message);
    ~IngestClient() override;

    /// One connect attempt (with automatic reconnect from then on); the error or empty.
    std::string connect_once(std::chrono::seconds timeout);
    /// Disconnects (the session stays at the broker), waiting at most `timeout`; no
    /// callback starts after it returns.
    void stop(std::chrono::milliseconds timeout);
    bool send(const std::string& topic, const std::string& payload) override;

  private:
    class Listener;
    const Settings& settings_;
    OnMessage on_message_;
    std::unique_ptr<Listener> subscribe_listener_;
    std::unique_ptr<mqtt::async_client> client_;
};

}  // namespace fg::ingest
