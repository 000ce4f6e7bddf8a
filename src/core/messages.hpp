#pragma once
// The JSON the daemon publishes (docs/mqtt-api.md): CamEvent and Status.
// Field names and types are a contract with ground stations: change none.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "core/telemetry.hpp"
#include "core/time.hpp"

namespace fg {

struct CamEvent {
    std::string tower;
    std::string camera;
    int heading = 0;          ///< degrees x 10
    UnixMs timestamp = 0;     ///< equals the file's name
    std::string file;         ///< "<CAMERA>/<timestamp>.jxl", relative to [storage] root
    std::uint64_t bytes = 0;
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint64_t cycle = 0;
};

std::string to_json(const CamEvent& e);

struct Counters {
    std::uint64_t telemetry_lines = 0;
    std::uint64_t telemetry_rejected = 0;
    std::uint64_t frames_saved = 0;
    std::uint64_t frames_dropped = 0;
    std::uint64_t frames_failed = 0;
    std::uint64_t events_published = 0;
    std::uint64_t events_dropped = 0;
    std::uint64_t cycles_completed = 0;
    std::uint64_t cycles_aborted = 0;
    std::uint64_t serial_reopens = 0;
};

struct StatusReport {
    std::string tower;
    std::string version;
    std::string mode;  ///< "sweep" | "point" | "pause"
    std::optional<double> target_heading;
    std::optional<MotorTelemetry> telemetry;  ///< null until the first valid line
    bool serial_open = false;
    std::map<std::string, bool> cameras_online;
    std::map<std::string, std::size_t> queue_depths;
    std::size_t outbox_depth = 0;
    Counters counters;
    std::string last_error;  ///< empty: none
    double uptime_s = 0.0;
};

std::string to_json(const StatusReport& s);

/// The topic for a leaf ("CamEvent", "Status", ...): GGS/FWT/<tower>/<leaf>.
std::string topic_for(const std::string& tower, const std::string& leaf);

}  // namespace fg
