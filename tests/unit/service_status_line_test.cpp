// The line `systemctl status` shows (sd_notify STATUS=), from a StatusReport.
#include "core/service_status_line.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

StatusReport sweeping() {
    StatusReport s;
    s.mode = "sweep";
    MotorTelemetry t;
    t.hdg = 123.44;
    s.telemetry = t;
    s.serial_open = true;
    s.cameras_online = {{"ACR", true}, {"NIR", false}, {"RGB", true}};
    s.counters.frames_saved = 42;
    s.counters.frames_failed = 1;
    s.counters.frames_dropped = 3;
    s.broker.connected = true;
    return s;
}

TEST(ServiceStatusLine, NamesModeHeadingFramesSavedLinksAndTheLastError) {
    StatusReport s = sweeping();
    s.last_error = "camera NIR: frame timeout";
    EXPECT_EQ(service_status_line(s),
              "sweep, heading 123.4, 42 saved, 1 failed, 3 dropped, serial open, cameras 2/3, "
              "broker connected; last error: camera NIR: frame timeout");
}

TEST(ServiceStatusLine, APointedGimbalShowsItsTargetAndAHeldCaptureSaysWhy) {
    StatusReport s = sweeping();
    s.mode = "point";
    s.target_heading = 270.0;
    s.motion.capture_held = "no camera online";
    const std::string line = service_status_line(s);
    EXPECT_EQ(line.rfind("point 270.0, heading 123.4, capture held (no camera online), ", 0), 0u)
        << line;
}

TEST(ServiceStatusLine, BeforeTheFirstTelemetryTheHeadingIsUnknownAndTheLinksDown) {
    StatusReport s;
    s.mode = "sweep";
    EXPECT_EQ(service_status_line(s),
              "sweep, heading unknown, 0 saved, 0 failed, 0 dropped, serial closed, cameras 0/0, "
              "broker disconnected");
}

TEST(ServiceStatusLine, ANoteComesFirst) {
    const std::string line = service_status_line(sweeping(), "watchdog pings withheld: x");
    EXPECT_EQ(line.rfind("watchdog pings withheld: x; sweep, heading", 0), 0u) << line;
}

TEST(ServiceStatusLine, AMultiLineErrorBecomesOneLine) {
    StatusReport s = sweeping();
    s.last_error = "first\nsecond\r\tthird";
    const std::string line = service_status_line(s);
    EXPECT_EQ(line.find('\n'), std::string::npos);
    EXPECT_NE(line.find("last error: first second  third"), std::string::npos) << line;
}

TEST(ServiceStatusLine, ALongErrorIsCutToTheLimitAtACharacterBoundary) {
    StatusReport s = sweeping();
    s.last_error.clear();
    for (int i = 0; i < 300; ++i)
        s.last_error += "\xC3\xA9";  // é, two bytes each
    const std::string line = service_status_line(s);
    EXPECT_LE(line.size(), kServiceStatusMaxBytes);
    EXPECT_EQ(line.substr(line.size() - 3), "...");
    const std::string body = line.substr(0, line.size() - 3);
    const auto error_at = body.find("last error: ") + 12;
    EXPECT_EQ((body.size() - error_at) % 2, 0u) << "a character was cut in half";
}

}  // namespace
}  // namespace fg
