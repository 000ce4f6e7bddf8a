#pragma once
// MqttLink over Paho C++ async_client (see io/mqtt_link.hpp for the contract).
//
// A fixed client id and a persistent session (by default), MQTT 3.1.1 or 5,
// TLS with hostname verification, a password re-read from its file on every
// attempt. No Paho persistence and no Paho offline buffer: the daemon's Outbox is the
// only buffer, because Paho silently loses in-flight QoS 1 messages when the
// broker comes back without the session (DESIGN.md part 4). The link reports
// every publish it has handed to Paho as failed when the connection drops, so
// the Outbox sends it again; a late Paho completion for it is ignored.

#include <memory>

#include "io/mqtt_link.hpp"

namespace fg {

class PahoMqttLink final : public MqttLink {
  public:
    PahoMqttLink(boost::asio::io_context& io, MqttSettings settings, Handlers handlers);
    ~PahoMqttLink() override;
    PahoMqttLink(const PahoMqttLink&) = delete;
    PahoMqttLink& operator=(const PahoMqttLink&) = delete;

    void start() override;
    bool connected() const override;
    std::string current_uri() const override;
    std::uint64_t publish(const std::string& topic, const std::string& payload, int qos,
                          bool retain) override;
    void stop(std::chrono::milliseconds timeout) override;

    struct Core;

  private:
    // Shared so closures posted by Paho threads can tell (weak_ptr) that the
    // link is gone; only this object owns it.
    std::shared_ptr<Core> core_;
};

}  // namespace fg
