#pragma once
// Private to the Paho link: the state shared by paho_mqtt_link.cpp and
// paho_link_options.cpp. Threads: everything but Listener runs on the io thread.

#include <mqtt/async_client.h>

#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <thread>
#include <unordered_set>
#include <utility>

#include "core/rate_limiter.hpp"
#include "io/paho_mqtt_link.hpp"

namespace fg {

// Helpers shared by the link's two source files (paho_mqtt_link.cpp: the
// connection's life; paho_link_options.cpp: what each connect attempt sends).
namespace paho_detail {

constexpr int kQos1 = 1;

/// Paho carries a void* user context per token: we store the link-local id in it.
void* to_context(std::uint64_t id);
std::uint64_t from_context(const mqtt::token& tok);
/// A failed token's error, with the CONNACK refusal spelled out.
std::string token_error(const mqtt::token& tok);
bool is_tls(const std::string& uri);

}  // namespace paho_detail

using paho_detail::from_context;
using paho_detail::is_tls;
using paho_detail::kQos1;
using paho_detail::to_context;
using paho_detail::token_error;

struct PahoMqttLink::Core : std::enable_shared_from_this<Core> {
    /// Forwards Paho's completion of a token to a Core member on the io thread.
    /// Threads: on_success/on_failure run on a Paho thread; they only post.
    class Listener final : public mqtt::iaction_listener {
      public:
        using Fn = void (Core::*)(std::uint64_t id, bool ok, std::string reason);
        Listener(Core& core, Fn fn) : core_(core), fn_(fn) {}
        void on_success(const mqtt::token& tok) override { forward(from_context(tok), true, {}); }
        void on_failure(const mqtt::token& tok) override {
            forward(from_context(tok), false, token_error(tok));
        }

      private:
        void forward(std::uint64_t id, bool ok, std::string reason) {
            core_.post([fn = fn_, id, ok, reason = std::move(reason)](Core& c) mutable {
                (c.*fn)(id, ok, std::move(reason));
            });
        }
        Core& core_;
        Fn fn_;
    };

    Core(boost::asio::io_context& io_ctx, MqttSettings s, Handlers h)
        : io(io_ctx),
          settings(std::move(s)),
          handlers(std::move(h)),
          retry_timer(io_ctx),
          backoff(settings.reconnect_min) {
        // Persistence nullptr = MQTTCLIENT_PERSISTENCE_NONE. Nothing is sent while
        // disconnected (send_while_disconnected stays off), but Paho also counts
        // publishes queued for its send thread against max_buffered: make room for
        // a whole in-flight window, or a backlog fails with "No more messages can
        // be buffered".
        const mqtt::create_options create(settings.mqtt_version, settings.max_inflight);
        client =
            std::make_unique<mqtt::async_client>(settings.uris.front(), settings.client_id, create,
                                                 static_cast<mqtt::iclient_persistence*>(nullptr));
    }

    ~Core() {
        if (diagnosis.joinable()) diagnosis.join();  // bounded by its timeout
        try {
            client->disable_callbacks();
        } catch (const std::exception&) {
            // Destroying anyway; nothing useful to do with the error.
        }
    }

    /// Runs fn on the io thread if the link still exists; safe from any thread.
    template <typename Fn>
    void post(Fn&& fn) {
        boost::asio::post(io, [weak = weak_from_this(), fn = std::forward<Fn>(fn)]() mutable {
            if (auto self = weak.lock()) fn(*self);
        });
    }

    void install_callbacks();
    void try_connect();
    mqtt::connect_options connect_options_for(const std::string& uri);
    void on_connect_done(std::uint64_t attempt, bool ok, std::string reason);
    void on_connected_now();
    void report_connect_failure(const std::string& uri, const std::string& reason);
    void start_diagnosis(const std::string& uri);
    void on_diagnosis(const std::string& uri, const std::string& verdict);
    std::string current_password() const;
    mqtt::ssl_options ssl_options();
    void on_connection_lost(std::string cause);
    void on_publish_done(std::uint64_t id, bool ok, std::string reason);
    void on_subscribe_done(std::uint64_t index, bool ok, std::string reason);
    void schedule_retry();
    void disconnect_quietly();
    void fail_later(std::uint64_t id, std::string reason);
    std::uint64_t publish(const std::string& topic, const std::string& payload, int qos,
                          bool retain);
    void stop(std::chrono::milliseconds timeout);

    boost::asio::io_context& io;
    const MqttSettings settings;
    const Handlers handlers;
    boost::asio::steady_timer retry_timer;
    std::chrono::milliseconds backoff;
    std::atomic<bool> is_connected{false};
    bool started = false;
    bool stopping = false;
    std::uint64_t attempt = 0;  // tags connect tokens so a stale outcome is ignored
    std::size_t uri_index = 0;
    KeyedRateLimiter failure_log{std::chrono::minutes(1), 16};  // one key per reason
    std::uint64_t failures_in_row = 0;
    std::string tls_error;      // diagnose_tls's verdict for diagnosed_uri
    std::string diagnosed_uri;  // cleared on success, so a new failure is diagnosed again
    bool diagnosing = false;
    std::thread diagnosis;                      // joined before the Core goes
    std::uint64_t next_id = 1;                  // id 0 is the link's own `online` publish
    std::unordered_set<std::uint64_t> pending;  // handed to Paho, outcome not yet reported

    // Declared before `client` so they outlive it: Paho holds raw pointers to them.
    Listener connect_listener{*this, &Core::on_connect_done};
    Listener publish_listener{*this, &Core::on_publish_done};
    Listener subscribe_listener{*this, &Core::on_subscribe_done};
    std::unique_ptr<mqtt::async_client> client;
};

}  // namespace fg
