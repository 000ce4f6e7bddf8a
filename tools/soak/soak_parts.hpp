#pragma once
// fg-soak: the parts of one soak (SoakRun::Parts), shared by soak_run.cpp (the run, the
// pump, the report) and soak_faults.cpp (the injections). Private to fg-soak.
//
// The serial device: the in-process simulator's pty behind the link <dir>/tty ([sim]
// link), which the daemon opens, so serial_removed can take the pty away and re-create it
// at the same path (`unplug on|off`).
// The filesystem: a private tmpfs mounted at <dir>/disk; the image root is the folder
// <dir>/disk/images on it, one level below the mount point, so the root_deleted fault can
// take the root itself and the storage_readonly fault can mount its read-only view on
// the root alone (the ballast and the deleted roots stay outside it).
// The broker: logins only (no anonymous access), the tower as user T01 with the
// password in <dir>/tower.pw, the soak's subscriber as its own user, so the
// credentials_revoked fault can refuse the tower and keep the subscriber.
//
// The GigE camera (camera_killed, camera_lossy or camera_absent_start enabled):
// arv-fake-gv-camera-0.8 on 127.0.0.2, inside the private network namespace fg-soak enters at start
// (main.cpp), so no Aravis packet leaves it; the daemon opens it by address (no discovery).
//
// Threads: the driver's thread only.

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>

#include "tests/support/fake_camera.hpp"
#include "tests/support/mosquitto.hpp"
#include "tests/support/private_tmpfs.hpp"
#include "tests/support/process.hpp"
#include "tests/support/tower_config.hpp"
#include "tools/soak/broker_gate.hpp"
#include "tools/soak/image_ledger.hpp"
#include "tools/soak/read_only_view.hpp"
#include "tools/soak/soak_options.hpp"
#include "tools/soak/soak_run.hpp"
#include "tools/soak/soak_subscriber.hpp"
#include "tools/soak/soak_tower.hpp"

namespace fg::soak {

inline constexpr const char* kTower = "T01";
inline constexpr const char* kTowerPassword = "tower-pw";
inline constexpr const char* kRevokedPassword = "changed-by-the-operator";
inline constexpr const char* kStationUser = "fg-soak-station";
inline constexpr const char* kStationPassword = "station-pw";
inline constexpr const char* kGigeCamera = "GIGE";
inline constexpr const char* kGigeAddress = "127.0.0.2";  // in fg-soak's network namespace
inline constexpr int kKeepaliveS = 5;  // the smallest [mqtt] keepalive_s: a freeze is seen soonest
// How long the daemon may take to show a fault it must report (a Status a second).
inline constexpr std::chrono::milliseconds kNoticeTimeout{30000};
// [homing] wait_s of the soak's tower: term_homing's SIGTERM lands in this wait.
inline constexpr long long kHomingWaitS = 30;
// camera_lossy: the fake camera's -r, stream packets lost per thousand.
inline constexpr int kLostPerThousand = 100;

/// The broker's password file with both logins; returns its path.
std::filesystem::path write_passwords(const std::filesystem::path& dir);
std::vector<std::string> camera_names(int n);
UnixMs wall_ms();
/// One line of the soak's progress on stdout.
void say(const std::string& line);

struct SoakRun::Parts {
    fg::test::TempDir dir{"fg-soak"};
    std::filesystem::path passwords = write_passwords(dir.path());
    fg::test::Tmpfs disk;
    std::filesystem::path root = disk.path() / "images";
    fg::test::Mosquitto broker;
    BrokerGate gate;
    SoakSubscriber subscriber;
    SoakTower tower;
    ImageLedger ledger;
    ReadOnlyView read_only{root};
    std::optional<fg::test::FakeCamera> gige;  ///< with a GigE fault only (wants_gige)

    Parts(const SoakOptions& o, std::chrono::steady_clock::time_point epoch)
        : disk(dir.path() / "disk", o.tmpfs_mib << 20),
          broker(fg::test::Mosquitto::Options{
              .persistence = false,
              .allow_anonymous = false,
              .extra_config = {"password_file " + passwords.string()}}),
          gate((broker.start(), broker.port())),
          subscriber(broker.uri(), kTower, epoch, kStationUser, kStationPassword),
          tower(dir.path(), ini(o)),
          ledger(disk.path(), root, kTower) {
        std::filesystem::create_directories(root);
        if (wants_gige(o)) {
            gige.emplace(kGigeAddress, "FG-SOAK-GIGE", fg::test::project_genicam(),
                         dir.path() / "fake-gige.log");
            gige->start();  // before the daemon, so its first open finds it
        }
    }

    /// The daemon's serial device: the in-process simulator's link to its pty.
    std::filesystem::path serial_link() const { return dir.path() / "tty"; }

    std::string ini(const SoakOptions& o) const {
        const std::filesystem::path pw = dir.path() / "tower.pw";
        fg::test::write_file(pw, std::string(kTowerPassword) + "\n");
        auto c = fg::test::TowerConfig::simulated(root,
                                                  "tcp://127.0.0.1:" + std::to_string(gate.port()));
        c.cameras(camera_names(o.cameras), 160, 120);
        c.set("mqtt", "keepalive_s", static_cast<long long>(kKeepaliveS));
        c.set("homing", "wait_s", kHomingWaitS);
        c.set("mqtt", "username", kTower);
        c.set("mqtt", "password_file", pw.string());
        c.set("sim", "control_fifo", (dir.path() / "control").string());
        c.set("sim", "link", serial_link().string());  // serial_removed re-creates it here
        if (wants_gige(o)) {  // a 320 x 240 region of the fake's 2464 x 2056 sensor
            const std::string s = std::string("camera.") + kGigeCamera;
            c.set(s, "backend", "aravis").set(s, "device_id", kGigeAddress);
            c.set(s, "pixel_format", "Mono8").set(s, "width", 320LL).set(s, "height", 240LL);
            c.set(s, "packet_size", 8000LL).set(s, "reopen_max_s", 1LL);
        }
        return c.ini();
    }
};

}  // namespace fg::soak
