#include "ctl_status.hpp"

#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/messages.hpp"
#include "core/time.hpp"

namespace fg::ctl {
namespace {

using Json = nlohmann::ordered_json;

// "RGB online, NIR offline" / "RGB 0, NIR 2" from an object of values.
std::string list(const Json& obj, const std::function<std::string(const Json&)>& show) {
    if (!obj.is_object() || obj.empty()) return "none";
    std::string s;
    for (const auto& [k, v] : obj.items())
        s += (s.empty() ? "" : ", ") + k + " " + show(v);
    return s;
}

std::string text(const Json& v) {
    if (v.is_null()) return "-";
    if (v.is_string()) return v.get<std::string>();
    return v.dump();
}

std::string field(const Json& j, const char* key) {
    return j.contains(key) ? text(j.at(key)) : "-";
}

void telemetry_lines(std::ostringstream& out, const Json& t) {
    if (!t.is_object()) {
        out << "telemetry: none yet\n";
        return;
    }
    out << "heading:   " << field(t, "hdg") << " deg, moving " << field(t, "is_moving")
        << ", control_status " << field(t, "control_status") << ", deviation_warn "
        << field(t, "deviation_warn") << "\n"
        << "climate:   " << field(t, "temp") << " C, humidity " << field(t, "humid") << " %, fan "
        << field(t, "fan_pwm") << "\n";
}

}  // namespace

std::string format_status(const std::string& status_json, const std::string& availability) {
    const Json j = Json::parse(status_json, nullptr, false);
    if (!j.is_object()) return "(Status is not a JSON object) " + status_json + "\n";
    std::ostringstream out;
    out << "tower " << field(j, "tower") << " (firegimbal " << field(j, "version") << ")"
        << (availability.empty() ? "" : ", " + availability) << ", up " << field(j, "uptime_s")
        << " s\n";
    out << "mode:      " << field(j, "mode");
    if (j.contains("target_heading") && !j.at("target_heading").is_null()) {
        out << ", target " << text(j.at("target_heading")) << " deg";
    }
    out << "\n";
    if (j.contains("telemetry")) telemetry_lines(out, j.at("telemetry"));
    out << "serial:    " << (j.value("serial_open", false) ? "open" : "closed") << "\n";
    out << "cameras:   " << list(j.value("cameras_online", Json::object()), [](const Json& v) {
        return std::string(v == true ? "online" : "offline");
    }) << "\n";
    out << "queues:    " << list(j.value("queue_depths", Json::object()), text) << "; outbox "
        << field(j, "outbox_depth") << "\n";
    out << "counters:  " << list(j.value("counters", Json::object()), text) << "\n";
    out << "last error: " << field(j, "last_error") << "\n";
    return out.str();
}

int run_status(const Options& o, Client& client) {
    const std::string availability_topic = topic_for(o.tower, "Availability");
    const std::string status_topic = topic_for(o.tower, "Status");
    // Availability first: its retained copy then arrives before Status's.
    client.subscribe(availability_topic);
    client.subscribe(status_topic);
    std::string availability;
    const auto timeout = ms_from_seconds(o.timeout_s);
    long shown = 0;
    while (true) {
        const auto m = client.next(
            [&](const Message& msg) {
                if (msg.topic == availability_topic) availability = msg.payload;
                return msg.topic == status_topic;
            },
            shown == 0 || !o.watch ? std::optional(timeout) : std::nullopt);
        if (!m) {
            std::ostringstream why;
            why << "no Status from tower " << o.tower << " within " << o.timeout_s
                << " s (has firegimbal ever connected to this broker?)";
            throw CtlError(kExTimeout, why.str());
        }
        if (o.json) {
            std::cout << m->payload << std::endl;
        } else {
            std::cout << (shown > 0 ? "\n" : "") << format_status(m->payload, availability)
                      << std::flush;
        }
        ++shown;
        if (!o.watch || (o.count && shown >= *o.count)) return kExOk;
    }
}

}  // namespace fg::ctl
