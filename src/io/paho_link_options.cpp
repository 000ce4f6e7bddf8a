#include <spdlog/spdlog.h>

#include <algorithm>
#include <fstream>

#include "io/paho_link_core.hpp"
#include "io/tls_diagnosis.hpp"

namespace fg {

namespace {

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

}  // namespace

namespace paho_detail {

void* to_context(std::uint64_t id) {
    return reinterpret_cast<void*>(static_cast<std::uintptr_t>(id));
}
std::uint64_t from_context(const mqtt::token& tok) {
    return static_cast<std::uint64_t>(reinterpret_cast<std::uintptr_t>(tok.get_user_context()));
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

}  // namespace paho_detail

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

}  // namespace fg
