// core/metrics_format: Status as Prometheus text for node_exporter's textfile collector.
// (promtool checks the daemon's real file in tests/e2e/live_e2e_test.cpp.)

#include "core/metrics_format.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "core/messages.hpp"

namespace fg {
namespace {

bool has_line(const std::string& text, const std::string& line) {
    return text.find("\n" + line + "\n") != std::string::npos || text.starts_with(line + "\n");
}

StatusReport report() {
    StatusReport s;
    s.tower = "T01";
    s.version = "1.2.3";
    s.counters.frames_saved = 42;
    s.counters.events_dropped = 3;
    s.uptime_s = 12.5;
    s.cameras_online = {{"RGB", true}, {"NIR", false}};
    s.queue_depths = {{"RGB", 2}};
    s.camera_counters["RGB"].frames_delivered = 40;
    s.live.clock.trusted = false;
    return s;
}

TEST(MetricsFormat, CountersAreTotalsWithHelpTypeAndTheTowerLabel) {
    const std::string t = prometheus_text(report());
    EXPECT_TRUE(has_line(t, "# HELP firegimbal_frames_saved_total images written to disk")) << t;
    EXPECT_TRUE(has_line(t, "# TYPE firegimbal_frames_saved_total counter")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_frames_saved_total{tower=\"T01\"} 42")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_events_dropped_total{tower=\"T01\"} 3")) << t;
}

TEST(MetricsFormat, GaugesCarryTheirUnitAndPerCameraLabels) {
    const std::string t = prometheus_text(report());
    EXPECT_TRUE(has_line(t, "# TYPE firegimbal_uptime_seconds gauge")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_uptime_seconds{tower=\"T01\"} 12.5")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_camera_online{tower=\"T01\",camera=\"NIR\"} 0")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_camera_online{tower=\"T01\",camera=\"RGB\"} 1")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_queue_depth_frames{tower=\"T01\",camera=\"RGB\"} 2")) << t;
    EXPECT_TRUE(
        has_line(t, "firegimbal_camera_frames_delivered_total{tower=\"T01\",camera=\"RGB\"} 40"))
        << t;
    EXPECT_TRUE(has_line(t, "firegimbal_clock_trusted{tower=\"T01\"} 0")) << t;
    EXPECT_TRUE(has_line(t, "firegimbal_info{tower=\"T01\",version=\"1.2.3\"} 1")) << t;
}

TEST(MetricsFormat, NoTelemetryYetMeansNoHeadingSampleRatherThanAZero) {
    StatusReport s = report();
    EXPECT_EQ(prometheus_text(s).find("firegimbal_heading_degrees"), std::string::npos);
    s.telemetry = MotorTelemetry{};
    s.telemetry->hdg = 123.4;
    EXPECT_TRUE(has_line(prometheus_text(s), "firegimbal_heading_degrees{tower=\"T01\"} 123.4"));
}

TEST(MetricsFormat, LabelValuesAreEscaped) {
    StatusReport s = report();
    s.version = "a\"b\\c";
    EXPECT_TRUE(
        has_line(prometheus_text(s), "firegimbal_info{tower=\"T01\",version=\"a\\\"b\\\\c\"} 1"));
}

TEST(MetricsFormat, EveryFamilyHasExactlyOneHelpAndOneTypeLine) {
    const std::string t = prometheus_text(report());
    std::size_t help = 0, type = 0;
    for (std::size_t p = 0; (p = t.find("# HELP ", p)) != std::string::npos; ++p)
        ++help;
    for (std::size_t p = 0; (p = t.find("# TYPE ", p)) != std::string::npos; ++p)
        ++type;
    EXPECT_EQ(help, type);
    EXPECT_GT(help, 20u);
    EXPECT_TRUE(t.ends_with("\n"));
}

// docs/operations.md promises every field of Status `counters` as a counter family: a
// field added to Status but not to the metrics fails here (backlog_wait_ms is in seconds).
TEST(MetricsFormat, EveryStatusCounterIsAMetricsCounter) {
    StatusReport s;
    s.tower = "T01";
    const auto counters = nlohmann::json::parse(to_json(s)).at("counters");
    const std::string text = prometheus_text(s);
    ASSERT_FALSE(counters.empty());
    for (const auto& [key, value] : counters.items()) {
        const std::string name = key == "backlog_wait_ms" ? "backlog_wait_seconds" : key;
        EXPECT_TRUE(has_line(text, "# TYPE firegimbal_" + name + "_total counter"))
            << key << " is in Status counters but not in the metrics";
    }
}

}  // namespace
}  // namespace fg
