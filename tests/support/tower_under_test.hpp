#pragma once
// Test support: the real `firegimbal` as the black-box tests run it, and what
// a ground station sees of it over MQTT.
//
//   TowerUnderTest tower(dir.path());
//   tower.config() = TowerConfig::simulated(tower.storage(), broker.uri());
//   tower.config().set("capture", "interval_s", 3600LL);
//   tower.start();                                      // writes the INI, spawns
//   ASSERT_TRUE(wait_online(probe, 15s)) << tower.log();
//   auto s = wait_status(probe, [](const Json& j) { return j.at("mode") == "point"; });
//   tower.stop();                                       // SIGTERM, expects exit 0
//
// TowerTest is the usual fixture: a mosquitto, a probe subscribed to the
// tower's topics, a temporary folder and the tower on the simulator.

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"
#include "tests/support/tower_config.hpp"

namespace fg::test {

using Json = nlohmann::json;
using JsonPred = std::function<bool(const Json&)>;

/// "GGS/FWT/T01/" + leaf: the test tower's topics.
std::string topic(const std::string& leaf);
/// Every saved image under a tower's storage root, as "<camera>/<ms>.jxl" (not the
/// panorama folder, not temp or hidden files).
std::set<std::string> saved_files(const std::filesystem::path& root);
/// How often `what` occurs in `text` (overlapping occurrences count).
std::size_t count_of(const std::string& text, const std::string& what);

class TowerUnderTest {
  public:
    /// How to start it: Launch().quiet().with({"--demo"}).
    struct Launch {
        bool sim = true;                      ///< --sim
        bool debug = true;                    ///< --log-level debug
        std::vector<std::string> args;        ///< more flags, after the others
        std::optional<Process::Stdio> stdio;  ///< stdin/stdout (Process::spawn_with_stdio)

        Launch& no_sim() {
            sim = false;
            return *this;
        }
        Launch& quiet() {
            debug = false;
            return *this;
        }
        Launch& with(std::vector<std::string> flags) {
            args = std::move(flags);
            return *this;
        }
        Launch& on(const Process::Stdio& s) {
            stdio = s;
            return *this;
        }
    };

    /// Files go into `dir` (which must outlive the tower).
    explicit TowerUnderTest(std::filesystem::path dir);
    TowerUnderTest(const TowerUnderTest&) = delete;
    TowerUnderTest& operator=(const TowerUnderTest&) = delete;

    TowerConfig& config() { return config_; }
    std::filesystem::path storage() const { return dir_ / "images"; }
    std::filesystem::path config_path() const { return dir_ / "firegimbal.ini"; }
    std::filesystem::path log_path() const { return dir_ / "firegimbal.log"; }
    std::string log() const;
    /// Waits until the log holds `text` at least `times` times.
    bool log_shows(const std::string& text, std::size_t times = 1,
                   std::chrono::milliseconds timeout = std::chrono::seconds(20)) const;

    /// Writes config() to config_path() and starts the daemon (replacing any
    /// earlier process of this tower).
    Process& start(const Launch& launch);
    Process& start() { return start(Launch()); }
    /// SIGTERM; expects exit 0 within 20 s (the log on failure).
    void stop();
    Process& process() { return process_; }

  private:
    std::filesystem::path dir_;
    TowerConfig config_;
    Process process_;
};

/// The payload as JSON; nullopt when it is not JSON.
std::optional<Json> json_of(const Received& r);
/// The first message so far or arriving within `timeout` on the tower's `leaf`
/// whose JSON payload satisfies pred (clear() the probe first for "from now on").
std::optional<Json> wait_json(MqttProbe& probe, const std::string& leaf, const JsonPred& pred,
                              std::chrono::milliseconds timeout);
std::optional<Json> wait_status(MqttProbe& probe, const JsonPred& pred,
                                std::chrono::milliseconds timeout = std::chrono::seconds(10));
std::optional<Json> wait_event(MqttProbe& probe, const JsonPred& pred,
                               std::chrono::milliseconds timeout = std::chrono::seconds(30));
/// Every CamEvent received so far, oldest first.
std::vector<Json> events(const MqttProbe& probe);
/// Pauses `tower` (Command pause) and waits for a Status of it that is paused with nothing
/// left to encode or send: its saved files are then final and every CamEvent and chunk
/// is with the broker. False on timeout.
bool pause_and_drain(MqttProbe& probe, const std::string& tower = "T01",
                     std::chrono::milliseconds timeout = std::chrono::seconds(60));
/// Waits for the retained Availability `online`.
bool wait_online(MqttProbe& probe, std::chrono::milliseconds timeout = std::chrono::seconds(20));
/// Sends `payload` on Command and returns the first CommandAck after it
/// (nullopt on timeout). Clears the probe first.
std::optional<Received> send_command(MqttProbe& probe, const std::string& payload,
                                     bool retain = false,
                                     std::chrono::milliseconds timeout = std::chrono::seconds(10));

class TowerTest : public ::testing::Test {
  protected:
    struct Options {
        Mosquitto::Options broker{};
        bool connect_probe = true;  ///< in SetUp, subscribed to the tower's topics
        std::string dir_prefix = "fg-e2e";
    };
    TowerTest() : TowerTest(Options{}) {}
    explicit TowerTest(const Options& options);

    /// Starts the broker, connects the probe, sets config() to TowerConfig::simulated.
    void SetUp() override;
    /// Connects probe_ and subscribes it to every topic of the tower.
    void connect_probe();
    /// The tower's state after everything handled so far: the next Status
    /// published (a test failure, and an empty object, when none comes).
    Json fresh_status();

    Options options_;
    TempDir dir_;
    Mosquitto broker_;
    MqttProbe probe_;
    TowerUnderTest tower_{dir_.path()};
};

}  // namespace fg::test
