// firegimbalctl: the operator's CLI over the MQTT API (docs/firegimbalctl.md).
//
//   firegimbalctl [-c firegimbal.ini] [--broker URI] [--tower NAME] COMMAND
//
// The pieces: ctl_options (flags + the daemon's config file), ctl_client (the
// MQTT connection), ctl_commands (Command + CommandAck), ctl_status, ctl_events,
// ctl_panorama.
//
// Threads: main; Paho's (ctl_client); one thread that sigwait()s for SIGINT /
// SIGTERM and wakes main through Client::interrupt(). The signals are blocked
// before any other thread starts, so only that thread receives them.

#include <pthread.h>

#include <csignal>
#include <iostream>
#include <thread>

#include "core/time.hpp"
#include "ctl_client.hpp"
#include "ctl_commands.hpp"
#include "ctl_events.hpp"
#include "ctl_fetch.hpp"
#include "ctl_options.hpp"
#include "ctl_panorama.hpp"
#include "ctl_status.hpp"

namespace {

using namespace fg::ctl;

sigset_t block_stop_signals() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    return set;
}

int dispatch(const Options& o, Client& client) {
    if (o.command == "status") return run_status(o, client);
    if (o.command == "events") return run_events(o, client);
    if (o.command == "fetch") return run_fetch(o, client);
    if (o.command == "panorama") return run_panorama(o, client);
    return run_command(o, client);
}

int run(const Options& o, const sigset_t& stop_signals) {
    const auto timeout = fg::ms_from_seconds(o.timeout_s);
    Client client(o.connection, timeout);
    std::thread([&client, stop_signals] {
        int sig = 0;
        sigwait(&stop_signals, &sig);
        client.interrupt();
    }).detach();
    try {
        const int rc = dispatch(o, client);
        client.disconnect();
        return rc;
    } catch (const CtlError& e) {
        // Following events or watching status ends with Ctrl-C: that is success.
        const bool follow = o.command == "events" || (o.command == "status" && o.watch);
        if (e.code == kExInterrupted && follow) return kExOk;
        throw;
    }
}

}  // namespace

int main(int argc, char** argv) {
    const sigset_t stop_signals = block_stop_signals();
    try {
        const auto options = parse_options(argc, argv);
        if (!options) return kExOk;  // --help
        return run(*options, stop_signals);
    } catch (const CtlError& e) {
        std::cerr << "firegimbalctl: " << e.what() << "\n";
        return e.code;
    } catch (const std::exception& e) {
        std::cerr << "firegimbalctl: " << e.what() << "\n";
        return kExUnavailable;
    }
}
