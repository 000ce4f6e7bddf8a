#pragma once
// Test support: an MQTT client of the test's own (Paho), to watch what the
// daemon publishes and to send it messages.
//
//   fg::test::MqttProbe probe;
//   probe.connect(broker.uri());
//   probe.subscribe("GGS/FWT/T01/#");
//   auto m = probe.wait_for(fg::test::MqttProbe::on_topic("GGS/FWT/T01/Availability"),
//                           std::chrono::seconds(5));
//   ASSERT_TRUE(m); EXPECT_EQ(m->payload, "online"); EXPECT_TRUE(m->retained);
//
// connect/subscribe/publish block until the broker answers (and throw
// std::runtime_error when it does not within their timeout). wait_for blocks
// on a condition variable fed by Paho's message callback: no polling.

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace mqtt {
class async_client;
}

namespace fg::test {

struct Received {
    std::string topic;
    std::string payload;
    bool retained = false;  ///< true when the broker sent it as a stored retained message
    /// When it arrived (the wall clock, to compare with file times and CamEvent timestamps).
    std::chrono::system_clock::time_point at = std::chrono::system_clock::now();
};

class MqttProbe {
  public:
    using Pred = std::function<bool(const Received&)>;

    /// Empty id: a unique "fg-probe-<pid>-<n>".
    explicit MqttProbe(std::string client_id = {});
    ~MqttProbe();
    MqttProbe(const MqttProbe&) = delete;
    MqttProbe& operator=(const MqttProbe&) = delete;

    void connect(const std::string& uri,
                 std::chrono::milliseconds timeout = std::chrono::seconds(5));
    void subscribe(const std::string& filter, int qos = 1,
                   std::chrono::milliseconds timeout = std::chrono::seconds(5));
    /// Waits for the broker's acknowledgement (QoS 1/2) or the send (QoS 0).
    void publish(const std::string& topic, const std::string& payload, int qos = 1,
                 bool retain = false, std::chrono::milliseconds timeout = std::chrono::seconds(5));
    void disconnect();
    /// false: a persistent session (fixed client id), so a broker with
    /// persistence queues QoS 1 messages for this probe while it is away.
    void set_clean_session(bool clean) { clean_session_ = clean; }
    /// Log in with these on the next connect().
    void set_credentials(std::string user, std::string password) {
        user_ = std::move(user);
        password_ = std::move(password);
    }
    /// For ssl:// URIs: trust this PEM CA (hostname verified).
    void set_ca_file(std::string ca_file) { ca_file_ = std::move(ca_file); }
    /// For ssl:// URIs: present this client certificate (PEM) and key.
    void set_client_cert(std::string cert_file, std::string key_file) {
        cert_file_ = std::move(cert_file);
        key_file_ = std::move(key_file);
    }

    /// The first message received so far (oldest first) or arriving within
    /// `timeout` that satisfies pred; nullopt on timeout. Call clear() first
    /// to wait only for messages that arrive from now on.
    std::optional<Received> wait_for(const Pred& pred, std::chrono::milliseconds timeout);
    /// Every message received so far, oldest first.
    std::vector<Received> messages() const;
    /// Forgets the messages received so far.
    void clear();

    static Pred on_topic(std::string topic);
    static Pred message_is(std::string topic, std::string payload);

  private:
    void on_message(Received r);  // Threads: a Paho thread

    std::string client_id_;
    bool clean_session_ = true;
    std::string user_;
    std::string password_;
    std::string ca_file_;
    std::string cert_file_;
    std::string key_file_;
    std::unique_ptr<mqtt::async_client> client_;
    mutable std::mutex mutex_;
    std::condition_variable arrived_;
    std::vector<Received> messages_;
};

}  // namespace fg::test
