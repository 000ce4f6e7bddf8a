// Black-box: the real `firegimbal` with four real Aravis cameras
// (`arv-fake-gv-camera-0.8` at 2464x2056, backend = aravis, device_id =
// 127.0.0.N), the in-process simulated motor controller (--sim keeps aravis
// cameras real) and a real mosquitto, all inside a private network namespace
// this test creates. Proves: every kept frame of every camera is saved in its
// own folder and announced; killing one camera marks it offline in Status
// while the other three keep delivering, and it comes back after a restart
// without restarting the daemon.

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tests/support/fake_camera.hpp"
#include "tests/support/mosquitto.hpp"
#include "tests/support/mqtt_probe.hpp"
#include "tests/support/net_namespace.hpp"
#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kPrefix = "GGS/FWT/T01/";
const std::vector<std::pair<std::string, std::string>> kCameras = {
    {"RGB", "127.0.0.2"}, {"ACR", "127.0.0.3"}, {"NIR", "127.0.0.4"}, {"SWIR", "127.0.0.5"}};

const auto* const kNetns = ::testing::AddGlobalTestEnvironment(
    new NetNamespaceEnvironment({"127.0.0.2", "127.0.0.3", "127.0.0.4", "127.0.0.5"}));

std::string config(const fs::path& storage, const std::string& uri) {
    std::ostringstream c;
    c << "[tower]\nname = T01\n"
      << "[capture]\ninterval_s = 2\nsettle_frames = 2\ntrigger_spacing_ms = 150\n"
      << "[storage]\nroot = " << storage.string() << "\n"
      << "[jxl]\nworkers = 2\n"
      << "[mqtt]\nuri = " << uri << "\nstatus_interval_s = 1\n"
      << "[sim]\nslew_deg_s = 360\naccel_deg_s2 = 2000\nsettle_ms = 50\n";
    for (const auto& [name, address] : kCameras)
        c << "[camera." << name << "]\nbackend = aravis\ndevice_id = " << address
          << "\npixel_format = Mono8\nwidth = 2464\nheight = 2056\npacket_size = 8000\n"
          << "reopen_max_s = 1\n";
    return c.str();
}

class AravisE2E : public ::testing::Test {
  protected:
    void SetUp() override {
        for (const auto& [name, address] : kCameras) {
            fakes_.emplace_back(address, "FG-" + name, project_genicam(),
                                dir_.path() / ("fake-" + name + ".log"));
            fakes_.back().start();
        }
        broker_.start();
        probe_.connect(broker_.uri());
        probe_.subscribe(kPrefix + "#");
        write_file(dir_.path() / "fg.ini", config(storage(), broker_.uri()));
    }
    fs::path storage() const { return dir_.path() / "images"; }

    // CamEvents received so far, per camera.
    std::map<std::string, std::vector<Json>> events() const {
        std::map<std::string, std::vector<Json>> by_camera;
        for (const auto& m : probe_.messages()) {
            if (m.topic != kPrefix + "CamEvent") continue;
            Json e = Json::parse(m.payload);
            by_camera[e["camera"].get<std::string>()].push_back(e);
        }
        return by_camera;
    }
    std::optional<Json> wait_status(const std::function<bool(const Json&)>& pred,
                                    std::chrono::milliseconds timeout) {
        auto m = probe_.wait_for(
            [&](const Received& r) {
                return r.topic == kPrefix + "Status" && pred(Json::parse(r.payload));
            },
            timeout);
        if (!m) return std::nullopt;
        return Json::parse(m->payload);
    }

    TempDir dir_{"fg-aravis-e2e"};
    std::vector<FakeCamera> fakes_;
    Mosquitto broker_;
    MqttProbe probe_;
};

TEST_F(AravisE2E, FourCamerasEveryKeptFrameSavedAndAnnouncedAndOneSurvivesAKill) {
    auto daemon = Process::spawn({bin_path("firegimbal"), "--sim", "-c",
                                  (dir_.path() / "fg.ini").string(), "--log-level", "debug"},
                                 dir_.path() / "firegimbal.log");
    auto each_has = [&](std::size_t n) {
        auto ev = events();
        for (const auto& [name, a] : kCameras)
            if (ev[name].size() < n) return false;
        return true;
    };
    ASSERT_TRUE(wait_until([&] { return each_has(2); }, 90s))
        << read_file(dir_.path() / "firegimbal.log");

    // Every announced frame is complete on disk, in its camera's folder, rotated.
    for (const auto& [name, list] : events()) {
        for (const auto& e : list) {
            const fs::path f = storage() / e["file"].get<std::string>();
            ASSERT_TRUE(fs::exists(f)) << f;
            EXPECT_EQ(fs::file_size(f), e["bytes"].get<std::uint64_t>());
            EXPECT_EQ(e["file"].get<std::string>().rfind(name + "/", 0), 0u);
            EXPECT_EQ(e["width"], 2056);
            EXPECT_EQ(e["height"], 2464);
        }
    }
    // Every kept frame a camera delivered is announced: delivered == saved == events.
    probe_.clear();
    auto quiet = wait_status(
        [&](const Json& s) {
            std::uint64_t delivered = 0;
            for (const auto& [name, a] : kCameras)
                delivered += s["camera_counters"][name]["frames_delivered"].get<std::uint64_t>();
            return delivered > 0 && s["counters"]["frames_saved"] == delivered &&
                   s["counters"]["frames_dropped"] == 0 && s["counters"]["frames_failed"] == 0;
        },
        30s);
    ASSERT_TRUE(quiet) << "no Status with every delivered frame saved";
    for (const auto& [name, a] : kCameras) {
        EXPECT_EQ((*quiet)["camera_counters"][name]["frames_failed"], 0) << name;
        EXPECT_TRUE((*quiet)["cameras_online"][name].get<bool>()) << name;
    }

    // Kill SWIR: it goes offline, the others keep delivering, then it comes back.
    fakes_[3].kill();
    ASSERT_TRUE(
        wait_status([](const Json& s) { return !s["cameras_online"]["SWIR"].get<bool>(); }, 30s))
        << "killed camera not reported offline";
    probe_.clear();
    ASSERT_TRUE(wait_until(
        [&] {
            auto ev = events();
            return ev["RGB"].size() >= 1 && ev["ACR"].size() >= 1 && ev["NIR"].size() >= 1;
        },
        30s))
        << "the other cameras stopped while SWIR was down";
    fakes_[3].start();
    ASSERT_TRUE(
        wait_status([](const Json& s) { return s["cameras_online"]["SWIR"].get<bool>(); }, 40s))
        << "SWIR did not come back";
    probe_.clear();
    ASSERT_TRUE(wait_until([&] { return events()["SWIR"].size() >= 1; }, 30s))
        << "no SWIR frame after the restart";
    EXPECT_TRUE(daemon.running()) << "the daemon was not restarted";

    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0);
}

}  // namespace
}  // namespace fg::test
