// CamEvent / Status JSON: exact field names, types and order (a ground-station contract).

#include "core/messages.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace fg {
namespace {

using Json = nlohmann::ordered_json;

std::vector<std::string> keys(const Json& j) {
    std::vector<std::string> out;
    for (const auto& item : j.items())
        out.push_back(item.key());
    return out;
}

using Keys = std::vector<std::string>;

CamEvent sample_event() {
    CamEvent e;
    e.tower = "T01";
    e.camera = "RGB";
    e.heading = 1234;
    e.timestamp = 1765572000123;
    e.file = "RGB/1765572000123.jxl";
    e.bytes = 812345;
    e.width = 2056;
    e.height = 2464;
    e.cycle = 17;
    e.id = "T01/RGB/1765572000123.jxl";
    e.seq = 42;
    return e;
}

TEST(Messages, CamEventIsExactlyTheDocumentedText) {
    EXPECT_EQ(to_json(sample_event()),
              R"({"tower":"T01","camera":"RGB","heading":1234,"timestamp":1765572000123,)"
              R"("file":"RGB/1765572000123.jxl","bytes":812345,"width":2056,"height":2464,)"
              R"("cycle":17,"id":"T01/RGB/1765572000123.jxl","seq":42})");
}

TEST(Messages, ARecoveredCamEventEndsWithRecoveredTrueAndOthersCarryNoSuchField) {
    CamEvent e = sample_event();
    e.recovered = true;
    e.heading = kRecoveredHeading;
    const std::string json = to_json(e);
    EXPECT_TRUE(json.ends_with(R"("seq":42,"recovered":true})")) << json;
    EXPECT_NE(json.find(R"("heading":-1,)"), std::string::npos) << json;
    EXPECT_EQ(to_json(sample_event()).find("recovered"), std::string::npos);
}

TEST(Messages, ACamEventTakenOnAnUntrustedClockEndsWithClockTrustedFalse) {
    CamEvent e = sample_event();
    e.clock_trusted = false;
    const std::string json = to_json(e);
    EXPECT_TRUE(json.ends_with(R"("seq":42,"clock_trusted":false})")) << json;
    EXPECT_EQ(to_json(sample_event()).find("clock_trusted"), std::string::npos);
}

TEST(Messages, CamEventFieldTypes) {
    const Json j = Json::parse(to_json(sample_event()));
    EXPECT_TRUE(j["heading"].is_number_integer());
    EXPECT_TRUE(j["timestamp"].is_number_integer());
    EXPECT_EQ(j["timestamp"].get<std::int64_t>(), 1765572000123);
    EXPECT_TRUE(j["bytes"].is_number_integer());
    EXPECT_TRUE(j["file"].is_string());
}

StatusReport sample_status() {
    StatusReport s;
    s.tower = "T01";
    s.version = "0.1.0";
    s.mode = "point";
    s.target_heading = 123.4;
    MotorTelemetry t;
    t.Xenc = 1000;
    t.Xerr = -2;
    t.sgt_val = 300;
    t.sgt_stat = 0;
    t.is_moving = 1;
    t.control_status = 4;
    t.hdg = 123.5;
    t.deviation_warn = 0;
    t.humid = 40.5;
    t.temp = 21.25;
    t.fan_pwm = 128;
    s.telemetry = t;
    s.serial_open = true;
    s.cameras_online = {{"RGB", true}, {"NIR", false}};
    s.queue_depths = {{"RGB", 2}, {"NIR", 0}};
    s.outbox_depth = 5;
    s.counters.telemetry_lines = 10;
    s.counters.events_dropped = 3;
    s.last_error = "camera NIR lost";
    s.uptime_s = 12.5;
    return s;
}

TEST(Messages, StatusFieldsInOrder) {
    const Json j = Json::parse(to_json(sample_status()));
    EXPECT_EQ(
        keys(j),
        (Keys{
            "tower",           "version",        "mode",         "target_heading",  "telemetry",
            "serial_open",     "cameras_online", "queue_depths", "encoder_backlog", "outbox_depth",
            "counters",        "last_error",     "uptime_s",     "broker",          "outbox_bytes",
            "camera_counters", "sweep",          "homing",       "health",          "capture_held",
            "storage",         "clock",          "reload",       "metrics",         "loop",
            "image_backlog"}));
    EXPECT_EQ(j["tower"], "T01");
    EXPECT_EQ(j["version"], "0.1.0");
    EXPECT_EQ(j["mode"], "point");
    EXPECT_DOUBLE_EQ(j["target_heading"].get<double>(), 123.4);
    EXPECT_EQ(j["serial_open"], true);
    EXPECT_EQ(j["outbox_depth"], 5);
    EXPECT_EQ(j["last_error"], "camera NIR lost");
    EXPECT_DOUBLE_EQ(j["uptime_s"].get<double>(), 12.5);
}

TEST(Messages, StatusShowsTheClocksTrustReloadAndMetricsState) {
    StatusReport s = sample_status();
    s.live.clock.trusted = false;
    s.live.clock.reason = "wall clock reads 1970-01-02, before [clock] earliest 2026-01-01";
    s.live.clock.earliest_ms = 20454LL * 86'400'000;
    s.live.reload.failures = 1;
    s.live.reload.last_error = "t.ini:3: bad";
    s.live.reload.restart_needed = {"serial.device"};
    const Json j = Json::parse(to_json(s));
    EXPECT_EQ(j["clock"]["trusted"], false);
    EXPECT_EQ(j["clock"]["reason"], s.live.clock.reason);
    EXPECT_TRUE(j["clock"]["synced"].is_null());
    EXPECT_EQ(j["clock"]["unsynced"], "hold");
    EXPECT_EQ(j["clock"]["earliest"], "2026-01-01");
    EXPECT_EQ(j["reload"]["failures"], 1);
    EXPECT_EQ(j["reload"]["last_error"], "t.ini:3: bad");
    EXPECT_EQ(j["reload"]["restart_needed"], Json::array({"serial.device"}));
    EXPECT_TRUE(j["reload"]["last_at"].is_null());
    EXPECT_TRUE(j["metrics"]["last_error"].is_null());
}

TEST(Messages, StatusTelemetryUsesProtocolNames) {
    const Json t = Json::parse(to_json(sample_status()))["telemetry"];
    EXPECT_EQ(keys(t), (Keys{"Xenc", "Xerr", "sgt_val", "sgt_stat", "is_moving", "control_status",
                             "hdg", "deviation_warn", "humid", "temp", "fan_pwm"}));
    EXPECT_EQ(t["Xenc"], 1000);
    EXPECT_EQ(t["Xerr"], -2);
    EXPECT_TRUE(t["Xenc"].is_number_integer());
    EXPECT_TRUE(t["is_moving"].is_number_integer());
    EXPECT_DOUBLE_EQ(t["hdg"].get<double>(), 123.5);
    EXPECT_DOUBLE_EQ(t["temp"].get<double>(), 21.25);
    EXPECT_EQ(t["fan_pwm"], 128);
}

TEST(Messages, StatusCamerasQueuesAndCounters) {
    const Json j = Json::parse(to_json(sample_status()));
    EXPECT_EQ(j["cameras_online"]["RGB"], true);
    EXPECT_EQ(j["cameras_online"]["NIR"], false);
    EXPECT_EQ(j["queue_depths"]["RGB"], 2);
    EXPECT_EQ(j["queue_depths"]["NIR"], 0);
    EXPECT_EQ(keys(j["counters"]), (Keys{"telemetry_lines",
                                         "telemetry_rejected",
                                         "frames_saved",
                                         "frames_dropped",
                                         "frames_failed",
                                         "events_published",
                                         "events_dropped",
                                         "cycles_completed",
                                         "cycles_aborted",
                                         "serial_reopens",
                                         "commands_refused",
                                         "journal_records_skipped",
                                         "serial_commands_dropped",
                                         "backlog_waits",
                                         "backlog_waits_expired",
                                         "backlog_wait_ms",
                                         "images_deleted",
                                         "bytes_deleted",
                                         "undelivered_deleted",
                                         "previews_sent",
                                         "previews_failed",
                                         "chunks_sent",
                                         "chunk_bytes_sent",
                                         "images_sent",
                                         "chunks_failed",
                                         "panoramas_saved",
                                         "panoramas_failed"}));
    EXPECT_EQ(j["counters"]["telemetry_lines"], 10);
    EXPECT_EQ(j["counters"]["events_dropped"], 3);
}

TEST(Messages, StatusStorageGaugesAndRetentionCounters) {
    StatusReport s = sample_status();
    s.counters.images_deleted = 7;
    s.counters.bytes_deleted = 7000;
    s.counters.undelivered_deleted = 1;
    s.storage = {12.5, 900.25, 42};
    const Json j = Json::parse(to_json(s));
    EXPECT_EQ(keys(j["storage"]), (Keys{"used_mb", "free_mb", "files"}));
    EXPECT_DOUBLE_EQ(j["storage"]["used_mb"].get<double>(), 12.5);
    EXPECT_DOUBLE_EQ(j["storage"]["free_mb"].get<double>(), 900.25);
    EXPECT_EQ(j["storage"]["files"], 42);
    EXPECT_EQ(j["counters"]["images_deleted"], 7);
    EXPECT_EQ(j["counters"]["bytes_deleted"], 7000);
    EXPECT_EQ(j["counters"]["undelivered_deleted"], 1);
    s.storage.free_mb.reset();  // before the first check
    EXPECT_TRUE(Json::parse(to_json(s))["storage"]["free_mb"].is_null());
}

TEST(Messages, StatusNullsBeforeFirstTelemetryAndWithoutTarget) {
    StatusReport s;
    s.tower = "T01";
    s.mode = "sweep";
    const Json j = Json::parse(to_json(s));
    EXPECT_TRUE(j["telemetry"].is_null());
    EXPECT_TRUE(j["target_heading"].is_null());
    EXPECT_TRUE(j["last_error"].is_null());
    // No cameras yet: still objects, so clients can iterate them.
    EXPECT_TRUE(j["cameras_online"].is_object());
    EXPECT_TRUE(j["cameras_online"].empty());
    EXPECT_TRUE(j["queue_depths"].is_object());
}

TEST(Messages, InvalidUtf8IsReplacedNotThrown) {
    StatusReport s;
    s.last_error = std::string("bad \xff byte");
    std::string out;
    EXPECT_NO_THROW(out = to_json(s));
    EXPECT_TRUE(Json::parse(out)["last_error"].is_string());
}

TEST(Messages, TopicFor) {
    EXPECT_EQ(topic_for("T01", "CamEvent"), "GGS/FWT/T01/CamEvent");
    EXPECT_EQ(topic_for("west-2", "Availability"), "GGS/FWT/west-2/Availability");
}

}  // namespace
}  // namespace fg
