#include "tests/support/fake_mqtt_link.hpp"

#include <boost/asio/post.hpp>
#include <memory>
#include <stdexcept>
#include <utility>

namespace fg::test {

FakeMqttLink::FakeMqttLink(boost::asio::io_context& io, MqttSettings settings, Handlers handlers)
    : io_(io), settings_(std::move(settings)), handlers_(std::move(handlers)) {}

std::string FakeMqttLink::current_uri() const {
    return settings_.uris.empty() ? std::string() : settings_.uris.front();
}

std::uint64_t FakeMqttLink::publish(const std::string& topic, const std::string& payload, int qos,
                                    bool retain) {
    const std::uint64_t id = next_id_++;
    published_.push_back({id, topic, payload, qos, retain});
    if (!connected_) fail(id, "not connected");
    return id;
}

void FakeMqttLink::stop(std::chrono::milliseconds) {
    stopped_ = true;
    connected_ = false;
}

void FakeMqttLink::connect() {
    connected_ = true;
    boost::asio::post(io_, [this] { handlers_.on_connected(); });
}

void FakeMqttLink::drop(const std::string& reason) {
    connected_ = false;
    boost::asio::post(io_, [this, reason] { handlers_.on_disconnected(reason); });
}

void FakeMqttLink::refuse_connect(const std::string& reason) {
    boost::asio::post(io_, [this, reason] { handlers_.on_connect_failed(current_uri(), reason); });
}

void FakeMqttLink::ack(std::uint64_t id) {
    boost::asio::post(io_, [this, id] { handlers_.on_delivered(id); });
}

void FakeMqttLink::fail(std::uint64_t id, const std::string& reason) {
    boost::asio::post(io_, [this, id, reason] { handlers_.on_failed(id, reason); });
}

void FakeMqttLink::deliver(const std::string& topic, const std::string& payload, bool retained) {
    boost::asio::post(
        io_, [this, topic, payload, retained] { handlers_.on_message(topic, payload, retained); });
}

std::vector<FakeMqttLink::Published> FakeMqttLink::published_on(const std::string& topic) const {
    std::vector<Published> v;
    for (const auto& p : published_)
        if (p.topic == topic) v.push_back(p);
    return v;
}

MqttLinkFactory FakeMqttLinks::factory(boost::asio::io_context& io) {
    return [this, &io](MqttSettings settings, MqttLink::Handlers handlers) {
        auto link = std::make_unique<FakeMqttLink>(io, std::move(settings), std::move(handlers));
        links_.push_back(link.get());
        return std::unique_ptr<MqttLink>(std::move(link));
    };
}

FakeMqttLink& FakeMqttLinks::last() {
    if (links_.empty()) throw std::logic_error("FakeMqttLinks: no link was made");
    return *links_.back();
}

}  // namespace fg::test
