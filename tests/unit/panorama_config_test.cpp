// [delivery] panorama, panorama_height, panorama_keep (issue 14 part 2,
// docs/delivery.md "Panorama"): defaults, ranges, live on reload; a camera named
// `panorama` is refused; only a headings plan gives the panorama its stops.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/panorama_settings.hpp"
#include "core/config_check.hpp"
#include "core/config_parser.hpp"
#include "core/config_reload.hpp"

namespace fg {
namespace {

using ::testing::HasSubstr;

std::string error_of(std::string_view text) {
    try {
        parse_config(text, "config.ini", {});
    } catch (const ConfigError& e) {
        return e.what();
    }
    return "<no error>";
}

TEST(PanoramaConfig, ThePanoramaIsOnByDefaultAt256PxKeeping48PerCamera) {
    const Config c = parse_config("", "config.ini", {});
    EXPECT_TRUE(c.delivery.panorama);
    EXPECT_EQ(c.delivery.panorama_height, 256);
    EXPECT_EQ(c.delivery.panorama_keep, 48);
    const Config off = parse_config(
        "[delivery]\npanorama = false\npanorama_height = 32\npanorama_keep = 1\n", "c.ini", {});
    EXPECT_FALSE(off.delivery.panorama);
    EXPECT_EQ(off.delivery.panorama_height, 32);
    EXPECT_EQ(off.delivery.panorama_keep, 1);
}

TEST(PanoramaConfig, ValuesOutsideTheirRangeAreRefusedNamingWhatIsAllowed) {
    EXPECT_THAT(error_of("[delivery]\npanorama = maybe\n"),
                HasSubstr("[delivery] panorama = 'maybe': must be one of true, false"));
    EXPECT_THAT(error_of("[delivery]\npanorama_height = 31\n"),
                HasSubstr("[delivery] panorama_height = '31': must be an integer in [32, 2048]"));
    EXPECT_THAT(error_of("[delivery]\npanorama_height = 2049\n"),
                HasSubstr("must be an integer in [32, 2048]"));
    EXPECT_THAT(error_of("[delivery]\npanorama_keep = 0\n"),
                HasSubstr("[delivery] panorama_keep = '0': must be an integer in [1, 100000]"));
}

TEST(PanoramaConfig, EveryPanoramaKeyChangesLiveOnReload) {
    const Config a = parse_config("", "t.ini", {});
    const Config b = parse_config(
        "[delivery]\npanorama = false\npanorama_height = 128\npanorama_keep = 5\n", "t.ini", {});
    const ReloadPlan p = plan_reload(a, b);
    EXPECT_EQ(p.live, (std::vector<std::string>{"delivery.panorama", "delivery.panorama_height",
                                                "delivery.panorama_keep"}));
    EXPECT_TRUE(p.restart_needed.empty());
}

TEST(PanoramaConfig, ACameraNamedPanoramaInAnyCaseIsRefusedBecauseItsFolderIsTaken) {
    EXPECT_EQ(error_of("[camera.panorama]\nbackend = sim\n"),
              "config.ini:1: camera name 'panorama' is reserved: <root>/panorama/ holds the "
              "panoramas (docs/delivery.md); choose another name");
    EXPECT_THAT(error_of("[camera.Panorama]\nbackend = sim\n"),
                HasSubstr("camera name 'Panorama' is reserved"));
    const Config ok = parse_config("[camera.panoramic]\nbackend = sim\n", "c.ini", {});
    EXPECT_TRUE(config_problems(ok, RunContext{.sim = true}).empty());
}

TEST(PanoramaConfig, OnlyAHeadingsPlanGivesThePanoramaItsStops) {
    const Config firmware = parse_config("", "c.ini", {});
    EXPECT_TRUE(panorama_settings(firmware).stops.empty());
    const Config headings = parse_config(
        "[sweep]\nplan = headings\nstart_deg = 350\nstep_deg = 30\ncount = 3\n"
        "[delivery]\npanorama_height = 100\npanorama_keep = 7\n",
        "c.ini", {});
    const PanoramaSettings s = panorama_settings(headings);
    EXPECT_EQ(s.stops, (std::vector<double>{350, 20, 50}));
    EXPECT_EQ(s.tile_height, 100u);
    EXPECT_EQ(s.keep, 7u);
    EXPECT_TRUE(s.enabled);
}

}  // namespace
}  // namespace fg
