// Black-box: the start-up reconcile of the real `firegimbal --sim` against a
// real mosquitto. An image saved just before a crash whose CamEvent never
// reached the journal (SIGKILL between the worker's rename and the control
// thread's append) is announced at the next start with "recovered": true.
//
// The gap between rename and append is microseconds, too short to hit with a
// signal on purpose, so the test makes the crash's result directly: it
// SIGKILLs the daemon, then plants what such a crash leaves, a complete image
// newer than every announced one (a copy of a real saved file under a later
// name), and restarts the daemon. A damaged journal (issue 9 items 1 and 2)
// no longer stops the start: the records around the damage are delivered
// and Status counts what was skipped.
//
// A new camera (no folder yet) is the other case: its first image is renamed
// before any CamEvent of it is journaled. The test holds capture in the homing
// wait (`--init`), SIGKILLs, plants that first image and restarts.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/outbox_journal_codec.hpp"
#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kPrefix = "GGS/FWT/T01/";

class RecoveredEvents : public ::testing::Test {
  protected:
    void SetUp() override {
        broker_.start();
        station_.connect(broker_.uri());
        station_.subscribe(kPrefix + "CamEvent");
        std::ostringstream c;
        c << "[tower]\nname = T01\n"
          << "[capture]\ninterval_s = 0\nsettle_frames = 0\ntrigger_spacing_ms = 50\n"
          << "[storage]\nroot = " << storage().string() << "\n"
          << "[mqtt]\nuri = " << broker_.uri() << "\nstatus_interval_s = 1\n"
          << "reconnect_max_s = 1\nreconnect_min_s = 0.2\n"
          << "[sim]\nslew_deg_s = 180\naccel_deg_s2 = 720\nsettle_ms = 100\n"
          << "[camera.RGB]\nwidth = 160\nheight = 120\n";
        write_file(dir_.path() / "firegimbal.ini", c.str());
    }

    void start_daemon(const std::vector<std::string>& extra = {}) {
        std::vector<std::string> args{
            bin_path("firegimbal"), "--sim", "-c", (dir_.path() / "firegimbal.ini").string(),
            "--log-level",          "debug"};
        args.insert(args.end(), extra.begin(), extra.end());
        daemon_ = Process::spawn(args, dir_.path() / "firegimbal.log");
    }

    // A real 32 x 16 grey JPEG XL at `rel` under the storage root (fg-jxl-encode).
    void plant_image(const std::string& rel) {
        write_file(dir_.path() / "plant.pgm", "P5\n32 16\n255\n" + std::string(32 * 16, 'x'));
        fs::create_directories((storage() / rel).parent_path());
        auto enc = Process::spawn({bin_path("fg-jxl-encode"), (dir_.path() / "plant.pgm").string(),
                                   (storage() / rel).string()},
                                  dir_.path() / "plant.log");
        ASSERT_EQ(enc.wait_exit(30s).value_or(-1), 0) << read_file(dir_.path() / "plant.log");
    }

    std::optional<Json> wait_event(const std::function<bool(const Json&)>& pred,
                                   std::chrono::milliseconds timeout) {
        const auto r = station_.wait_for(
            [&](const Received& m) {
                return m.topic == kPrefix + "CamEvent" && pred(Json::parse(m.payload));
            },
            timeout);
        if (!r) return std::nullopt;
        return Json::parse(r->payload);
    }

    fs::path storage() const { return dir_.path() / "images"; }
    std::string log() const { return read_file(dir_.path() / "firegimbal.log"); }

    TempDir dir_;
    Mosquitto broker_;
    MqttProbe station_;
    Process daemon_;
};

