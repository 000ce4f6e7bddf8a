#include "io/paho_mqtt_link.hpp"

#include <mqtt/async_client.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/asio/steady_timer.hpp>
#include <cstdint>
#include <fstream>
#include <thread>
#include <unordered_set>
#include <utility>

#include "core/rate_limiter.hpp"
#include "io/tls_diagnosis.hpp"

namespace fg {

namespace {

constexpr int kQos1 = 1;

// Paho carries a void* user context per token: we store the link-local id in it.
void* to_context(std::uint64_t id) {
    return reinterpret_cast<void*>(static_cast<std::uintptr_t>(id));
}
std::uint64_t from_context(const mqtt::token& tok) {
    return static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(tok.get_user_context()));
}

// MQTT 3.1.1 CONNACK refusals, which Paho C reports as bare return codes.
std::string connack_text(int rc) {
    switch (rc) {
        case 1:
            return "refused: unacceptable protocol version";
        case 2:
            return "refused: client id rejected";
        case 3:
            return "refused: server unavailable";
        case 4:
            return "refused: bad user name or password";
        case 5:
            return "refused: not authorized";
        case 0x86:  // MQTT 5 reason codes
            return "refused: bad user name or password";
        case 0x87:
            return "refused: not authorized";
        case 0x85:
            return "refused: client id rejected";
        default:
            return mqtt::exception::error_str(rc);
    }
}

std::string token_error(const mqtt::token& tok) {
    int rc = tok.get_return_code();
    // MQTT 5 refusals come as reason codes >= 0x80; 0xFF means "not MQTT 5".
    const int reason = tok.get_reason_code();
    if (reason >= 0x80 && reason < 0xFF) rc = reason;
    const std::string text = connack_text(rc);
    return "Paho error " + std::to_string(rc) + (text.empty() ? "" : " (" + text + ")");
}

bool is_tls(const std::string& uri) {
    return uri.rfind("ssl://", 0) == 0 || uri.rfind("mqtts://", 0) == 0 ||
           uri.rfind("wss://", 0) == 0;
}

}  // namespace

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

void PahoMqttLink::Core::install_callbacks() {
    // Threads: both handlers run on a Paho thread; they copy what they need and post.
    client->set_connection_lost_handler([this](const std::string& cause) {
        post([cause](Core& c) { c.on_connection_lost(cause); });
    });
    client->set_message_callback([this](mqtt::const_message_ptr msg) {
        post([topic = msg->get_topic(), payload = msg->to_string(),
              retained = msg->is_retained()](Core& c) {
            if (!c.stopping && c.handlers.on_message)
                c.handlers.on_message(topic, payload, retained);
        });
    });
}

mqtt::connect_options PahoMqttLink::Core::connect_options_for(const std::string& uri) {
    mqtt::connect_options opts;
    opts.set_mqtt_version(settings.mqtt_version);
    if (settings.mqtt_version >= 5) {
        opts.set_clean_start(settings.clean_session);
        // A persistent session in MQTT 5 needs an expiry, or it ends with the connection.
        if (!settings.clean_session)
            opts.set_properties(mqtt::properties{
                {mqtt::property::SESSION_EXPIRY_INTERVAL, std::uint32_t{7 * 24 * 3600}}});
    } else {
        opts.set_clean_session(settings.clean_session);
    }
    opts.set_keep_alive_interval(settings.keepalive_s);
    opts.set_connect_timeout(
        std::max(std::chrono::seconds(1),
                 std::chrono::ceil<std::chrono::seconds>(settings.connect_timeout)));
    opts.set_automatic_reconnect(false);  // our own loop also covers a failed first connect
    opts.set_max_inflight(settings.max_inflight);
    opts.set_servers(mqtt::string_collection::create(uri));
    opts.set_will(
        mqtt::will_options(settings.availability_topic, std::string("offline"), kQos1, true));
    if (!settings.username.empty()) {
        opts.set_user_name(settings.username);
        opts.set_password(current_password());
    }
    if (is_tls(uri)) opts.set_ssl(ssl_options());
    return opts;
}

