// Black-box: `firegimbal --sim --display`. On a private Xvfb display the
// window opens and shows the frames (a screenshot taken with xwd has picture
// content where xwininfo says the window is); with no display the daemon logs
// a clear error and keeps capturing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

#include "tests/support/scoped_env.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

const std::vector<std::string> kCameras = {"RGB", "ACR", "NIR"};

struct Region {
    int x = 0, y = 0, width = 0, height = 0;
};

// A screenshot as 24-bit values (xwd's ZPixmap, 3 or 4 bytes per pixel).
struct Screenshot {
    int width = 0, height = 0;
    std::vector<std::uint32_t> pixels;
    std::uint32_t at(int x, int y) const { return pixels[static_cast<std::size_t>(y * width + x)]; }
};

std::uint32_t be32(const std::string& s, std::size_t at) {
    std::uint32_t v = 0;
    for (std::size_t i = 0; i < 4; ++i)
        v = (v << 8) | static_cast<std::uint8_t>(s[at + i]);
    return v;
}

// XWD file: 25 big-endian CARD32 header fields, the window name, ncolors 12-byte
// colour entries, then bytes_per_line * height bytes of pixels.
std::optional<Screenshot> parse_xwd(const std::string& f) {
    if (f.size() < 100) return std::nullopt;
    auto field = [&](int i) { return be32(f, static_cast<std::size_t>(i) * 4); };
    const std::uint32_t header = field(0), bpp = field(11), bpl = field(12), ncolors = field(19);
    if (field(2) != 2 || (bpp != 24 && bpp != 32)) return std::nullopt;  // ZPixmap only
    const std::size_t bytes_pp = bpp / 8;
    Screenshot s;
    s.width = static_cast<int>(field(4));
    s.height = static_cast<int>(field(5));
    const bool msb_first = field(7) == 1;
    const std::size_t data = header + ncolors * 12;
    if (f.size() < data + static_cast<std::size_t>(bpl) * s.height) return std::nullopt;
    for (int y = 0; y < s.height; ++y) {
        for (int x = 0; x < s.width; ++x) {
            const std::size_t at = data + static_cast<std::size_t>(y) * bpl + x * bytes_pp;
            std::uint32_t v = 0;
            for (std::size_t i = 0; i < bytes_pp; ++i) {
                const std::size_t byte = msb_first ? at + i : at + bytes_pp - 1 - i;
                v = (v << 8) | static_cast<std::uint8_t>(f[byte]);
            }
            s.pixels.push_back(v & 0xffffffu);
        }
    }
    return s;
}

// A private X server: Xvfb on a display number no one else uses, black root window.
class Xvfb {
  public:
    explicit Xvfb(const fs::path& dir) {
        for (int n = 90 + getpid() % 300;; ++n) {
            if (fs::exists("/tmp/.X11-unix/X" + std::to_string(n)) ||
                fs::exists("/tmp/.X" + std::to_string(n) + "-lock")) {
                continue;
            }
            display_ = ":" + std::to_string(n);
            socket_ = "/tmp/.X11-unix/X" + std::to_string(n);
            break;
        }
        process_ = Process::spawn(
            {"/usr/bin/Xvfb", display_, "-screen", "0", "1024x768x24", "-br", "-nolisten", "tcp"},
            dir / "xvfb.log");
        if (!wait_until([&] { return fs::exists(socket_); }, 10s)) {
            throw std::runtime_error("Xvfb " + display_ +
                                     " did not start: " + read_file(dir / "xvfb.log"));
        }
    }
    // SIGTERM, not the Process's SIGKILL: Xvfb then removes its socket and lock file.
    ~Xvfb() {
        process_.signal(SIGTERM);
        process_.wait_exit(5s);
    }
    Xvfb(const Xvfb&) = delete;
    Xvfb& operator=(const Xvfb&) = delete;
    const std::string& display() const { return display_; }

  private:
    std::string display_, socket_;
    Process process_;
};

// Runs a tool, returns its output when it exits 0.
std::optional<std::string> run(const std::vector<std::string>& argv, const fs::path& out) {
    std::error_code ec;
    fs::remove(out, ec);
    auto p = Process::spawn(argv, out);
    if (p.wait_exit(10s) != 0) return std::nullopt;
    return read_file(out);
}

std::optional<Region> window_region(const std::string& display, const fs::path& dir) {
    const auto info = run({"/usr/bin/xwininfo", "-display", display, "-name", "firegimbal"},
                          dir / "xwininfo.txt");
    if (!info) return std::nullopt;
    auto number = [&](const std::string& label) {
        std::smatch m;
        const std::regex re(label + R"(:\s+(-?\d+))");
        return std::regex_search(*info, m, re) ? std::stoi(m[1]) : -1;
    };
    Region r{number("Absolute upper-left X"), number("Absolute upper-left Y"), number("Width"),
             number("Height")};
    if (r.x < 0 || r.y < 0 || r.width <= 1 || r.height <= 1) return std::nullopt;
    return r;
}

