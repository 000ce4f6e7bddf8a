// config.ini + --set parsing: every key's range, every error's wording and
// location, precedence, camera sections, URI lists, line endings and comments.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "core/config_keys.hpp"
#include "core/config_parser.hpp"
#include "core/config_values.hpp"

namespace fg {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// The message of the ConfigError that parsing throws, or "<no error>".
std::string error_of(std::string_view text, const std::vector<std::string>& overrides = {}) {
    try {
        parse_config(text, "config.ini", overrides);
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "<no error>";
}

Config parse(std::string_view text, const std::vector<std::string>& overrides = {}) {
    return parse_config(text, "config.ini", overrides);
}

std::string read_source_file(const std::string& rel) {
    std::ifstream in(std::string(FG_SOURCE_DIR) + "/" + rel, std::ios::binary);
    EXPECT_TRUE(in) << "cannot open " << rel;
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

TEST(Config, EmptyTextGivesDefaultsAndDerivedClientId) {
    Config c = parse("");
    EXPECT_EQ(c.tower.name, "T01");
    EXPECT_EQ(c.serial.baud, 115200u);
    EXPECT_EQ(c.capture.settle_frames, 3);
    EXPECT_EQ(c.capture.trigger_spacing_ms, 400);
    EXPECT_EQ(c.storage.queue_depth, 100);
    EXPECT_FALSE(c.capture.target_heading.has_value());
    EXPECT_EQ(c.mqtt.uris, std::vector<std::string>{"tcp://127.0.0.1:1883"});
    EXPECT_EQ(c.mqtt.client_id, "firegimbal-T01");
    EXPECT_TRUE(c.cameras.empty());
}

TEST(Config, ReadsValuesOfEveryKind) {
    Config c = parse(
        "[tower]\nname = T-07_b\n"
        "[serial]\ndevice = /dev/ttyUSB3\nbaud = 57600\nreopen_max_s = 2.5\n"
        "[capture]\ninterval_s = 0\nsettle_frames = 0\ntrigger_spacing_ms = 0\n"
        "control_code = 1\ntarget_heading = 359.9\n"
        "[jxl]\ndistance = 1.5\neffort = 3\n"
        "[mqtt]\nclient_id = tower7\nusername = ops\n");
    EXPECT_EQ(c.tower.name, "T-07_b");
    EXPECT_EQ(c.serial.device, "/dev/ttyUSB3");
    EXPECT_EQ(c.serial.baud, 57600u);
    EXPECT_DOUBLE_EQ(c.serial.reopen_max_s, 2.5);
    EXPECT_DOUBLE_EQ(c.capture.interval_s, 0.0);
    EXPECT_EQ(c.capture.settle_frames, 0);
    EXPECT_EQ(c.capture.trigger_spacing_ms, 0);
    EXPECT_EQ(c.capture.control_code, 1);
    ASSERT_TRUE(c.capture.target_heading.has_value());
    EXPECT_DOUBLE_EQ(*c.capture.target_heading, 359.9);
    EXPECT_DOUBLE_EQ(c.jxl.distance, 1.5);
    EXPECT_EQ(c.jxl.effort, 3);
    EXPECT_EQ(c.mqtt.client_id, "tower7");
    EXPECT_EQ(c.mqtt.username, "ops");
}

TEST(Config, ErrorMessageHasTheDocumentedForm) {
    std::string text = "[capture]\n";
    for (int i = 2; i < 12; ++i)
        text += "; filler\n";
    text += "settle_frames = -1\n";
    EXPECT_EQ(error_of(text),
              "config.ini:12: [capture] settle_frames = '-1': must be an integer in [0, 100]");
}

// A value outside each key's documented range (config.hpp); free-text keys have none.
struct BadValue {
    std::string section, key, value;
};
const std::vector<BadValue> kBadValues = {
    {"tower", "name", "T/01"},
    {"serial", "device", ""},
    {"serial", "baud", "1000"},
    {"serial", "reopen_max_s", "0.05"},
    {"motion", "stationary_is_moving", "2"},
    {"motion", "heading_tolerance_deg", "10.5"},
    {"motion", "arrival_tolerance_deg", "0"},
    {"motion", "stable_samples", "0"},
    {"motion", "stop_delay_ms", "99"},
    {"motion", "stop_timeout_s", "0.4"},
    {"motion", "reuse_rest", "yes"},
    {"motion", "rest_line_max_age_ms", "1001"},
    {"capture", "interval_s", "86401"},
    {"capture", "settle_frames", "101"},
    {"capture", "trigger_spacing_ms", "-1"},
    {"capture", "backlog_wait_s", "3601"},
    {"capture", "control_code", "2"},
    {"capture", "target_heading", "360"},
    {"storage", "root", ""},
    {"storage", "queue_depth", "0"},
    {"jxl", "distance", "25.1"},
    {"jxl", "effort", "10"},
    {"jxl", "workers", "65"},
    {"jxl", "encoder", "turbo"},
    {"mqtt", "uri", "http://broker:1883"},
    {"mqtt", "keepalive_s", "4"},
    {"mqtt", "reconnect_max_s", "0.5"},
    {"mqtt", "status_interval_s", "86401"},
    {"mqtt", "outbox_max", "1000001"},
    {"sim", "slew_deg_s", "0"},
    {"sim", "accel_deg_s2", "10001"},
    {"sim", "settle_ms", "10001"},
    {"sim", "step_deg", "0"},
    {"sim", "telemetry_hz", "0.5"},
    {"sim", "smoke_bearing_deg", "360"},
    {"sim", "fov_deg", "1"},
    {"sim", "frame_cache_mb", "-1"},
    {"sim", "start_heading_deg", "360"},
    {"camera.ACR", "backend", "gige"},
    {"camera.ACR", "pixel_format", "Mono16"},
    {"camera.ACR", "rotate", "cw90"},
    {"camera.ACR", "width", "15"},
    {"camera.ACR", "height", "8193"},
    {"camera.ACR", "offset_x", "8193"},
    {"camera.ACR", "offset_y", "8193"},
    {"camera.ACR", "exposure_us", "0"},
    {"camera.ACR", "exposure_auto", "sometimes"},
    {"camera.ACR", "gain", "1001"},
    {"camera.ACR", "gain_auto", "on"},
    {"camera.ACR", "packet_size", "575"},
    {"camera.ACR", "stream_buffers", "1"},
    {"camera.ACR", "frame_timeout_ms", "19"},
    {"camera.ACR", "frame_retries", "11"},
    {"camera.ACR", "discovery", "yes"},
    {"camera.ACR", "reopen_max_s", "0"},
    {"mqtt", "outbox_max_bytes", "1023"},
    {"mqtt", "version", "4"},
    {"mqtt", "reconnect_min_s", "0.05"},
    {"mqtt", "verify_hostname", "yes"},
    {"mqtt", "command_max_age_s", "-1"},
    {"mqtt", "command_max_age_s", "86401"},
    {"clock", "earliest", "2026-13-01"},
    {"clock", "earliest", "1969-12-31"},
    {"clock", "unsynced", "maybe"},
    {"clock", "require_sync", "yes"},
    {"log", "level", "verbose"},
    {"motion", "travel", "sideways"},
    {"motion", "limit_min_deg", "360"},
    {"motion", "limit_max_deg", "-1"},
    {"sweep", "plan", "random"},
    {"sweep", "headings", "10:x"},
    {"sweep", "start_deg", "360"},
    {"sweep", "step_deg", "361"},
    {"sweep", "count", "3601"},
    {"sweep", "dwell_s", "-1"},
    {"sweep", "captures", "0"},
    {"sweep", "resume_after_s", "604801"},
    {"homing", "wait_s", "3601"},
    {"health", "telemetry_stale_s", "0.05"},
    {"health", "xerr_max", "-1"},
    {"health", "clear_samples", "0"},
    {"health", "rehome_on_recovery", "maybe"},
    {"health", "temp_max_c", "151"},
    {"health", "humid_max_pct", "101"},
    {"health", "fan_max_pwm", "-1"},
    {"capture", "realtime_priority", "100"},
    {"storage", "max_total_mb", "-1"},
    {"storage", "min_free_mb", "100000001"},
    {"storage", "max_age_days", "36501"},
    {"delivery", "mode", "thumbnails"},
    {"delivery", "chunk_kb", "0"},
    {"delivery", "max_kbps", "10000001"},
    {"delivery", "preview_px", "31"},
    {"delivery", "preview_distance", "0"},
    {"delivery", "preview_qos", "2"},
    {"delivery", "panorama", "maybe"},
    {"delivery", "panorama_height", "31"},
    {"delivery", "panorama_keep", "0"},
};
const std::set<std::string> kFreeText = {"mqtt.client_id",
                                         "mqtt.username",
                                         "mqtt.password_file",
                                         "mqtt.ca_file",
                                         "camera.NAME.device_id",
                                         "mqtt.outbox_dir",
                                         "mqtt.cert_file",
                                         "mqtt.key_file",
                                         "metrics.textfile",
                                         "sim.control_fifo",
                                         "sim.link"};

TEST(Config, EveryKeyHasARangeCaseOrIsFreeText) {
    std::set<std::string> covered = kFreeText;
    for (const auto& b : kBadValues)
        covered.insert((b.section == "camera.ACR" ? "camera.NAME" : b.section) + "." + b.key);
    for (const auto& k : config::global_keys())
        EXPECT_TRUE(covered.count(k.section + "." + k.key)) << k.key;
    for (const auto& k : config::camera_keys())
        EXPECT_TRUE(covered.count("camera.NAME." + k.key)) << k.key;
}

TEST(Config, EveryRangeViolationNamesSectionKeyValueAndLine) {
    for (const auto& b : kBadValues) {
        std::string text = "; comment\n[" + b.section + "]\n" + b.key + " = " + b.value + "\n";
        std::string msg = error_of(text);
        EXPECT_THAT(
            msg, HasSubstr("config.ini:3: [" + b.section + "] " + b.key + " = '" + b.value + "': "))
            << b.key;
        EXPECT_THAT(msg, HasSubstr("must")) << b.key;
    }
}

TEST(Config, RangeBoundsAreInclusiveOrExclusiveAsDocumented) {
    EXPECT_EQ(parse("[capture]\nsettle_frames = 100\n").capture.settle_frames, 100);
    EXPECT_EQ(parse("[motion]\nstop_delay_ms = 100\n").motion.stop_delay_ms, 100);
    EXPECT_DOUBLE_EQ(parse("[sim]\nslew_deg_s = 720\n").sim.slew_deg_s, 720.0);
    EXPECT_DOUBLE_EQ(parse("[sim]\nsmoke_bearing_deg = 0\n").sim.smoke_bearing_deg, 0.0);
    EXPECT_EQ(parse("[serial]\nbaud = 1200\n").serial.baud, 1200u);
    EXPECT_EQ(parse("[serial]\nbaud = 921600\n").serial.baud, 921600u);
    EXPECT_THAT(error_of("[sim]\nslew_deg_s = 0\n"), HasSubstr("must be a number in (0, 720]"));
    EXPECT_THAT(error_of("[capture]\ntarget_heading = 360\n"), HasSubstr("[0, 360)"));
    EXPECT_THAT(error_of("[serial]\nbaud = 1000\n"), HasSubstr("one of 1200, 2400"));
}

TEST(Config, NumbersMustParseWhole) {
    for (std::string v : {"3.0", "1e2", "12abc", "0x10", "+3", "", "3 4"}) {
        EXPECT_THAT(
            error_of("[capture]\nsettle_frames = " + v + "\n"),
            HasSubstr("config.ini:2: [capture] settle_frames = '" + v + "': must be an integer"))
            << v;
    }
    for (std::string v : {"nan", "inf", "-inf", "1.5x", "1,5"}) {
        EXPECT_THAT(error_of("[jxl]\ndistance = " + v + "\n"),
                    HasSubstr("[jxl] distance = '" + v + "': must be a number in [0, 25]"))
            << v;
    }
    EXPECT_DOUBLE_EQ(parse("[jxl]\ndistance = 1e1\n").jxl.distance, 10.0);
}

TEST(Config, UnknownSectionSuggestsTheClosest) {
    std::string msg = error_of("[tower]\nname = T01\n[captur]\nsettle_frames = 2\n");
    EXPECT_THAT(msg, HasSubstr("config.ini:3: unknown section [captur] (did you mean [capture]?)"));
    EXPECT_THAT(error_of("[bogus]\n"),
                AllOf(HasSubstr("config.ini:1: unknown section [bogus];"),
                      Not(HasSubstr("did you mean")), HasSubstr("camera.NAME")));
}

TEST(Config, UnknownKeySuggestsTheClosestOrTheRightSection) {
    EXPECT_THAT(
        error_of("[capture]\nsetle_frames = 2\n"),
        HasSubstr("config.ini:2: [capture] setle_frames = '2': unknown key in [capture] (did you "
                  "mean 'settle_frames'?)"));
    EXPECT_THAT(error_of("[motion]\nsettle_frames = 2\n"),
                HasSubstr("config.ini:2: [motion] settle_frames = '2': unknown key in [motion] (it "
                          "belongs in [capture])"));
    EXPECT_THAT(error_of("[capture]\nwidth = 640\n"), HasSubstr("(it belongs in [camera.NAME])"));
    EXPECT_THAT(error_of("[camera.RGB]\nbakend = sim\n"), HasSubstr("did you mean 'backend'?"));
    std::string far = error_of("[jxl]\nquality = 90\n");
    EXPECT_THAT(far,
                HasSubstr("config.ini:2: [jxl] quality = '90': unknown key in [jxl]; its keys are "
                          "distance, effort, workers, encoder"));
}

TEST(Config, DuplicateKeyAndSectionAreErrorsNamingBothLines) {
    EXPECT_THAT(
        error_of("[capture]\nsettle_frames = 2\ninterval_s = 5\nsettle_frames = 4\n"),
        HasSubstr("config.ini:4: [capture] settle_frames = '4': duplicate key (first set on "
                  "line 2)"));
    EXPECT_THAT(error_of("[jxl]\neffort = 2\n[mqtt]\n[jxl]\n"),
                HasSubstr("config.ini:4: duplicate section [jxl] (first on line 1)"));
}

TEST(Config, MalformedLinesAreNamed) {
    EXPECT_EQ(
        error_of("[capture]\nsettle_frames = 2\nthis is not ini\n"),
        "config.ini:3: malformed line 'this is not ini': expected 'key = value', '[section]' or "
        "a comment");
    EXPECT_THAT(
        error_of("; ok\n[capture\n"),
        HasSubstr("config.ini:2: malformed line '[capture': a section header needs a closing ']'"));
    EXPECT_THAT(error_of("[capture]\n= 3\n"), HasSubstr("config.ini:2: missing key name"));
    EXPECT_THAT(error_of("name = T01\n"), HasSubstr("config.ini:1: name is outside any section"));
    EXPECT_THAT(error_of("[tower]\nname = " + std::string(300, 'x') + "\n"),
                HasSubstr("config.ini:2: line is longer than"));
}

TEST(Config, TheFirstErrorWinsEvenWhenALaterLineIsMalformed) {
    EXPECT_THAT(error_of("[capture]\nsettle_frames = -1\ngarbage\n"), HasSubstr("config.ini:2:"));
    EXPECT_THAT(error_of("[capture]\ngarbage\nsettle_frames = -1\n"),
                HasSubstr("config.ini:2: malformed"));
}

TEST(Config, MalformedOverridesNameTheOverrideAndTheExpectedForm) {
    for (std::string o :
         {"capture.settle_frames", "settle_frames=3", ".settle_frames=3", "capture.=3", "=3"}) {
        EXPECT_THAT(
            error_of("", {o}),
            HasSubstr("--set " + o + ": expected SECTION.KEY=VALUE, e.g. capture.settle_frames=3"))
            << o;
    }
    EXPECT_EQ(error_of("", {"capture.settle_frames=abc"}),
              "--set capture.settle_frames=abc: must be an integer in [0, 100]");
    EXPECT_THAT(
        error_of("", {"captur.settle_frames=3"}),
        HasSubstr(
            "--set captur.settle_frames=3: unknown section [captur] (did you mean [capture]?)"));
    EXPECT_THAT(error_of("", {"capture.setle_frames=3"}),
                HasSubstr("--set capture.setle_frames=3: unknown key in [capture] (did you mean"));
}

TEST(Config, OverridesWinOverTheFileAndLaterOverridesWin) {
    const char* file = "[capture]\nsettle_frames = 5\ninterval_s = 7\n";
    Config c =
        parse(file, {"capture.settle_frames=8", "jxl.effort = 4", "capture.settle_frames=9"});
    EXPECT_EQ(c.capture.settle_frames, 9);
    EXPECT_DOUBLE_EQ(c.capture.interval_s, 7.0);
    EXPECT_EQ(c.jxl.effort, 4);
    EXPECT_EQ(parse(file).capture.settle_frames, 5);
}

TEST(Config, OverrideSectionMayContainDotsAndCreatesTheCamera) {
    Config c =
        parse("[camera.ACR]\nwidth = 640\n", {"camera.RGB.backend=sim", "camera.ACR.rotate=none"});
    ASSERT_EQ(c.cameras.size(), 2u);
    EXPECT_EQ(c.cameras[0].name, "ACR");
    EXPECT_EQ(c.cameras[0].width, 640u);
    EXPECT_EQ(c.cameras[0].rotate, Rotation::None);
    EXPECT_EQ(c.cameras[1].name, "RGB");
    EXPECT_EQ(c.cameras[1].backend, CameraBackend::Sim);
    EXPECT_EQ(c.cameras[1].pixel_format, PixelFormat::RGB8);
}

TEST(Config, CameraSectionsKeepFileOrderAndNameDependentDefaults) {
    Config c = parse(
        "[camera.NIR]\n[camera.RGB]\nbackend = aravis\ndevice_id = 127.0.0.2\n"
        "[camera.ACR]\npixel_format = RGB8\nrotate = none\nwidth = 2056\nheight = 2464\n");
    ASSERT_EQ(c.cameras.size(), 3u);
    EXPECT_EQ(c.cameras[0].name, "NIR");
    EXPECT_FALSE(c.cameras[0].backend.has_value());
    EXPECT_EQ(c.cameras[0].pixel_format, PixelFormat::Mono8);
    EXPECT_EQ(c.cameras[0].rotate, Rotation::Ccw90);
    EXPECT_EQ(c.cameras[0].width, 1280u);
    EXPECT_EQ(c.cameras[1].name, "RGB");
    EXPECT_EQ(c.cameras[1].backend, CameraBackend::Aravis);
    EXPECT_EQ(c.cameras[1].device_id, "127.0.0.2");
    EXPECT_EQ(c.cameras[1].pixel_format, PixelFormat::RGB8);
    EXPECT_EQ(c.cameras[2].pixel_format, PixelFormat::RGB8);
    EXPECT_EQ(c.cameras[2].rotate, Rotation::None);
    EXPECT_EQ(c.cameras[2].width, 2056u);
    EXPECT_EQ(c.cameras[2].height, 2464u);
    EXPECT_EQ(parse("[camera.RGB]\npixel_format = Mono8\n").cameras[0].pixel_format,
              PixelFormat::Mono8);
}

TEST(Config, CameraSectionErrors) {
    EXPECT_THAT(
        error_of("[camera.A]\n[camera.B]\n[camera.C]\n[camera.D]\n[camera.E]\n"),
        HasSubstr("config.ini:5: [camera.E]: at most 4 [camera.NAME] sections are allowed (already "
                  "have A, B, C, D)"));
    EXPECT_THAT(error_of("[camera.R/G]\n"), HasSubstr("config.ini:1: camera name 'R/G'"));
    EXPECT_THAT(error_of("[camera.]\n"), HasSubstr("camera name ''"));
    EXPECT_THAT(error_of("[camera." + std::string(17, 'x') + "]\n"),
                HasSubstr("[A-Za-z0-9_-]{1,16}"));
    EXPECT_THAT(error_of("[camera.RGB]\nwidth = 640\nbackend = aravis\n"),
                HasSubstr("config.ini:3: [camera.RGB] backend = aravis requires device_id"));
    EXPECT_THAT(
        error_of("", {"camera.NIR.backend=aravis"}),
        HasSubstr(
            "--set camera.NIR.backend=aravis: [camera.NIR] backend = aravis requires device_id"));
}

TEST(Config, FastJxlEncoderWithLossyOrSlowerSettingsIsAnErrorNamingTheKey) {
    EXPECT_THAT(error_of("[jxl]\nencoder = fast\ndistance = 1\n"),
                HasSubstr("config.ini:2: [jxl] encoder = fast is lossless with one fixed speed: "
                          "it requires distance = 0 and effort = 1"));
    EXPECT_THAT(error_of("[jxl]\neffort = 3\nencoder = FAST\n"),
                HasSubstr("config.ini:3: [jxl] encoder = fast"));
    EXPECT_EQ(parse("[jxl]\nencoder = fast\n").jxl.encoder, JxlEncoderChoice::Fast);
    EXPECT_EQ(parse("[jxl]\nencoder = libjxl\ndistance = 1\n").jxl.encoder,
              JxlEncoderChoice::Libjxl);
    EXPECT_EQ(parse("[jxl]\ndistance = 1\n").jxl.encoder, JxlEncoderChoice::Auto);
}

TEST(Config, DirectedStartNeedsATargetHeading) {
    EXPECT_THAT(
        error_of("[capture]\ninterval_s = 5\ncontrol_code = 1\n"),
        HasSubstr("config.ini:3: [capture] control_code = 1 (directed) requires target_heading"));
    EXPECT_EQ(parse("[capture]\ncontrol_code = 1\n", {"capture.target_heading=12.5"})
                  .capture.target_heading,
              12.5);
    EXPECT_FALSE(parse("[capture]\ntarget_heading =\n").capture.target_heading.has_value());
}

TEST(Config, UriListsSplitOnCommasAndSpaces) {
    Config c = parse(
        "[mqtt]\nuri = tcp://10.0.0.1:1883, ssl://broker.example:8883 "
        "ws://[::1]:9001/mqtt,,mqtts://b:1\n");
    EXPECT_EQ(c.mqtt.uris,
              (std::vector<std::string>{"tcp://10.0.0.1:1883", "ssl://broker.example:8883",
                                        "ws://[::1]:9001/mqtt", "mqtts://b:1"}));
    struct Case {
        std::string uri, why;
    };
    for (const auto& [uri, why] :
         std::vector<Case>{{"tcp://host", "needs a port"},
                           {"tcp://host:0", "port must be an integer in [1, 65535]"},
                           {"tcp://host:65536", "port must be an integer in [1, 65535]"},
                           {"tcp://:1883", "needs a host"},
                           {"host:1883", "scheme must be tcp://"},
                           {"tcp://h:1883/x", "only ws:// and wss://"},
                           {"tcp://::1:1883", "IPv6 host must be in brackets"}}) {
        EXPECT_THAT(error_of("[mqtt]\nuri = tcp://ok:1, " + uri + "\n"),
                    HasSubstr("config.ini:2: [mqtt] uri = 'tcp://ok:1, " + uri + "': URI '" + uri +
                              "': " + why))
            << uri;
    }
    EXPECT_THAT(error_of("[mqtt]\nuri = ,\n"), HasSubstr("must be one or more"));
}

TEST(Config, CrlfFilesParseAndCountLines) {
    Config c = parse("[capture]\r\nsettle_frames = 7\r\n[tower]\r\nname = T02\r\n");
    EXPECT_EQ(c.capture.settle_frames, 7);
    EXPECT_EQ(c.tower.name, "T02");
    EXPECT_EQ(error_of("[capture]\r\n\r\nsettle_frames = x\r\n"),
              "config.ini:3: [capture] settle_frames = 'x': must be an integer in [0, 100]");
}

TEST(Config, CommentsBothKindsFullLineAndInline) {
    Config c = parse(
        "; semicolon comment\n# hash comment\n[capture] ; after a header\n"
        "settle_frames = 6 ; inline semicolon\ninterval_s = 2 # inline hash\n"
        "  trigger_spacing_ms = 50\n[mqtt]\nusername = a#b;c\n");
    EXPECT_EQ(c.capture.settle_frames, 6);
    EXPECT_DOUBLE_EQ(c.capture.interval_s, 2.0);
    EXPECT_EQ(c.capture.trigger_spacing_ms, 50);  // indented: a key, not a continuation
    EXPECT_EQ(c.mqtt.username, "a#b;c");          // no whitespace before # or ;: part of the value
}

TEST(Config, Utf8BomIsSkipped) {
    EXPECT_EQ(parse("\xEF\xBB\xBF[tower]\nname = T09\n").tower.name, "T09");
}

TEST(Config, TowerNameIsATopicSegment) {
    for (const std::string& bad :
         std::vector<std::string>{"T+1", "T#1", "T 1", "T.1", std::string(33, 'a')}) {
        EXPECT_THAT(error_of("[tower]\nname = " + bad + "\n"),
                    HasSubstr("[tower] name = '" + bad + "': must match [A-Za-z0-9_-]{1,32}"))
            << bad;
    }
    EXPECT_EQ(parse("[tower]\nname = " + std::string(32, 'a') + "\n").mqtt.client_id,
              "firegimbal-" + std::string(32, 'a'));
}

TEST(Config, ValidateChecksAProgrammaticConfig) {
    Config c;
    c.cameras.push_back(CameraConfig{"RGB", CameraBackend::Aravis, "", PixelFormat::RGB8});
    EXPECT_THROW(validate(c), ConfigError);
    c.cameras[0].device_id = "192.168.1.20";
    c.cameras.push_back(c.cameras[0]);
    EXPECT_THROW(validate(c), ConfigError);  // the same camera twice
    c.cameras.pop_back();
    validate(c);
    EXPECT_EQ(c.mqtt.client_id, "firegimbal-T01");
}

TEST(ConfigValues, BooleansAcceptTheDocumentedWords) {
    for (auto t : {"true", "1", "yes", "on", "TRUE", "On"})
        EXPECT_EQ(config::parse_bool(t), true) << t;
    for (auto f : {"false", "0", "no", "off", "No"})
        EXPECT_EQ(config::parse_bool(f), false) << f;
    for (auto x : {"", "2", "y", "enabled"})
        EXPECT_FALSE(config::parse_bool(x).has_value()) << x;
}

TEST(ConfigValues, EditDistanceIsCaseInsensitive) {
    EXPECT_EQ(config::edit_distance("Capture", "capture"), 0u);
    EXPECT_EQ(config::edit_distance("setle_frames", "settle_frames"), 1u);
    EXPECT_EQ(config::closest("qualityx", {"distance", "effort"}), std::nullopt);
}

// Keys named in a config example: "[section]" then "key =" lines, commented-out ones included.
std::set<std::string> keys_in_example(const std::string& text) {
    std::set<std::string> keys;
    std::istringstream in(text);
    std::string line, section;
    while (std::getline(in, line)) {
        auto start = line.find_first_not_of(" \t;#");
        if (start == std::string::npos) continue;
        line = line.substr(start);
        if (line[0] == '[') {
            section = line.substr(1, line.find(']') - 1);
            if (section.starts_with("camera.")) section = "camera.NAME";
        } else if (auto eq = line.find(" ="); eq != std::string::npos) {
            keys.insert(section + "." + line.substr(0, eq));
        }
    }
    return keys;
}

TEST(ConfigFiles, TheShippedExampleParsesAndNamesEveryKey) {
    std::string text = read_source_file("config/firegimbal.ini");
    Config c = parse_config(text, "config/firegimbal.ini", {});
    ASSERT_EQ(c.cameras.size(), 3u);
    EXPECT_EQ(c.cameras[0].name, "RGB");
    EXPECT_EQ(c.cameras[0].pixel_format, PixelFormat::RGB8);
    EXPECT_EQ(c.cameras[1].name, "ACR");
    EXPECT_EQ(c.cameras[2].name, "NIR");
    auto keys = keys_in_example(text);
    for (const auto& k : config::global_keys())
        EXPECT_TRUE(keys.count(k.section + "." + k.key)) << k.key;
    for (const auto& k : config::camera_keys())
        EXPECT_TRUE(keys.count("camera.NAME." + k.key)) << k.key;
}

TEST(ConfigFiles, TheDocsDescribeEveryKey) {
    std::string doc = read_source_file("docs/configuration.md");
    for (const auto& k : config::global_keys())
        EXPECT_THAT(doc, HasSubstr("`" + k.section + "." + k.key + "`")) << k.key;
    for (const auto& k : config::camera_keys())
        EXPECT_THAT(doc, HasSubstr("`camera.NAME." + k.key + "`")) << k.key;
    EXPECT_THAT(doc, HasSubstr("78"));
}

TEST(ConfigFiles, DescribeKeysListsEveryKeyWithItsDefault) {
    std::string help = describe_keys();
    for (const auto& k : config::global_keys())
        EXPECT_THAT(help, HasSubstr("  " + k.key + " = " + k.default_text + "\n")) << k.key;
    for (const auto& k : config::camera_keys())
        EXPECT_THAT(help, HasSubstr("  " + k.key + " = ")) << k.key;
    EXPECT_THAT(help, HasSubstr("settle_frames = 3\n"));
    EXPECT_THAT(help, HasSubstr("an integer in [0, 100]"));
}

}  // namespace
}  // namespace fg
