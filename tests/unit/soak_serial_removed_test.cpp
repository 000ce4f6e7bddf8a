// fg-soak's serial_removed fault (the serial device removed and re-created; tools/soak,
// docs/reliability.md, Soak) in its pure parts: its place in the schedule, what Status
// must show while the device is gone and after, the report's record of it; and the
// simulator's `unplug on|off` control line that injects it (sim/sim_faults.hpp).
#include <gtest/gtest.h>

#include <set>

#include "sim/sim_faults.hpp"
#include "tools/soak/fault_schedule.hpp"
#include "tools/soak/serial_evidence.hpp"
#include "tools/soak/soak_report.hpp"

namespace fg::soak {
namespace {

using nlohmann::json;

constexpr const char* kDevice = "/tmp/fg-soak-1/tty";

json closed_status(const std::string& last_error, const json& held) {
    return {{"serial_open", false}, {"last_error", last_error}, {"capture_held", held}};
}

TEST(FaultSchedule, TheSerialRemovedFaultIsInEveryDefaultRoundAndNamedSerialRemoved) {
    const ScheduleSettings s;
    const auto plan = plan_faults(3, s, s.kinds.size() * 3);
    for (std::size_t round = 0; round < 3; ++round) {
        int n = 0;
        for (std::size_t i = 0; i < s.kinds.size(); ++i)
            n += plan[round * s.kinds.size() + i].kind == FaultKind::SerialRemoved;
        EXPECT_EQ(n, 1) << "round " << round;
    }
    EXPECT_EQ(fault_name(FaultKind::SerialRemoved), "serial_removed");
    EXPECT_EQ(parse_fault_list("serial_removed"), std::vector<FaultKind>{FaultKind::SerialRemoved});
}

TEST(FaultSchedule, AnUnknownFaultNameListsSerialRemovedAmongTheAllowed) {
    try {
        parse_fault_list("serial_unplugged");
        FAIL() << "accepted an unknown name";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("serial_removed"), std::string::npos) << e.what();
    }
}

TEST(SerialLossEvidence, IsCompleteOnlyWithTheErrorNamingTheDeviceAndCaptureHeldWhileClosed) {
    SerialLossEvidence e(kDevice);
    e.on_status(closed_status(std::string("serial: read ") + kDevice + ": End of file", nullptr));
    EXPECT_FALSE(e.complete()) << "capture not held yet";
    e.on_status(
        closed_status("cycle 7: capture held: fault: telemetry_stale", "fault: telemetry_stale"));
    EXPECT_TRUE(e.complete()) << "the two may come in different Statuses";
    EXPECT_EQ(e.summary(), std::string("last_error \"serial: read ") + kDevice +
                               ": End of file\"; capture_held \"fault: telemetry_stale\"");
}

TEST(SerialLossEvidence, AStatusWithThePortOpenOrAnErrorOfAnotherDeviceShowsNothing) {
    SerialLossEvidence e(kDevice);
    json open = closed_status(std::string("serial: read ") + kDevice + ": End of file", "homing");
    open["serial_open"] = true;
    e.on_status(open);
    e.on_status(closed_status("serial: open /dev/ttyACM0: No such file or directory", nullptr));
    e.on_status(json::array());
    EXPECT_FALSE(e.complete());
    EXPECT_EQ(e.summary(),
              std::string("last_error none naming ") + kDevice + "; capture_held none");
    e.on_status(closed_status(std::string("serial: open ") + kDevice + ": No such file", "x"));
    EXPECT_TRUE(e.complete());
}

TEST(SerialLossEvidence, TheReopenShowsOnlyWhenOpenWithMoreReopensThanBefore) {
    const json back = {{"serial_open", true}, {"counters", {{"serial_reopens", 3}}}};
    EXPECT_EQ(serial_reopens(back), 3);
    EXPECT_EQ(serial_reopens(json(nullptr)), 0);
    EXPECT_TRUE(shows_serial_reopened(back, 2));
    EXPECT_FALSE(shows_serial_reopened(back, 3)) << "no new reopen";
    json closed = back;
    closed["serial_open"] = false;
    EXPECT_FALSE(shows_serial_reopened(closed, 2)) << "counted, but closed again";
}

TEST(SoakReportFormat, TheEvidenceOfASerialRemovedFaultIsInTheMarkdownAndTheJson) {
    SoakReport r;
    FaultRecord f;
    f.kind = FaultKind::SerialRemoved;
    f.evidence = "device /dev/pts/3 removed (link gone), re-created as /dev/pts/5";
    FaultRecord other;
    other.kind = FaultKind::CameraOff;
    r.faults = {other, f};
    const std::string md = to_markdown(r);
    EXPECT_NE(md.find("### What Status showed of the faults\n\n- 2 serial_removed: device "
                      "/dev/pts/3 removed (link gone), re-created as /dev/pts/5\n"),
              std::string::npos)
        << md;
    EXPECT_EQ(md.find("- 1 camera_off"), std::string::npos) << "no evidence, no line: " << md;
    const auto j = to_json(r);
    EXPECT_TRUE(j["faults"][0]["evidence"].is_null());
    EXPECT_EQ(j["faults"][1]["evidence"], f.evidence);
}

TEST(SimFaultLine, UnplugOnAndOffSetTheDeviceRemovedAndClearBringsItBack) {
    SimFaults f;
    EXPECT_FALSE(apply_fault_line("unplug on", f));
    EXPECT_TRUE(f.unplugged);
    EXPECT_FALSE(apply_fault_line("unplug off", f));
    EXPECT_FALSE(f.unplugged);
    f.unplugged = true;
    EXPECT_FALSE(apply_fault_line("clear", f));
    EXPECT_FALSE(f.unplugged);
}

TEST(SimFaultLine, UnplugWithoutOnOrOffIsRejectedNamingTheAllowedLinesAndChangesNothing) {
    SimFaults f;
    const auto error = apply_fault_line("unplug now", f);
    ASSERT_TRUE(error);
    EXPECT_NE(error->find("unplug on|off"), std::string::npos) << *error;
    EXPECT_EQ(f, SimFaults{});
}

}  // namespace
}  // namespace fg::soak
