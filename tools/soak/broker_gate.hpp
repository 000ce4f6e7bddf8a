#pragma once
// fg-soak: a TCP forwarder between the daemon and mosquitto (both on 127.0.0.1) that the
// soak can hold shut. While held it accepts no new connection and reads nothing more
// from the daemon's side, so the daemon publishes nothing while the soak's subscriber
// is away: after a broker restart without persistence the subscriber is connected and
// subscribed again BEFORE the daemon's resent CamEvents reach the broker, and the
// reconciliation counts what the tower delivered, not a race of the soak's own client.
// To the daemon a held gate looks like a broker that does not answer yet.
//
// Threads: one forwarding thread of its own; hold()/release() from any thread.

#include <atomic>
#include <cstdint>
#include <thread>

namespace fg::soak {

class BrokerGate {
  public:
    /// Listens on a free 127.0.0.1 port, forwards each connection to `broker_port`.
    explicit BrokerGate(int broker_port);
    ~BrokerGate();
    BrokerGate(const BrokerGate&) = delete;
    BrokerGate& operator=(const BrokerGate&) = delete;

    int port() const { return port_; }
    void hold() { held_ = true; }
    void release() { held_ = false; }
    bool held() const { return held_; }
    /// Connections the daemon opened through the gate so far (each login attempt).
    std::uint64_t accepted() const { return accepted_; }

  private:
    void run();  // Threads: the forwarding thread
    int broker_port_;
    int listen_fd_ = -1;
    int port_ = 0;
    std::atomic<bool> held_{false};
    std::atomic<bool> stop_{false};
    std::atomic<std::uint64_t> accepted_{0};
    std::thread thread_;
};

}  // namespace fg::soak
