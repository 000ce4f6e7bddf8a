#include "ctl_commands.hpp"

#include <unistd.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

#include "core/command_message.hpp"
#include "core/file_listing.hpp"
#include "core/messages.hpp"
#include "io/wall_clock.hpp"

namespace fg::ctl {
namespace {

// The row of the one command table that ctl_options checked the word against.
OperatorCommand to_command(const Options& o) {
    const CommandSpec* spec = find_command(o.command);
    if (!spec || !spec->over_mqtt) throw CtlError(kExUsage, "unknown command '" + o.command + "'");
    if (spec->arg == CommandArg::Span) {
        auto files = parse_files_words(std::vector<std::string_view>(o.args.begin(), o.args.end()));
        if (auto* bad = std::get_if<std::string>(&files)) throw CtlError(kExUsage, *bad);
        return std::get<op::Files>(files);
    }
    return spec->make(spec->takes_heading() ? parse_heading_arg(o.args.at(0)) : 0.0, {});
}

}  // namespace

// Unique enough across operators and runs: host, pid, time, a random part.
std::string fresh_command_id() {
    char host[64] = {};
    ::gethostname(host, sizeof host - 1);
    const UnixMs ms = unix_now_ms();
    std::random_device rd;
    return "ctl-" + std::string(host) + "-" + std::to_string(::getpid()) + "-" +
           std::to_string(ms) + "-" + std::to_string(rd() % 100000);
}

double parse_heading_arg(const std::string& text) {
    double v = 0.0;
    const char* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, v, std::chars_format::fixed);
    if (text.empty() || ec != std::errc() || ptr != end || !std::isfinite(v)) {
        throw CtlError(kExUsage, "point: '" + text +
                                     "' is not a number of degrees; allowed a decimal in "
                                     "[0, 360), e.g. point 123.4");
    }
    return v;
}

int run_command(const Options& o, Client& client) {
    const OperatorCommand command = to_command(o);
    const CommandId id{fresh_command_id()};
    // Subscribe first: the ack can come back before publish() returns.
    client.subscribe(topic_for(o.tower, "CommandAck"));
    // `ts` lets the tower refuse it as expired if the broker delivers it late; on
    // MQTT 5 the broker itself drops it after the same time.
    std::optional<std::chrono::seconds> expiry;
    if (o.command_max_age_s > 0) {
        expiry = std::chrono::seconds(static_cast<long>(std::ceil(o.command_max_age_s)));
    }
    client.publish(topic_for(o.tower, "Command"), command_json(command, id, unix_now_ms()), expiry);
    std::optional<CommandAck> ack;
    const auto matching = [&](const Message& m) {
        ack = parse_ack(m.payload);
        return ack && ack->id == id;
    };
    const auto timeout = ms_from_seconds(o.timeout_s);
    if (!client.next(matching, timeout)) {
        std::ostringstream why;
        why << "no CommandAck from tower " << o.tower << " within " << o.timeout_s
            << " s (is firegimbal running and connected to this broker?)";
        throw CtlError(kExTimeout, why.str());
    }
    if (!ack->ok)
        throw CtlError(kExRefused, o.command + " refused by tower " + o.tower + ": " + ack->error);
    if (ack->listing) {
        std::cout << listing_text(*ack->listing) << std::flush;
    } else {
        std::cout << o.command << ": ok" << std::endl;
    }
    return kExOk;
}

}  // namespace fg::ctl
