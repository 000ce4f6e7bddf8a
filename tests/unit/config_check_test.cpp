// core/config_check: every cross-key rule reports its problem, all problems of
// a config are reported at once, each naming its section and key, and
// locate() names the line (or --set) the key came from.

#include "core/config_check.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/config_parser.hpp"

namespace fg {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

std::vector<std::string> located_problems(std::string_view text,
                                          const std::vector<std::string>& overrides = {},
                                          RunContext run = {}) {
    const LoadedConfig loaded = load_config(text, "tower.ini", overrides);
    std::vector<std::string> out;
    for (const auto& p : config_problems(loaded.config, run))
        out.push_back(locate(p, loaded.origins, loaded.source));
    return out;
}

std::vector<std::string> keys_of(const Config& c, RunContext run = {}) {
    std::vector<std::string> out;
    for (const auto& p : config_problems(c, run))
        out.push_back(p.section + "." + p.key);
    return out;
}

Config with_one_camera() {
    Config c;
    c.cameras.push_back(default_camera("RGB"));
    c.cameras[0].backend = CameraBackend::Sim;
    return c;
}

TEST(ConfigCheck, ADefaultConfigWithOneSimCameraHasNoProblem) {
    EXPECT_THAT(keys_of(with_one_camera()), IsEmpty());
}

TEST(ConfigCheck, NoCameraIsAProblemOnlyWithoutSim) {
    EXPECT_THAT(keys_of(Config{}), ElementsAre("."));
    EXPECT_THAT(keys_of(Config{}, RunContext{.sim = true}), IsEmpty());
    EXPECT_THAT(located_problems(""),
                ElementsAre("tower.ini: no [camera.NAME] section: configure 1 to 4 cameras, or "
                            "run with --sim"));
}

TEST(ConfigCheck, EveryProblemIsReportedAtOnceEachWithItsKeyAndLine) {
    const std::string text =
        "[motion]\n"                   // 1
        "stop_delay_ms = 2000\n"       // 2
        "stop_timeout_s = 1\n"         // 3
        "[capture]\n"                  // 4
        "control_code = 1\n"           // 5
        "[mqtt]\n"                     // 6
        "reconnect_min_s = 40\n"       // 7
        "key_file = /etc/tower.key\n"  // 8
        "[camera.RGB]\n"               // 9
        "backend = aravis\n"           // 10
        "[camera.NIR]\n"               // 11
        "backend = aravis\n"           // 12
        "device_id = nir-camera\n";    // 13
    const auto problems = located_problems(text);
    ASSERT_EQ(problems.size(), 6u) << ::testing::PrintToString(problems);
    EXPECT_THAT(problems[0], HasSubstr("tower.ini:10: [camera.RGB] backend = aravis requires "
                                       "device_id"));
    EXPECT_THAT(problems[1], HasSubstr("tower.ini:13: [camera.NIR] device_id = 'nir-camera' is "
                                       "not an IPv4 address"));
    EXPECT_THAT(problems[2], HasSubstr("tower.ini:3: [motion] stop_timeout_s = 1 s must be longer "
                                       "than stop_delay_ms = 2000 ms"));
    EXPECT_THAT(problems[3], HasSubstr("tower.ini:5: [capture] control_code = 1 (directed) "
                                       "requires target_heading"));
    EXPECT_THAT(problems[4], HasSubstr("tower.ini:7: [mqtt] reconnect_min_s = 40 must not exceed "
                                       "reconnect_max_s = 30"));
    EXPECT_THAT(problems[5], HasSubstr("tower.ini:8: [mqtt] key_file is set but cert_file is not"));
}

TEST(ConfigCheck, AProblemFromAnOverrideNamesTheOverride) {
    EXPECT_THAT(located_problems("[camera.RGB]\n", {"camera.RGB.backend=aravis"}),
                ElementsAre(HasSubstr("--set camera.RGB.backend=aravis: [camera.RGB] backend = "
                                      "aravis requires device_id")));
}

TEST(ConfigCheck, AKeyLeftAtItsDefaultIsLocatedByItsSection) {
    // stop_timeout_s is not in the file: the [motion] header is the nearest line.
    EXPECT_THAT(located_problems("[camera.RGB]\n[motion]\nstop_delay_ms = 60000\n", {},
                                 RunContext{.sim = true}),
                ElementsAre(HasSubstr("tower.ini:2: [motion] stop_timeout_s = 30 s must be "
                                      "longer than stop_delay_ms = 60000 ms")));
}

TEST(ConfigCheck, AnAravisCameraOpensByIpv4OrWithDiscovery) {
    Config c = with_one_camera();
    c.cameras[0].backend = CameraBackend::Aravis;
    c.cameras[0].device_id = "192.168.1.20";
    EXPECT_THAT(keys_of(c), IsEmpty());
    c.cameras[0].device_id = "Fake_1";
    EXPECT_THAT(keys_of(c), ElementsAre("camera.RGB.device_id"));
    c.cameras[0].discovery = true;
    EXPECT_THAT(keys_of(c), IsEmpty());
}

TEST(ConfigCheck, ACameraWithoutBackendIsAravisWithoutSimAndNeedsADeviceId) {
    Config c = with_one_camera();
    c.cameras[0].backend.reset();
    EXPECT_EQ(effective_backend(c.cameras[0], RunContext{.sim = true}), CameraBackend::Sim);
    EXPECT_EQ(effective_backend(c.cameras[0], RunContext{}), CameraBackend::Aravis);
    EXPECT_THAT(keys_of(c, RunContext{.sim = true}), IsEmpty());
    const auto problems = config_problems(c, RunContext{});
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_THAT(problems[0].message, HasSubstr("[camera.RGB] backend = aravis (the default "
                                               "without --sim) requires device_id"));
}

TEST(ConfigCheck, TheStopTimeoutMustOutlastTheStopDelayFloorOf100ms) {
    Config c = with_one_camera();
    c.motion.stop_delay_ms = 100;
    c.motion.stop_timeout_s = 0.1;
    EXPECT_THAT(keys_of(c), ElementsAre("motion.stop_timeout_s"));
    c.motion.stop_timeout_s = 0.101;
    EXPECT_THAT(keys_of(c), IsEmpty());
}

TEST(ConfigCheck, SweepRulesNameTheirKeys) {
    Config c = with_one_camera();
    c.sweep.plan = SweepKind::Headings;
    EXPECT_THAT(keys_of(c), ElementsAre("sweep.plan"));
    c.sweep.count = 4;
    c.sweep.step_deg = 0.0;
    EXPECT_THAT(keys_of(c), ElementsAre("sweep.step_deg"));
    c.sweep.step_deg = 90.0;
    c.motion.travel = Travel::Limited;
    c.motion.limit_min_deg = 10.0;
    c.motion.limit_max_deg = 350.0;
    c.capture.target_heading = 5.0;
    EXPECT_THAT(keys_of(c), ElementsAre("sweep.start_deg", "capture.target_heading"));
}

TEST(ConfigCheck, CameraNamesAreUniqueSegments) {
    Config c = with_one_camera();
    c.cameras.push_back(c.cameras[0]);
    c.cameras.push_back(c.cameras[0]);
    c.cameras[2].name = "bad name";
    EXPECT_THAT(keys_of(c), ElementsAre("camera.RGB.", "camera.bad name."));
}

TEST(ConfigCheck, DerivedDefaultsAreDecidedOnce) {
    Config c;
    c.tower.name = "T07";
    EXPECT_EQ(effective_client_id(c), "firegimbal-T07");
    c.mqtt.client_id = "mast-7";
    EXPECT_EQ(effective_client_id(c), "mast-7");
    c.storage.root = "/data/img";
    EXPECT_EQ(effective_outbox_dir(c), "/data/img/.outbox");
    c.mqtt.outbox_dir = "/var/spool/fg";
    EXPECT_EQ(effective_outbox_dir(c), "/var/spool/fg");
    EXPECT_EQ(default_camera("RGB").pixel_format, PixelFormat::RGB8);
    EXPECT_EQ(default_camera("NIR").pixel_format, PixelFormat::Mono8);
    EXPECT_EQ(load_config("[camera.RGB]\n", "x", {}).config.cameras.at(0).pixel_format,
              PixelFormat::RGB8);
}

}  // namespace
}  // namespace fg
