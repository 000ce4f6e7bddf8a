#pragma once
// fg-soak: the ground station of the soak. A Paho client straight on the broker (not
// through the gate) subscribed to the tower's CamEvent and Status at QoS 1; each message
// is queued with its arrival time for the driver to take().
//
// Threads: Paho's callback thread queues under the mutex; everything else is the
// driver's thread.

#include <chrono>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mqtt {
class async_client;
}

namespace fg::soak {

struct Observation {
    enum class Kind { Event, Status };
    Kind kind{};
    double t_s = 0.0;  ///< arrival, seconds since the soak's epoch
    nlohmann::json body;
};

class SoakSubscriber {
  public:
    /// Logs in as `user` (its own login: the tower's may be revoked by a fault).
    SoakSubscriber(std::string uri, std::string tower, std::chrono::steady_clock::time_point epoch,
                   std::string user, std::string password);
    ~SoakSubscriber();
    SoakSubscriber(const SoakSubscriber&) = delete;
    SoakSubscriber& operator=(const SoakSubscriber&) = delete;

    /// (Re)connects and subscribes, dropping an old connection first; throws
    /// std::runtime_error when the broker does not answer within 5 s.
    void connect();
    bool connected() const;
    /// Everything received since the last take(), oldest first.
    std::vector<Observation> take();
    /// Messages that were not JSON (CamEvent or Status): should stay 0.
    std::size_t malformed() const;
    void publish(const std::string& leaf, const std::string& payload);

  private:
    void on_message(const std::string& topic, const std::string& payload, bool retained);
    void disconnect();

    std::string uri_;
    std::string tower_;
    std::string user_, password_;
    std::chrono::steady_clock::time_point epoch_;
    std::unique_ptr<mqtt::async_client> client_;
    mutable std::mutex mutex_;
    std::vector<Observation> queue_;
    std::size_t malformed_ = 0;
};

}  // namespace fg::soak
