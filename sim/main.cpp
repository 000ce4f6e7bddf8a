// firegimbal-sim: the simulated motor controller as its own process (DESIGN.md 2.1).
//
// Opens a pty, prints the device path alone on the first stdout line, keeps a symlink at
// --link PATH, logs every command received on stderr and streams telemetry until SIGINT
// or SIGTERM (exit 0, symlink removed). Exit codes: 64 (EX_USAGE) for a bad flag, 71
// (EX_OSERR) when the pty or the link cannot be created. See docs/simulator.md.

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <sysexits.h>

#include <boost/asio/io_context.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/program_options.hpp>
#include <csignal>
#include <cstdio>
#include <exception>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>

#include "core/config.hpp"
#include "fg/version.hpp"
#include "sim/control_fifo.hpp"
#include "sim/sim_controller.hpp"

namespace po = boost::program_options;

namespace {

struct SimOptions {
    fg::Config::Sim physics;
    int stationary_is_moving = 1;
    double start_heading = 0.0;
    std::string link;
    std::string control;  ///< --control FIFO for fault injection
    std::string travel = "continuous";
    fg::TravelSettings travel_settings;
};

/// A flag's value outside its range: throws po::error naming the flag and what is allowed.
void check_range(const char* flag, double v, double lo, double hi, bool lo_open, bool hi_open) {
    const bool ok = (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
    if (ok) return;
    std::ostringstream msg;
    msg << "--" << flag << " = " << v << ": out of range, allowed " << (lo_open ? '(' : '[') << lo
        << ", " << hi << (hi_open ? ')' : ']');
    throw po::error(msg.str());
}

po::options_description describe(SimOptions& o) {
    po::options_description d("firegimbal-sim options");
    auto& p = o.physics;
    d.add_options()("help,h", "show this help and exit")("version", "print the version and exit")(
        "link", po::value(&o.link), "keep a symlink to the pty at PATH (replaced atomically)")(
        "telemetry-hz", po::value(&p.telemetry_hz)->default_value(p.telemetry_hz),
        "telemetry lines per second [1, 1000]")(
        "slew", po::value(&p.slew_deg_s)->default_value(p.slew_deg_s), "top speed, deg/s (0, 720]")(
        "accel", po::value(&p.accel_deg_s2)->default_value(p.accel_deg_s2),
        "acceleration, deg/s^2 (0, 10000]")("settle-ms",
                                            po::value(&p.settle_ms)->default_value(p.settle_ms),
                                            "ringing after each stop, ms [0, 10000]")(
        "step", po::value(&p.step_deg)->default_value(p.step_deg),
        "advance of a `p` command, deg (0, 360]")(
        "stationary-is-moving", po::value(&o.stationary_is_moving)->default_value(1),
        "is_moving value reported while not stepping, 0|1")(
        "start-heading", po::value(&o.start_heading)->default_value(0.0),
        "heading at start, deg [0, 360)")(
        "control", po::value(&o.control),
        "read fault-injection lines from a FIFO created at PATH (docs/simulator.md)")(
        "travel", po::value(&o.travel)->default_value(o.travel),
        "continuous | limited (a cable stop outside --limit-min..--limit-max)")(
        "limit-min", po::value(&o.travel_settings.limit_min_deg)->default_value(0.0),
        "limited travel: reachable arc starts here, deg [0, 360)")(
        "limit-max", po::value(&o.travel_settings.limit_max_deg)->default_value(0.0),
        "limited travel: reachable arc ends here (clockwise), deg [0, 360)");
    return d;
}

void validate(const SimOptions& o) {
    const auto& p = o.physics;
    check_range("telemetry-hz", p.telemetry_hz, 1, 1000, false, false);
    check_range("slew", p.slew_deg_s, 0, 720, true, false);
    check_range("accel", p.accel_deg_s2, 0, 10000, true, false);
    check_range("settle-ms", p.settle_ms, 0, 10000, false, false);
    check_range("step", p.step_deg, 0, 360, true, false);
    check_range("start-heading", o.start_heading, 0, 360, false, true);
    check_range("limit-min", o.travel_settings.limit_min_deg, 0, 360, false, true);
    check_range("limit-max", o.travel_settings.limit_max_deg, 0, 360, false, true);
    if (o.travel != "continuous" && o.travel != "limited") {
        throw po::error("--travel = " + o.travel + ": allowed continuous or limited");
    }
    if (o.stationary_is_moving != 0 && o.stationary_is_moving != 1) {
        throw po::error("--stationary-is-moving = " + std::to_string(o.stationary_is_moving) +
                        ": allowed 0 or 1");
    }
}

/// Parsed options, or the exit code when the program should end now (help, bad flag).
std::variant<SimOptions, int> parse(int argc, char** argv) {
    SimOptions o;
    const po::options_description desc = describe(o);
    try {
        po::variables_map vm;
        po::store(po::command_line_parser(argc, argv).options(desc).run(), vm);
        if (vm.count("help")) {
            std::cout << "usage: firegimbal-sim [options]\n" << desc;
            return 0;
        }
        if (vm.count("version")) {
            std::cout << "firegimbal-sim " << fg::kVersion << "\n";
            return 0;
        }
        po::notify(vm);
        validate(o);
        o.travel_settings.travel =
            o.travel == "limited" ? fg::Travel::Limited : fg::Travel::Continuous;
    } catch (const po::error& e) {
        std::cerr << "firegimbal-sim: " << e.what() << " (see --help)\n";
        return EX_USAGE;
    }
    return o;
}

int run(const SimOptions& o) {
    boost::asio::io_context io;
    fg::SimController sim(io, o.physics, o.stationary_is_moving, o.link, o.start_heading);
    sim.set_travel(o.travel_settings);
    sim.set_on_command([](const std::string& line) {
        // io_context thread.
        spdlog::info("command '{}'", line);
    });
    std::unique_ptr<fg::ControlFifo> control;
    if (!o.control.empty()) {
        control = std::make_unique<fg::ControlFifo>(io, o.control, [&sim](const std::string& line) {
            sim.control_logged(line);  // io_context thread.
        });
        control->start();
    }
    boost::asio::signal_set signals(io, SIGINT, SIGTERM);
    signals.async_wait([&](const boost::system::error_code& ec, int sig) {
        // io_context thread.
        if (ec) return;
        spdlog::info("signal {}: stopping", sig);
        sim.stop();
        if (control) control->stop();
        io.stop();
    });
    sim.start();
    std::cout << sim.device_path() << std::endl;  // the first line, flushed: scripts read it
    spdlog::info("simulated motor controller on {} ({:.0f} Hz telemetry)", sim.device_path(),
                 o.physics.telemetry_hz);
    io.run();
    return 0;  // ~SimController removes the symlink
}

}  // namespace

int main(int argc, char** argv) {
    spdlog::set_default_logger(spdlog::stderr_color_mt("firegimbal-sim"));
    const auto parsed = parse(argc, argv);
    if (const int* code = std::get_if<int>(&parsed)) return *code;
    try {
        return run(std::get<SimOptions>(parsed));
    } catch (const std::exception& e) {
        std::cerr << "firegimbal-sim: " << e.what() << "\n";
        return EX_OSERR;
    }
}
