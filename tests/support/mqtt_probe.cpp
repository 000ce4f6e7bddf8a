#include "tests/support/mqtt_probe.hpp"

#include <mqtt/async_client.h>
#include <unistd.h>

#include <atomic>
#include <stdexcept>

namespace fg::test {

namespace {

std::string unique_id() {
    static std::atomic<int> n{0};
    return "fg-probe-" + std::to_string(::getpid()) + "-" + std::to_string(++n);
}

void await(const mqtt::token_ptr& tok, std::chrono::milliseconds timeout, const std::string& what) {
    try {
        if (!tok->wait_for(timeout)) {
            throw std::runtime_error("MqttProbe: " + what + ": no answer within " +
                                     std::to_string(timeout.count()) + " ms");
        }
    } catch (const mqtt::exception& e) {
        throw std::runtime_error("MqttProbe: " + what + ": " + e.what());
    }
}

}  // namespace

MqttProbe::MqttProbe(std::string client_id)
    : client_id_(client_id.empty() ? unique_id() : std::move(client_id)) {}

MqttProbe::~MqttProbe() {
    disconnect();
}

void MqttProbe::connect(const std::string& uri, std::chrono::milliseconds timeout) {
    disconnect();
    client_ = std::make_unique<mqtt::async_client>(uri, client_id_, 0, nullptr);
    // Threads: a Paho thread; it only appends under the mutex and notifies.
    client_->set_message_callback([this](mqtt::const_message_ptr m) {
        on_message(Received{m->get_topic(), m->to_string(), m->is_retained()});
    });
    mqtt::connect_options opts;
    opts.set_clean_session(clean_session_);
    opts.set_keep_alive_interval(30);
    if (!user_.empty()) {
        opts.set_user_name(user_);
        opts.set_password(password_);
    }
    if (!ca_file_.empty()) {
        mqtt::ssl_options ssl;
        ssl.set_trust_store(ca_file_);
        ssl.set_enable_server_cert_auth(true);
        ssl.set_verify(true);
        if (!cert_file_.empty()) {
            ssl.set_key_store(cert_file_);
            ssl.set_private_key(key_file_);
        }
        opts.set_ssl(std::move(ssl));
    }
    await(client_->connect(opts), timeout, "connect to " + uri);
}

void MqttProbe::subscribe(const std::string& filter, int qos, std::chrono::milliseconds timeout) {
    if (!client_) throw std::logic_error("MqttProbe::subscribe before connect");
    await(client_->subscribe(filter, qos), timeout, "subscribe " + filter);
}

void MqttProbe::publish(const std::string& topic, const std::string& payload, int qos, bool retain,
                        std::chrono::milliseconds timeout) {
    if (!client_) throw std::logic_error("MqttProbe::publish before connect");
    await(client_->publish(topic, payload.data(), payload.size(), qos, retain), timeout,
          "publish " + topic);
}

void MqttProbe::disconnect() {
    if (!client_) return;
    try {
        if (client_->is_connected()) client_->disconnect()->wait_for(std::chrono::seconds(2));
    } catch (const mqtt::exception&) {
        // Broker already gone: nothing to disconnect from.
    }
    client_.reset();
}

void MqttProbe::on_message(Received r) {
    {
        std::lock_guard<std::mutex> lock(mutex_);
        messages_.push_back(std::move(r));
    }
    arrived_.notify_all();
}

std::optional<Received> MqttProbe::wait_for(const Pred& pred, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    std::size_t checked = 0;
    std::optional<Received> found;
    auto scan = [&] {
        for (; checked < messages_.size(); ++checked) {
            if (pred(messages_[checked])) {
                found = messages_[checked];
                return true;
            }
        }
        return false;
    };
    arrived_.wait_for(lock, timeout, scan);
    return found;
}

std::vector<Received> MqttProbe::messages() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return messages_;
}

void MqttProbe::clear() {
    std::lock_guard<std::mutex> lock(mutex_);
    messages_.clear();
}

MqttProbe::Pred MqttProbe::on_topic(std::string topic) {
    return [topic = std::move(topic)](const Received& r) { return r.topic == topic; };
}

MqttProbe::Pred MqttProbe::message_is(std::string topic, std::string payload) {
    return [topic = std::move(topic), payload = std::move(payload)](const Received& r) {
        return r.topic == topic && r.payload == payload;
    };
}

}  // namespace fg::test
