#pragma once
// firegimbalctl's MQTT client: connect (TLS, login), subscribe, publish, and
// wait for a message that satisfies a predicate, with a deadline.
//
// Threads: Paho's callbacks (message arrived, connection lost) run on a Paho
// thread and only append to a queue under the mutex and notify; the main
// thread waits on the condition variable, so nothing polls. interrupt() may be
// called from any thread (the signal thread).

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "ctl_options.hpp"

namespace mqtt {
class async_client;
}

namespace fg::ctl {

struct Message {
    std::string topic;
    std::string payload;
};

class Client {
  public:
    /// Connects; throws CtlError(kExUnavailable) naming the broker(s) and the reason.
    Client(const Connection& connection, std::chrono::milliseconds timeout);
    ~Client();
    Client(const Client&) = delete;
    Client& operator=(const Client&) = delete;

    void subscribe(const std::string& topic);
    /// QoS 1, not retained. `expiry` (MQTT 5 only; ignored on 3.1.1): the broker
    /// discards the message if it cannot be delivered within it.
    void publish(const std::string& topic, const std::string& payload,
                 std::optional<std::chrono::seconds> expiry = std::nullopt);

    /// The next message (in arrival order, each handed out once) for which
    /// `pred` holds; messages that fail it are dropped. nullopt on timeout.
    /// Throws CtlError: kExUnavailable when the connection is lost,
    /// kExInterrupted after interrupt().
    std::optional<Message> next(const std::function<bool(const Message&)>& pred,
                                std::optional<std::chrono::milliseconds> timeout);
    /// Wakes next() (SIGINT/SIGTERM): it throws CtlError(kExInterrupted).
    void interrupt();
    void disconnect();

  private:
    std::string uris_;  // for messages
    int mqtt_version_;
    std::chrono::milliseconds timeout_;
    /// A broker's own acknowledgement (SUBACK, PUBACK) may take longer than a short
    /// --timeout on a loaded link, which is meant for the tower's answer.
    std::chrono::milliseconds broker_wait() const {
        return std::max<std::chrono::milliseconds>(timeout_, std::chrono::seconds(10));
    }
    std::unique_ptr<mqtt::async_client> client_;
    std::mutex mutex_;
    std::condition_variable arrived_;
    std::deque<Message> queue_;
    std::optional<std::string> lost_;
    bool interrupted_ = false;
};

}  // namespace fg::ctl
