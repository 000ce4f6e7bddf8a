// firegimbalctl: the operator's CLI over the MQTT API (docs/mqtt-api.md).
//
//   firegimbalctl [--broker URI] [--tower NAME] point HDG | sweep | status | events
//
// This first version speaks the original control topics (ControlCode,
// TargetHDG); the JSON Command topic with acknowledgements comes with the
// complete MQTT API. Exit codes: 0 ok, 64 usage, 69 broker unreachable,
// 75 no answer in time.

#include <mqtt/async_client.h>

#include <boost/program_options.hpp>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "core/control_message.hpp"
#include "core/messages.hpp"

namespace po = boost::program_options;

namespace {

constexpr int kExUsage = 64;
constexpr int kExUnavailable = 69;
constexpr int kExTempFail = 75;

struct Args {
    std::string broker = "tcp://127.0.0.1:1883";
    std::string tower = "T01";
    std::string command;
    std::vector<std::string> rest;
    double timeout_s = 10.0;
};

Args parse(int argc, char** argv) {
    Args a;
    po::options_description d(
        "firegimbalctl: operate a firegimbal tower over MQTT\n\n"
        "Commands: point HDG | sweep | status | events\n\nOptions");
    d.add_options()("broker,b", po::value(&a.broker), "broker URI (tcp://host:port)")(
        "tower,t", po::value(&a.tower), "tower name (topic segment)")(
        "timeout", po::value(&a.timeout_s), "seconds to wait for an answer (status)")(
        "help,h", "print this help");
    po::options_description hidden;
    hidden.add_options()("command", po::value(&a.command))("rest", po::value(&a.rest));
    po::options_description all;
    all.add(d).add(hidden);
    po::positional_options_description pos;
    pos.add("command", 1).add("rest", -1);
    po::variables_map vm;
    po::store(po::command_line_parser(argc, argv).options(all).positional(pos).run(), vm);
    po::notify(vm);
    if (vm.count("help") || a.command.empty()) {
        std::cout << d;
        std::exit(a.command.empty() && !vm.count("help") ? kExUsage : 0);
    }
    return a;
}

std::string one_line_event(const std::string& payload) {
    const auto j = nlohmann::json::parse(payload, nullptr, false);
    if (j.is_discarded()) return "(not JSON) " + payload;
    return j.value("camera", "?") + " heading " +
           std::to_string(j.value("heading", 0) / 10.0).substr(0, 5) + " cycle " +
           std::to_string(j.value("cycle", 0)) + " " + j.value("file", "?") + " (" +
           std::to_string(j.value("bytes", 0)) + " bytes)";
}

int run(const Args& a, mqtt::async_client& client) {
    const auto topic = [&](const char* leaf) { return fg::topic_for(a.tower, leaf); };
    if (a.command == "point") {
        if (a.rest.size() != 1)
            throw std::invalid_argument("point takes one heading, e.g. point 123.4");
        const auto hdg = fg::parse_target_heading(a.rest[0]);
        if (const auto* e = std::get_if<fg::ControlError>(&hdg))
            throw std::invalid_argument(e->message);
        client.publish(topic("TargetHDG"), a.rest[0], 1, false)->wait();
        client.publish(topic("ControlCode"), "1", 1, false)->wait();
        return 0;
    }
    if (a.command == "sweep") {
        client.publish(topic("ControlCode"), "0", 1, false)->wait();
        return 0;
    }
    if (a.command == "status" || a.command == "events") {
        const bool events = a.command == "events";
        client.start_consuming();
        client.subscribe(topic(events ? "CamEvent" : "Status"), 1)->wait();
        while (true) {
            auto msg = client.try_consume_message_for(std::chrono::milliseconds(
                events ? 24L * 3600 * 1000 : static_cast<long>(a.timeout_s * 1000)));
            if (!msg) {
                if (events) continue;
                std::cerr << "firegimbalctl: no Status from tower " << a.tower << "\n";
                return kExTempFail;
            }
            if (!events) {
                std::cout << nlohmann::json::parse(msg->to_string()).dump(2) << "\n";
                return 0;
            }
            std::cout << one_line_event(msg->to_string()) << std::endl;
        }
    }
    throw std::invalid_argument("unknown command '" + a.command +
                                "': allowed point HDG, sweep, status, events");
}

}  // namespace

int main(int argc, char** argv) {
    Args a;
    try {
        a = parse(argc, argv);
    } catch (const po::error& e) {
        std::cerr << "firegimbalctl: " << e.what() << " (try --help)\n";
        return kExUsage;
    }
    try {
        mqtt::async_client client(a.broker, "", mqtt::create_options(MQTTVERSION_3_1_1));
        auto opts = mqtt::connect_options_builder().clean_session(true).finalize();
        try {
            client.connect(opts)->wait();
        } catch (const mqtt::exception& e) {
            std::cerr << "firegimbalctl: cannot reach broker " << a.broker << ": " << e.what()
                      << "\n";
            return kExUnavailable;
        }
        const int rc = run(a, client);
        client.disconnect()->wait();
        return rc;
    } catch (const std::invalid_argument& e) {
        std::cerr << "firegimbalctl: " << e.what() << "\n";
        return kExUsage;
    } catch (const std::exception& e) {
        std::cerr << "firegimbalctl: " << e.what() << "\n";
        return kExUnavailable;
    }
}
