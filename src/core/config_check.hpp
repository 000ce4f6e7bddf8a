#pragma once
// Every rule that spans keys, in one place (STYLE.md 16): both `--check-config`
// and start-up run it (through app/startup_check), so the one refuses exactly
// what the other would. Range and syntax rules of single keys live in the key
// table (core/config_keys.cpp); this file holds what no single key can decide.
//
// Pure: returns every problem instead of throwing on the first, each naming its
// section and key; locate() adds the file and line (or --set) it came from.

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/config.hpp"

namespace fg {

/// Where each key ("capture.control_code") and each section ("camera.RGB") was
/// set: "config.ini:12" or "--set camera.RGB.backend=aravis". Defaults have none.
using ConfigOrigins = std::map<std::string, std::string>;

struct ConfigProblem {
    std::string section;  ///< "camera.RGB", "motion"
    std::string key;      ///< "device_id"; empty when the section as a whole is wrong
    std::string message;  ///< "[camera.RGB] backend = aravis requires device_id (...)"
};

/// What the run supplies besides the file: --sim brings cameras and a serial port.
struct RunContext {
    bool sim = false;
};

/// Every cross-key problem of `c` for a run in `run`, in key-table order; empty when fine.
std::vector<ConfigProblem> config_problems(const Config& c, const RunContext& run);

/// "config.ini:12: <message>": the origin of the problem's key, else of its section,
/// else `fallback` (the file name) when nothing in the file or --set caused it.
std::string locate(const ConfigProblem& p, const ConfigOrigins& origins, std::string_view fallback);

/// The backend a camera runs with: its `backend`, or when unset sim under --sim
/// and aravis otherwise.
CameraBackend effective_backend(const CameraConfig& cam, const RunContext& run);

/// [mqtt] client_id, or "firegimbal-<tower name>" when it is empty.
std::string effective_client_id(const Config& c);

/// [mqtt] outbox_dir, or "<storage root>/.outbox" when it is empty.
std::string effective_outbox_dir(const Config& c);

/// A [camera.NAME] section's camera with the defaults that depend on its name:
/// the colour camera is the one tower crews call RGB (RGB8), every other is Mono8.
CameraConfig default_camera(std::string name);

}  // namespace fg
