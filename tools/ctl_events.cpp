#include "ctl_events.hpp"

#include <ctime>
#include <iostream>
#include <nlohmann/json.hpp>

#include "core/messages.hpp"

namespace fg::ctl {
namespace {

std::string utc(long long unix_ms) {
    const std::time_t s = static_cast<std::time_t>(unix_ms / 1000);
    std::tm tm{};
    gmtime_r(&s, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
    char ms[8];
    std::snprintf(ms, sizeof ms, ".%03lldZ", unix_ms % 1000);
    return std::string(buf) + ms;
}

std::string decidegrees(long long h) {
    return std::to_string(h / 10) + "." + std::to_string(h % 10);
}

}  // namespace

std::string format_event(const std::string& event_json) {
    const auto j = nlohmann::json::parse(event_json, nullptr, false);
    try {
        return utc(j.at("timestamp").get<long long>()) + " " + j.at("camera").get<std::string>() +
               " heading " + decidegrees(j.at("heading").get<long long>()) + " cycle " +
               std::to_string(j.value("cycle", 0LL)) + " " + j.at("file").get<std::string>() + " " +
               std::to_string(j.value("width", 0)) + "x" + std::to_string(j.value("height", 0)) +
               " " + std::to_string(j.value("bytes", 0LL)) + " B";
    } catch (const nlohmann::json::exception&) {
        return "(not a CamEvent) " + event_json;
    }
}

int run_events(const Options& o, Client& client) {
    const std::string topic = topic_for(o.tower, "CamEvent");
    client.subscribe(topic);
    long shown = 0;
    while (!o.count || shown < *o.count) {
        const auto m =
            client.next([&](const Message& msg) { return msg.topic == topic; }, std::nullopt);
        std::cout << (o.json ? m->payload : format_event(m->payload)) << std::endl;
        ++shown;
    }
    return kExOk;
}

}  // namespace fg::ctl
