// [delivery] (issue 14, core/config_keys_delivery.cpp): defaults, every value refused
// with what is allowed, and every key applied live.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

TEST(DeliveryConfig, TheDefaultIsNoDeliveryAndA640PxDistance2Qos0Preview) {
    const Config c = parse_config("", "config.ini", {});
    EXPECT_EQ(c.delivery.mode, DeliveryMode::EventsOnly);
    EXPECT_EQ(c.delivery.preview_px, 640);
    EXPECT_DOUBLE_EQ(c.delivery.preview_distance, 2.0);
    EXPECT_EQ(c.delivery.preview_qos, 0);
}

TEST(DeliveryConfig, PreviewModeAndItsSettingsAreRead) {
    const Config c = parse_config(
        "[delivery]\nmode = Preview\npreview_px = 320\npreview_distance = 3.5\npreview_qos = 1\n",
        "config.ini", {});
    EXPECT_EQ(c.delivery.mode, DeliveryMode::Preview);
    EXPECT_EQ(c.delivery.preview_px, 320);
    EXPECT_DOUBLE_EQ(c.delivery.preview_distance, 3.5);
    EXPECT_EQ(c.delivery.preview_qos, 1);
}

TEST(DeliveryConfig, FullModeAndItsChunkSizeAndRateCapAreRead) {
    const Config d = parse_config("", "config.ini", {});
    EXPECT_EQ(d.delivery.chunk_kb, 256);
    EXPECT_EQ(d.delivery.max_kbps, 0) << "no cap by default";
    const Config c =
        parse_config("[delivery]\nmode = full\nchunk_kb = 64\nmax_kbps = 512\n", "config.ini", {});
    EXPECT_EQ(c.delivery.mode, DeliveryMode::Full);
    EXPECT_EQ(c.delivery.chunk_kb, 64);
    EXPECT_EQ(c.delivery.max_kbps, 512);
}

TEST(DeliveryConfig, AChunkSizeOrRateCapOutsideItsRangeIsRefused) {
    EXPECT_THAT(error_of("[delivery]\nchunk_kb = 0\n"),
                HasSubstr("[delivery] chunk_kb = '0': must be an integer in [1, 65536]"));
    EXPECT_THAT(error_of("[delivery]\nmax_kbps = -1\n"),
                HasSubstr("[delivery] max_kbps = '-1': must be an integer in [0, 10000000]"));
}

TEST(DeliveryConfig, AnUnknownModeIsRefusedNamingTheAllowedValues) {
    EXPECT_EQ(error_of("[delivery]\nmode = thumbnails\n"),
              "config.ini:2: [delivery] mode = 'thumbnails': must be one of none, preview, full");
}

TEST(DeliveryConfig, APreviewSizeOutsideItsRangeIsRefused) {
    EXPECT_THAT(error_of("[delivery]\npreview_px = 16\n"),
                HasSubstr("[delivery] preview_px = '16': must be an integer in [32, 4096]"));
    EXPECT_THAT(error_of("[delivery]\npreview_px = 640.5\n"),
                HasSubstr("must be an integer in [32, 4096]"));
}

TEST(DeliveryConfig, ALosslessOrOutOfRangeDistanceIsRefused) {
    EXPECT_THAT(error_of("[delivery]\npreview_distance = 0\n"),
                HasSubstr("[delivery] preview_distance = '0': must be a number in [0.1, 25]"));
    EXPECT_THAT(error_of("[delivery]\npreview_distance = 26\n"),
                HasSubstr("must be a number in [0.1, 25]"));
}

TEST(DeliveryConfig, AQosOtherThanZeroOrOneIsRefused) {
    EXPECT_THAT(error_of("[delivery]\npreview_qos = 2\n"),
                HasSubstr("[delivery] preview_qos = '2': must be one of 0, 1"));
}

TEST(DeliveryConfig, EveryDeliveryKeyChangesLiveOnReload) {
    const Config a = parse_config("", "t.ini", {});
    const Config b = parse_config(
        "[delivery]\nmode = preview\npreview_px = 320\npreview_distance = 3\npreview_qos = 1\n"
        "chunk_kb = 16\nmax_kbps = 100\n",
        "t.ini", {});
    const ReloadPlan p = plan_reload(a, b);
    EXPECT_EQ(p.live, (std::vector<std::string>{"delivery.mode", "delivery.preview_px",
                                                "delivery.preview_distance", "delivery.preview_qos",
                                                "delivery.chunk_kb", "delivery.max_kbps"}));
    EXPECT_TRUE(p.restart_needed.empty());
    EXPECT_EQ(merge_live(a, b).delivery.mode, DeliveryMode::Preview);
}

}  // namespace
}  // namespace fg
