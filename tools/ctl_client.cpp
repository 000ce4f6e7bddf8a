#include "ctl_client.hpp"

#include <mqtt/async_client.h>
#include <unistd.h>

namespace fg::ctl {
namespace {

std::string join(const std::vector<std::string>& v) {
    std::string s;
    for (const auto& x : v)
        s += (s.empty() ? "" : ", ") + x;
    return s;
}

mqtt::connect_options connect_options(const Connection& c, std::chrono::milliseconds timeout) {
    auto b = mqtt::connect_options_builder()
                 .clean_session(true)
                 .mqtt_version(c.mqtt_version == 5 ? MQTTVERSION_5 : MQTTVERSION_3_1_1)
                 .connect_timeout(std::chrono::duration_cast<std::chrono::seconds>(timeout) +
                                  std::chrono::seconds(1))
                 .keep_alive_interval(std::chrono::seconds(30));
    if (c.mqtt_version == 5) b.clean_start(true);
    if (!c.username.empty()) b.user_name(c.username).password(c.password);
    if (c.uris.size() > 1) b.servers(std::make_shared<mqtt::string_collection>(c.uris));
    const bool tls = std::any_of(c.uris.begin(), c.uris.end(), [](const std::string& u) {
        return u.starts_with("ssl://") || u.starts_with("mqtts://");
    });
    if (tls) {
        auto ssl = mqtt::ssl_options_builder();
        ssl.enable_server_cert_auth(true).verify(c.verify_hostname);
        if (!c.ca_file.empty()) ssl.trust_store(c.ca_file);
        if (!c.cert_file.empty()) ssl.key_store(c.cert_file);
        if (!c.key_file.empty()) ssl.private_key(c.key_file);
        b.ssl(ssl.finalize());
    }
    return b.finalize();
}

}  // namespace

Client::Client(const Connection& c, std::chrono::milliseconds timeout)
    : uris_(join(c.uris)), mqtt_version_(c.mqtt_version), timeout_(timeout) {
    if (c.uris.empty()) throw CtlError(kExUsage, "no broker URI given");
    const std::string id = "firegimbalctl-" + std::to_string(::getpid());
    try {
        client_ = std::make_unique<mqtt::async_client>(
            c.uris.front(), id,
            mqtt::create_options(c.mqtt_version == 5 ? MQTTVERSION_5 : MQTTVERSION_3_1_1));
        // Threads: Paho's; queue and notify only.
        client_->set_message_callback([this](mqtt::const_message_ptr m) {
            std::lock_guard lock(mutex_);
            queue_.push_back(Message{m->get_topic(), m->to_string()});
            arrived_.notify_all();
        });
        client_->set_connection_lost_handler([this](const std::string& cause) {
            std::lock_guard lock(mutex_);
            lost_ = cause.empty() ? "connection closed" : cause;
            arrived_.notify_all();
        });
        auto token = client_->connect(connect_options(c, timeout));
        if (!token->wait_for(timeout + std::chrono::seconds(2))) {
            throw CtlError(kExUnavailable, "no answer from broker " + uris_ + " in time");
        }
        token->get_connect_response();
    } catch (const mqtt::exception& e) {
        throw CtlError(kExUnavailable, "cannot connect to broker " + uris_ + ": " + e.what());
    }
}

Client::~Client() {
    try {
        if (client_ && client_->is_connected()) client_->disconnect()->wait_for(timeout_);
    } catch (const mqtt::exception&) {
        // exiting anyway
    }
}

void Client::subscribe(const std::string& topic) {
    try {
        if (!client_->subscribe(topic, 1)->wait_for(broker_wait())) {
            throw CtlError(kExTimeout, "broker did not confirm the subscription to " + topic);
        }
    } catch (const mqtt::exception& e) {
        throw CtlError(kExUnavailable, "cannot subscribe to " + topic + ": " + e.what());
    }
}

void Client::publish(const std::string& topic, const std::string& payload,
                     std::optional<std::chrono::seconds> expiry) {
    mqtt::properties props;
    if (expiry && mqtt_version_ == 5) {
        props.add(mqtt::property(mqtt::property::MESSAGE_EXPIRY_INTERVAL,
                                 static_cast<int32_t>(expiry->count())));
    }
    try {
        auto msg = mqtt::message::create(topic, payload.data(), payload.size(), 1, false, props);
        if (!client_->publish(msg)->wait_for(broker_wait())) {
            throw CtlError(kExTimeout, "broker did not acknowledge the message to " + topic);
        }
    } catch (const mqtt::exception& e) {
        throw CtlError(kExUnavailable, "cannot publish to " + topic + ": " + e.what());
    }
}

std::optional<Message> Client::next(const std::function<bool(const Message&)>& pred,
                                    std::optional<std::chrono::milliseconds> timeout) {
    // A plain time point (not an optional) keeps gcc's -Wmaybe-uninitialized quiet at -O2.
    const auto deadline = timeout ? std::chrono::steady_clock::now() + *timeout
                                  : std::chrono::steady_clock::time_point::max();
    std::unique_lock lock(mutex_);
    while (true) {
        while (!queue_.empty()) {
            Message m = std::move(queue_.front());
            queue_.pop_front();
            if (pred(m)) return m;
        }
        if (interrupted_) throw CtlError(kExInterrupted, "interrupted");
        if (lost_) throw CtlError(kExUnavailable, "connection to broker lost: " + *lost_);
        if (!timeout) {
            arrived_.wait(lock);
        } else if (arrived_.wait_until(lock, deadline) == std::cv_status::timeout &&
                   queue_.empty()) {
            return std::nullopt;
        }
    }
}

void Client::interrupt() {
    std::lock_guard lock(mutex_);
    interrupted_ = true;
    arrived_.notify_all();
}

void Client::disconnect() {
    try {
        client_->disconnect()->wait_for(timeout_);
    } catch (const mqtt::exception&) {
        // the broker went away first: nothing left to close
    }
}

}  // namespace fg::ctl