struct RegionStats {
    double lit_fraction = 0;  ///< pixels that are not black
    std::size_t colours = 0;  ///< distinct values
};

RegionStats stats(const Screenshot& s, const Region& r) {
    std::set<std::uint32_t> colours;
    std::size_t lit = 0, total = 0;
    for (int y = r.y; y < std::min(s.height, r.y + r.height); ++y) {
        for (int x = r.x; x < std::min(s.width, r.x + r.width); ++x, ++total) {
            const std::uint32_t v = s.at(x, y);
            lit += v != 0;
            colours.insert(v);
        }
    }
    return {total ? static_cast<double>(lit) / static_cast<double>(total) : 0.0, colours.size()};
}

class DisplayE2E : public TowerTest {
  protected:
    DisplayE2E() : TowerTest(Options{.dir_prefix = "fg-display"}) {}

    void SetUp() override {
        TowerTest::SetUp();
        tower_.config()
            .set("capture", "settle_frames", 1LL)
            .set("capture", "trigger_spacing_ms", 100LL)
            .cameras(kCameras, 320, 240);
    }

    Process& start_daemon() { return tower_.start(TowerUnderTest::Launch().with({"--display"})); }
    std::string log() const { return tower_.log(); }

    // Waits until every camera has announced at least `per_camera` frames.
    bool wait_events(std::size_t per_camera) {
        std::map<std::string, std::size_t> count;
        auto m = probe_.wait_for(
            [&](const Received& r) {
                if (r.topic != topic("CamEvent")) return false;
                const auto j = json_of(r);
                if (j) ++count[j->at("camera").get<std::string>()];
                for (const auto& cam : kCameras) {
                    if (count[cam] < per_camera) return false;
                }
                return true;
            },
            40s);
        return m.has_value();
    }

    ScopedEnv display_{"DISPLAY"};
};

TEST_F(DisplayE2E, WindowShowsTheFramesOnXvfb) {
    Xvfb x(dir_.path());
    display_.set(x.display());
    auto& daemon = start_daemon();
    ASSERT_TRUE(wait_events(2)) << log();

    // Three 320x240 cameras, stored rotated: 240x320 tiles in a 2x2 grid. The window can be
    // shown before the last camera's first frame has grown it to the grid: wait for both.
    std::optional<Region> region;
    std::optional<Screenshot> shot;
    RegionStats in_window;
    const bool drawn = wait_until(
        [&] {
            region = window_region(x.display(), dir_.path());
            if (!region) return false;
            const auto xwd = run({"/usr/bin/xwd", "-root", "-silent", "-display", x.display()},
                                 dir_.path() / "screen.xwd");
            if (!xwd || !(shot = parse_xwd(*xwd))) return false;
            in_window = stats(*shot, *region);
            return in_window.lit_fraction > 0.5 && in_window.colours > 100 &&
                   region->width >= 2 * 240 && region->height >= 2 * 320;
        },
        20s);
    ASSERT_TRUE(region) << "no window named firegimbal\n" << log();
    ASSERT_TRUE(shot) << "xwd gave no usable screenshot";
    EXPECT_TRUE(drawn) << "window " << region->width << "x" << region->height << " at " << region->x
                       << "," << region->y << ": " << in_window.lit_fraction * 100 << "% lit, "
                       << in_window.colours << " colours\n"
                       << log();
    EXPECT_GE(region->width, 2 * 240);
    EXPECT_GE(region->height, 2 * 320);
    // Outside the window the root stays black (-br): the content is the window's.
    const Region outside{region->x + region->width, 0, shot->width - region->x - region->width,
                         shot->height};
    if (outside.width > 0) {
        EXPECT_LT(stats(*shot, outside).lit_fraction, 0.01);
    }
    EXPECT_NE(log().find("display: window 'firegimbal' open"), std::string::npos) << log();

    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0) << log();
}

TEST_F(DisplayE2E, WithoutADisplayItLogsAndKeepsCapturing) {
    display_.set(std::nullopt);
    auto& daemon = start_daemon();
    ASSERT_TRUE(wait_events(2)) << log();
    const std::string text = log();
    EXPECT_NE(text.find("display: no X display: DISPLAY is not set"), std::string::npos) << text;
    EXPECT_NE(text.find("--display is off, capturing goes on"), std::string::npos) << text;
    ASSERT_TRUE(daemon.running()) << text;
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0) << log();
}

TEST_F(DisplayE2E, AnUnreachableDisplayIsNamedInTheError) {
    display_.set(":4711");
    auto& daemon = start_daemon();
    ASSERT_TRUE(wait_events(1)) << log();
    const std::string text = log();
    EXPECT_NE(text.find("display: cannot open X display ':4711'"), std::string::npos) << text;
    daemon.signal(SIGTERM);
    EXPECT_EQ(daemon.wait_exit(20s), 0) << log();
}

}  // namespace
}  // namespace fg::test
