// core/config_reload: what a SIGHUP's new file changes live, and what needs a restart.

#include "core/config_reload.hpp"

#include <gtest/gtest.h>

#include "core/config_keys.hpp"
#include "core/config_parser.hpp"

namespace fg {
namespace {

using Strings = std::vector<std::string>;

Config cfg(const std::string& text) {
    return parse_config(text, "t.ini", {});
}

TEST(ConfigReload, EveryConfigKeyIsClassifiedLiveOrRestart) {
    for (const auto& k : config::global_keys()) {
        const std::string id = k.section + "." + k.key;
        EXPECT_TRUE(reload_kind(id).has_value())
            << id << " is not in core/config_reload.cpp's table: decide whether SIGHUP applies it";
    }
}

TEST(ConfigReload, AnUnchangedFileChangesNothing) {
    const std::string text = "[capture]\ninterval_s = 5\n[sweep]\ncount = 4\n";
    EXPECT_FALSE(plan_reload(cfg(text), cfg(text)).changed());
}

TEST(ConfigReload, IntervalsSweepHealthJxlClockMetricsAndLogLevelChangeLive) {
    const Config a = cfg("");
    const Config b =
        cfg("[capture]\ninterval_s = 2\n[sweep]\nplan = headings\nheadings = 10, 20\n"
            "[health]\ntemp_max_c = 70\n[jxl]\neffort = 3\n[clock]\nunsynced = flag\n"
            "[metrics]\ntextfile = /tmp/x.prom\n[log]\nlevel = debug\n");
    const ReloadPlan p = plan_reload(a, b);
    EXPECT_EQ(p.live,
              (Strings{"capture.interval_s", "jxl.effort", "sweep.plan", "sweep.headings",
                       "health.temp_max_c", "clock.unsynced", "metrics.textfile", "log.level"}));
    EXPECT_TRUE(p.restart_needed.empty());
}

TEST(ConfigReload, SerialCamerasBrokerTowerAndStorageNeedARestart) {
    const Config a = cfg("[camera.RGB]\nbackend = sim\n");
    const Config b =
        cfg("[tower]\nname = T02\n[serial]\ndevice = /dev/ttyUSB1\nbaud = 9600\n"
            "[storage]\nroot = /srv/img\n[mqtt]\nuri = tcp://10.0.0.1:1883\n"
            "[camera.RGB]\nbackend = sim\nwidth = 640\n[camera.NIR]\nbackend = sim\n");
    const ReloadPlan p = plan_reload(a, b);
    EXPECT_TRUE(p.live.empty());
    EXPECT_EQ(p.restart_needed,
              (Strings{"tower.name", "serial.device", "serial.baud", "storage.root", "mqtt.uri",
                       "mqtt.client_id", "camera.RGB", "camera.NIR"}));
}

TEST(ConfigReload, TheMergedConfigKeepsTheRunningRestartKeysAndTakesTheLiveOnes) {
    const Config a = cfg("[serial]\ndevice = /dev/ttyACM0\n[capture]\ninterval_s = 10\n");
    const Config b =
        cfg("[serial]\ndevice = /dev/ttyUSB9\n[capture]\ninterval_s = 1\n"
            "[camera.ACR]\nbackend = sim\n");
    const Config m = merge_live(a, b);
    EXPECT_EQ(m.serial.device, "/dev/ttyACM0");
    EXPECT_TRUE(m.cameras.empty());
    EXPECT_EQ(m.capture.interval_s, 1.0);
    // Reloading the running file again afterwards: still restart-needed against what runs.
    EXPECT_EQ(plan_reload(m, b).restart_needed, (Strings{"serial.device", "camera.ACR"}));
    // And going back to the running values clears it.
    EXPECT_TRUE(plan_reload(m, a).restart_needed.empty());
}

}  // namespace
}  // namespace fg