// Re-read on every attempt, so an operator can fix or rotate the password
// without restarting the daemon. An unreadable file sends an empty password
// (the broker refuses it, and that refusal is reported).
std::string PahoMqttLink::Core::current_password() const {
    if (settings.password_file.empty()) return settings.password;
    std::ifstream in(settings.password_file);
    std::string line;
    if (!in || !std::getline(in, line)) {
        spdlog::warn("MQTT: password_file {} cannot be read", settings.password_file);
        return {};
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

mqtt::ssl_options PahoMqttLink::Core::ssl_options() {
    mqtt::ssl_options ssl;
    if (!settings.ca_file.empty()) ssl.set_trust_store(settings.ca_file);
    if (!settings.cert_file.empty()) ssl.set_key_store(settings.cert_file);
    if (!settings.key_file.empty()) ssl.set_private_key(settings.key_file);
    ssl.set_enable_server_cert_auth(true);
    ssl.set_verify(settings.verify_hostname);
    // No set_error_handler: Paho C++ 1.2 leaves Paho C a dangling pointer for
    // it (a crash on the first TLS error). tls_diagnosis.hpp says why instead.
    return ssl;
}

void PahoMqttLink::Core::try_connect() {
    if (stopping) return;
    const std::string& uri = settings.uris[uri_index];
    ++attempt;
    try {
        client->connect(connect_options_for(uri), to_context(attempt), connect_listener);
    } catch (const mqtt::exception& e) {
        on_connect_done(attempt, false, e.what());
    }
}

void PahoMqttLink::Core::on_connect_done(std::uint64_t id, bool ok, std::string reason) {
    if (id != attempt || is_connected) return;  // a superseded attempt
    if (stopping) {
        // stop() ran while this attempt was under way: leave without `online`.
        if (ok) disconnect_quietly();
        return;
    }
    if (ok) {
        on_connected_now();
        return;
    }
    const std::string& uri = settings.uris[uri_index];
    if (is_tls(uri) && uri == diagnosed_uri && !tls_error.empty()) {
        reason += " (TLS: " + tls_error + ")";
    } else if (is_tls(uri)) {
        start_diagnosis(uri);
    }
    report_connect_failure(uri, reason);
    uri_index = (uri_index + 1) % settings.uris.size();
    schedule_retry();
}

// Every failure goes to the handler; the log gets each reason when it is new,
// every time for a refused login (the credentials are wrong now, not just once),
// and otherwise once a minute per reason, so a long outage stays readable.
void PahoMqttLink::Core::report_connect_failure(const std::string& uri, const std::string& reason) {
    ++failures_in_row;
    const bool login = reason.find("refused") != std::string::npos;
    if (failure_log.allow(reason, Clock::now()) || login) {
        spdlog::warn("MQTT: cannot connect to {}: {} (attempt {}); retrying every {}..{} ms", uri,
                     reason, failures_in_row, settings.reconnect_min.count(),
                     settings.reconnect_max.count());
    }
    if (handlers.on_connect_failed) handlers.on_connect_failed(uri, reason);
}

// Threads: the check runs on its own thread (it blocks on the network); the
// verdict is posted to the io thread. ~Core joins the thread.
void PahoMqttLink::Core::start_diagnosis(const std::string& uri) {
    if (diagnosing || uri == diagnosed_uri) return;
    TlsCheck check;
    if (!split_host_port(uri, check.host, check.port)) return;
    check.ca_file = settings.ca_file;
    check.cert_file = settings.cert_file;
    check.key_file = settings.key_file;
    check.verify_hostname = settings.verify_hostname;
    if (diagnosis.joinable()) diagnosis.join();  // the previous one has finished
    diagnosing = true;
    diagnosis = std::thread([&io_ctx = io, weak = weak_from_this(), check, uri] {
        std::string verdict = diagnose_tls(check, std::chrono::seconds(3));
        boost::asio::post(io_ctx, [weak, uri, verdict = std::move(verdict)] {
            if (auto self = weak.lock()) self->on_diagnosis(uri, verdict);
        });
    });
}

void PahoMqttLink::Core::on_diagnosis(const std::string& uri, const std::string& verdict) {
    diagnosing = false;
    if (is_connected) return;
    diagnosed_uri = uri;
    tls_error = verdict;
    if (verdict.empty()) return;
    spdlog::warn("MQTT: cannot connect to {}: TLS: {}", uri, verdict);
    if (handlers.on_connect_failed) handlers.on_connect_failed(uri, "TLS: " + verdict);
}

void PahoMqttLink::Core::on_connected_now() {
    is_connected = true;
    diagnosed_uri.clear();
    tls_error.clear();
    failure_log = KeyedRateLimiter{std::chrono::minutes(1), 16};  // a new outage logs afresh
    failures_in_row = 0;
    backoff = settings.reconnect_min;
    spdlog::info("MQTT: connected to {} as {}", settings.uris[uri_index], settings.client_id);
    try {
        // Paho neither re-publishes nor resubscribes after a reconnect: do both here.
        client->publish(settings.availability_topic, "online", 6, kQos1, true, to_context(0),
                        publish_listener);
        for (std::size_t i = 0; i < settings.subscriptions.size(); ++i) {
            client->subscribe(settings.subscriptions[i], kQos1, to_context(i), subscribe_listener);
        }
    } catch (const mqtt::exception& e) {
        // The connection dropped again already; connection_lost follows.
        spdlog::warn("MQTT: setting up the session failed: {}", e.what());
    }
    if (handlers.on_connected) handlers.on_connected();
}

void PahoMqttLink::Core::on_connection_lost(std::string cause) {
    if (!is_connected || stopping) return;
    is_connected = false;
    if (cause.empty()) cause = "connection lost";
    spdlog::warn("MQTT: disconnected from {}: {}", settings.uris[uri_index], cause);
    // Paho may never complete these (DESIGN.md part 4): report them failed now.
    std::vector<std::uint64_t> lost(pending.begin(), pending.end());
    pending.clear();
    std::sort(lost.begin(), lost.end());
    for (const auto id : lost) {
        if (handlers.on_failed) handlers.on_failed(id, "connection lost: " + cause);
    }
    if (handlers.on_disconnected) handlers.on_disconnected(cause);
    backoff = settings.reconnect_min;
    schedule_retry();
}

void PahoMqttLink::Core::on_publish_done(std::uint64_t id, bool ok, std::string reason) {
    if (id == 0) {
        if (!ok) spdlog::warn("MQTT: publishing `online` failed: {}", reason);
        return;
    }
    if (pending.erase(id) == 0) return;  // already reported failed with the connection
    if (ok) {
        if (handlers.on_delivered) handlers.on_delivered(id);
    } else if (handlers.on_failed) {
        handlers.on_failed(id, reason);
    }
}

void PahoMqttLink::Core::on_subscribe_done(std::uint64_t index, bool ok, std::string reason) {
    if (ok || index >= settings.subscriptions.size()) return;
    spdlog::warn("MQTT: subscribing to {} failed: {}", settings.subscriptions[index], reason);
}

void PahoMqttLink::Core::schedule_retry() {
    if (stopping) return;
    retry_timer.expires_after(backoff);
    // Threads: the wait handler runs on the io thread.
    retry_timer.async_wait([weak = weak_from_this()](const boost::system::error_code& ec) {
        if (ec) return;  // cancelled by stop()
        if (auto self = weak.lock()) self->try_connect();
    });
    backoff = std::min(backoff * 2, settings.reconnect_max);
}

void PahoMqttLink::Core::disconnect_quietly() {
    try {
        client->disconnect(0);  // not waited on: its completion needs nobody
    } catch (const mqtt::exception&) {
        // Already disconnected.
    }
}

void PahoMqttLink::Core::fail_later(std::uint64_t id, std::string reason) {
    post([id, reason = std::move(reason)](Core& c) {
        if (c.handlers.on_failed) c.handlers.on_failed(id, reason);
    });
}

std::uint64_t PahoMqttLink::Core::publish(const std::string& topic, const std::string& payload,
                                          int qos, bool retain) {
    const std::uint64_t id = next_id++;
    if (stopping || !is_connected) {
        fail_later(id, "not connected to the broker");
        return id;
    }
    try {
        client->publish(topic, payload.data(), payload.size(), qos, retain, to_context(id),
                        publish_listener);
        pending.insert(id);
    } catch (const mqtt::exception& e) {
        fail_later(id, e.what());
    }
    return id;
}

void PahoMqttLink::Core::stop(std::chrono::milliseconds timeout) {
    if (stopping) return;
    stopping = true;
    retry_timer.cancel();
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    const auto left = [&] {
        return std::max(std::chrono::milliseconds(0),
                        std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now()));
    };
    if (client->is_connected()) {
        // Waiting is fine here: this is the control thread, and Paho completes
        // these tokens on its own threads.
        try {
            if (!client->publish(settings.availability_topic, "offline", 7, kQos1, true)
                     ->wait_for(left())) {
                spdlog::warn("MQTT: `offline` not acknowledged within {} ms", timeout.count());
            }
            client->disconnect(static_cast<int>(left().count()))->wait_for(left());
        } catch (const mqtt::exception& e) {
            spdlog::warn("MQTT: clean disconnect failed: {}", e.what());
        }
    }
    is_connected = false;
    pending.clear();
    spdlog::info("MQTT: stopped");
}

PahoMqttLink::PahoMqttLink(boost::asio::io_context& io, MqttSettings settings, Handlers handlers)
    : core_(std::make_shared<Core>(io, std::move(settings), std::move(handlers))) {
    core_->install_callbacks();
}

PahoMqttLink::~PahoMqttLink() = default;

void PahoMqttLink::start() {
    if (core_->started) return;
    core_->started = true;
    core_->try_connect();
}

bool PahoMqttLink::connected() const {
    return core_->is_connected;
}

std::string PahoMqttLink::current_uri() const {
    return core_->settings.uris[core_->uri_index];
}

std::uint64_t PahoMqttLink::publish(const std::string& topic, const std::string& payload, int qos,
                                    bool retain) {
    return core_->publish(topic, payload, qos, retain);
}

void PahoMqttLink::stop(std::chrono::milliseconds timeout) {
    core_->stop(timeout);
}

}  // namespace fg
