// fg-soak's serial_removed fault end to end (docs/reliability.md, Soak): a short soak with
// only that fault, against the real daemon (`firegimbal --sim`, its simulator's pty
// behind `[sim] link`), a real mosquitto and a private tmpfs. Its report must show the
// device removed and re-created, the loss in Status while it was gone, the daemon's own
// reopen after (one daemon lifetime: no restart did it), and every image announced.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
using Json = nlohmann::json;

TEST(SoakSerialRemoved, ASerialDeviceRemovedAndRecreatedIsReopenedByTheDaemonAndLosesNoImage) {
    TempDir out("fg-soak-serial");
    auto soak = Process::spawn(
        {bin_path("fg-soak"), "--duration", "16s", "--seed", "21", "--gap", "2-3", "--hold", "1-2",
         "--faults", "serial_removed", "--out", out.path().string()},
        out.path() / "fg-soak.log");
    const auto code = soak.wait_exit(180s);
    const std::string log = read_file(out.path() / "fg-soak.log");
    ASSERT_EQ(code, 0) << log;
    const Json r = Json::parse(read_file(out.path() / "report.json"));
    EXPECT_EQ(r["passed"], true) << log;
    ASSERT_GE(r["faults"].size(), 1u) << log;
    for (const auto& f : r["faults"]) {
        EXPECT_EQ(f["kind"], "serial_removed");
        EXPECT_FALSE(f["recovery_s"].is_null()) << f.dump();
        const std::string e = f["evidence"].is_string() ? f["evidence"].get<std::string>() : "";
        EXPECT_NE(e.find("removed (link gone), re-created as /dev/pts/"), std::string::npos) << e;
        EXPECT_NE(e.find("last_error \"serial: "), std::string::npos) << e;
        EXPECT_EQ(e.find("capture_held none"), std::string::npos) << e;
    }
    ASSERT_EQ(r["lifetimes"].size(), 1u) << "the daemon must not have been restarted: " << log;
    EXPECT_GE(r["frames_saved"].get<int>(), 1);
    EXPECT_TRUE(r["files_without_event"].empty()) << r.dump(2);
    EXPECT_TRUE(r["events_without_file"].empty()) << r.dump(2);
}

}  // namespace
}  // namespace fg::test
