#include "tools/soak/soak_subscriber.hpp"

#include <mqtt/async_client.h>
#include <unistd.h>

#include <stdexcept>

namespace fg::soak {

namespace {

std::string topic_of(const std::string& tower, const std::string& leaf) {
    return "GGS/FWT/" + tower + "/" + leaf;
}

}  // namespace

SoakSubscriber::SoakSubscriber(std::string uri, std::string tower,
                               std::chrono::steady_clock::time_point epoch, std::string user,
                               std::string password)
    : uri_(std::move(uri)),
      tower_(std::move(tower)),
      user_(std::move(user)),
      password_(std::move(password)),
      epoch_(epoch) {}

SoakSubscriber::~SoakSubscriber() {
    disconnect();
}

void SoakSubscriber::disconnect() {
    if (!client_) return;
    try {
        if (client_->is_connected()) client_->disconnect()->wait_for(std::chrono::seconds(2));
    } catch (const mqtt::exception&) {
        // The broker is already gone: nothing to say goodbye to.
    }
    client_.reset();
}

void SoakSubscriber::connect() {
    disconnect();
    client_ = std::make_unique<mqtt::async_client>(uri_, "fg-soak-" + std::to_string(::getpid()), 0,
                                                   nullptr);
    // Threads: Paho's callback thread.
    client_->set_message_callback([this](mqtt::const_message_ptr m) {
        on_message(m->get_topic(), m->to_string(), m->is_retained());
    });
    mqtt::connect_options opts;
    opts.set_clean_session(true);
    opts.set_user_name(user_);
    opts.set_password(password_);
    // Longer than any broker freeze of the soak: the broker keeps this session through it.
    opts.set_keep_alive_interval(120);
    try {
        if (!client_->connect(opts)->wait_for(std::chrono::seconds(5)))
            throw std::runtime_error("no CONNACK within 5 s");
        for (const char* leaf : {"CamEvent", "Status"})
            if (!client_->subscribe(topic_of(tower_, leaf), 1)->wait_for(std::chrono::seconds(5)))
                throw std::runtime_error(std::string("no SUBACK for ") + leaf);
    } catch (const mqtt::exception& e) {
        throw std::runtime_error("soak subscriber: " + uri_ + ": " + e.what());
    } catch (const std::runtime_error& e) {
        throw std::runtime_error("soak subscriber: " + uri_ + ": " + e.what());
    }
}

bool SoakSubscriber::connected() const {
    return client_ && client_->is_connected();
}

void SoakSubscriber::on_message(const std::string& topic, const std::string& payload,
                                bool retained) {
    const bool event = topic == topic_of(tower_, "CamEvent");
    if (!event && retained) return;  // a Status from before: not news
    Observation o;
    o.kind = event ? Observation::Kind::Event : Observation::Kind::Status;
    o.t_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - epoch_).count();
    o.body = nlohmann::json::parse(payload, nullptr, false);
    std::lock_guard<std::mutex> lock(mutex_);
    if (o.body.is_discarded() || !o.body.is_object()) {
        ++malformed_;
        return;
    }
    queue_.push_back(std::move(o));
}

std::vector<Observation> SoakSubscriber::take() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<Observation> out;
    out.swap(queue_);
    return out;
}

std::size_t SoakSubscriber::malformed() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return malformed_;
}

void SoakSubscriber::publish(const std::string& leaf, const std::string& payload) {
    if (!connected()) throw std::runtime_error("soak subscriber: not connected");
    client_->publish(topic_of(tower_, leaf), payload.data(), payload.size(), 1, false)
        ->wait_for(std::chrono::seconds(5));
}

}  // namespace fg::soak