TEST_F(RecoveredEvents, AnImageSavedButNeverJournaledBeforeASigkillIsAnnouncedAsRecovered) {
    start_daemon();
    const auto first = wait_event([](const Json&) { return true; }, 60s);
    ASSERT_TRUE(first) << log();
    daemon_.signal(SIGKILL);
    ASSERT_TRUE(daemon_.wait_exit(10s));

    // What a SIGKILL between rename and journal append leaves: a complete, newer image.
    long long newest = 0;
    for (const auto& f : fs::directory_iterator(storage() / "RGB")) {
        if (f.path().extension() == ".jxl") newest = std::max(newest, std::stoll(f.path().stem()));
    }
    const std::string planted = "RGB/" + std::to_string(newest + 1) + ".jxl";
    fs::copy_file(storage() / first->at("file").get<std::string>(), storage() / planted);

    std::set<std::string> announced_before;
    for (const auto& m : station_.messages())
        announced_before.insert(Json::parse(m.payload).at("file").get<std::string>());
    start_daemon();
    const auto recovered = wait_event([&](const Json& e) { return e.at("file") == planted; }, 30s);
    ASSERT_TRUE(recovered) << "no CamEvent for " << planted << "\n" << log();
    EXPECT_EQ(recovered->value("recovered", false), true) << *recovered;
    EXPECT_EQ(recovered->at("heading"), -1) << "heading unknown: " << *recovered;
    EXPECT_EQ(recovered->at("cycle"), 0) << *recovered;
    EXPECT_EQ(recovered->at("timestamp"), newest + 1);
    EXPECT_EQ(recovered->at("width"), first->at("width")) << "from the JPEG XL header";
    EXPECT_EQ(recovered->at("height"), first->at("height"));
    EXPECT_EQ(recovered->at("bytes").get<std::uint64_t>(), fs::file_size(storage() / planted));
    EXPECT_EQ(recovered->at("id"), "T01/" + planted);
    // A file announced before the crash is never announced again as recovered.
    for (const auto& m : station_.messages()) {
        if (m.topic != kPrefix + "CamEvent") continue;
        const Json e = Json::parse(m.payload);
        if (e.value("recovered", false)) {
            EXPECT_EQ(announced_before.count(e.at("file")), 0u) << e << "\n" << log();
        }
    }
    daemon_.signal(SIGTERM);
    EXPECT_EQ(daemon_.wait_exit(20s), 0) << log();
}

TEST_F(RecoveredEvents, ANewCamerasFirstImageSavedButNeverJournaledIsAnnouncedAsRecovered) {
    // Homing holds capture for its wait: this first life saves nothing, as a crash just
    // before the new camera's first CamEvent reaches the journal leaves it.
    std::ofstream(dir_.path() / "firegimbal.ini", std::ios::app) << "[homing]\nwait_s = 60\n";
    start_daemon({"--init"});
    ASSERT_TRUE(wait_until([&] { return log().find("homing: waiting") != std::string::npos; }, 30s))
        << log();
    daemon_.signal(SIGKILL);
    ASSERT_TRUE(daemon_.wait_exit(10s));
    ASSERT_FALSE(fs::exists(storage() / "RGB")) << "capture was not held";

    const auto now = std::chrono::system_clock::now().time_since_epoch();
    const std::string planted =
        "RGB/" +
        std::to_string(std::chrono::duration_cast<std::chrono::milliseconds>(now).count()) + ".jxl";
    ASSERT_NO_FATAL_FAILURE(plant_image(planted));
    start_daemon();
    const auto recovered = wait_event([&](const Json& e) { return e.at("file") == planted; }, 30s);
    ASSERT_TRUE(recovered) << "the new camera's first image was taken for an old archive\n"
                           << log();
    EXPECT_EQ(recovered->value("recovered", false), true) << *recovered;
    EXPECT_EQ(recovered->at("width"), 32) << *recovered;
    daemon_.signal(SIGTERM);
    EXPECT_EQ(daemon_.wait_exit(20s), 0) << log();
}

TEST_F(RecoveredEvents, ADamagedJournalStartsTheDaemonDeliversTheRecordsAroundItAndCountsIt) {
    // A journal with a length that used to wrap (a crash loop at every start) between two
    // good records.
    auto record = [](std::uint64_t seq) {
        return journal_message_record(
            {seq, kPrefix + "CamEvent", R"({"file":"RGB/)" + std::to_string(seq) + R"(.jxl"})"});
    };
    // 2^63 + 2^63 wraps to 0: the old parser passed its check and substr threw.
    const std::string damage = "A 2 9223372036854775808 9223372036854775808 00000000\n\n";
    fs::create_directories(storage() / ".outbox");
    write_file(storage() / ".outbox" / "outbox.journal", "N 1\n" + record(1) + damage + record(3));
    station_.subscribe(kPrefix + "Status");
    start_daemon();
    for (const char* file : {"RGB/1.jxl", "RGB/3.jxl"})
        EXPECT_TRUE(wait_event([&](const Json& e) { return e.at("file") == file; }, 30s))
            << file << "\n"
            << log();
    const auto status = station_.wait_for(
        [](const Received& m) {
            return m.topic == kPrefix + "Status" &&
                   Json::parse(m.payload)["counters"]["journal_records_skipped"] == 1;
        },
        30s);
    EXPECT_TRUE(status) << "Status does not count the damaged stretch\n" << log();
    EXPECT_NE(log().find("skipped 1 damaged stretch(es) of the outbox journal"), std::string::npos)
        << log();
    daemon_.signal(SIGTERM);
    EXPECT_EQ(daemon_.wait_exit(20s), 0) << log();
}

}  // namespace
}  // namespace fg::test
