#pragma once
// Test support: an MqttLink with no broker behind it, for unit tests of what
// sits on the link (BrokerSession) on a manually run io_context. The test plays
// the broker: it connects and drops the link, acknowledges or fails publishes
// and delivers messages. Like the Paho link, every handler is posted onto the
// io_context, never called inside a link method: run io.poll() to deliver.
//
//   boost::asio::io_context io;
//   FakeMqttLinks links;
//   BrokerSession session(io, config, hooks, links.factory(io));
//   links.last().connect();  io.poll();          // on_connected ran
//   auto& p = links.last().published().back();   // what the session sent
//   links.last().ack(p.id);  io.poll();          // on_delivered ran
//
// Threads: one, the test's (it runs the io_context itself).

#include <boost/asio/io_context.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "io/mqtt_link.hpp"

namespace fg::test {

class FakeMqttLink final : public MqttLink {
  public:
    struct Published {
        std::uint64_t id = 0;
        std::string topic;
        std::string payload;
        int qos = 0;
        bool retain = false;
    };

    FakeMqttLink(boost::asio::io_context& io, MqttSettings settings, Handlers handlers);

    // MqttLink
    void start() override { ++starts_; }
    bool connected() const override { return connected_; }
    std::string current_uri() const override;
    /// Recorded; while disconnected it fails at once (posted), as the contract says.
    std::uint64_t publish(const std::string& topic, const std::string& payload, int qos,
                          bool retain) override;
    void stop(std::chrono::milliseconds timeout) override;

    // The broker's side, played by the test.
    void connect();
    void drop(const std::string& reason);
    void refuse_connect(const std::string& reason);
    void ack(std::uint64_t id);
    void fail(std::uint64_t id, const std::string& reason);
    void deliver(const std::string& topic, const std::string& payload, bool retained);

    const MqttSettings& settings() const { return settings_; }
    const std::vector<Published>& published() const { return published_; }
    /// The publishes on `topic`, oldest first.
    std::vector<Published> published_on(const std::string& topic) const;
    int starts() const { return starts_; }
    bool stopped() const { return stopped_; }

  private:
    boost::asio::io_context& io_;
    MqttSettings settings_;
    Handlers handlers_;
    bool connected_ = false;
    bool stopped_ = false;
    int starts_ = 0;
    std::uint64_t next_id_ = 1;
    std::vector<Published> published_;
};

/// The MqttLinkFactory a test hands to the code under test; keeps every link
/// it made so the test can drive it (the code under test owns the link).
class FakeMqttLinks {
  public:
    MqttLinkFactory factory(boost::asio::io_context& io);
    /// The most recently made link (it must exist and still be alive).
    FakeMqttLink& last();
    std::size_t made() const { return links_.size(); }

  private:
    std::vector<FakeMqttLink*> links_;
};

}  // namespace fg::test
