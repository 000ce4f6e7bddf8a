// Black-box: [delivery] mode = preview (issue 14 item 1) on the real `firegimbal --sim`
// against a real mosquitto. Every CamEvent marked "preview": true has its preview on
// Preview/<camera>, named by the CamEvent's id, that the real decoder (djxl) decodes at
// the configured long side with the saved file's aspect ratio and rotation; Status
// counts them. With the default mode = none nothing is published there and CamEvents
// carry no "preview" field.

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <map>
#include <vector>

#include "core/preview_message.hpp"
#include "tests/support/djxl.hpp"
#include "tests/support/tower_under_test.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;

constexpr long long kWidth = 1024;  // sensor size: the preview shrinks it
constexpr long long kHeight = 768;
constexpr long long kPreviewPx = 320;
constexpr int kEventsPerCamera = 3;

bool is_preview(const Received& r) {
    return r.topic.starts_with(topic("Preview/"));
}

class PreviewE2E : public TowerTest {
  protected:
    PreviewE2E() : TowerTest(Options{.dir_prefix = "fg-e2e-preview"}) {}

    // RGB8 turned 90 degrees CCW (the default) and Mono8 unrotated: both orientations.
    void use_cameras() {
        tower_.config().cameras({"RGB", "NIR"}, static_cast<int>(kWidth),
                                static_cast<int>(kHeight));
        tower_.config().set("camera.NIR", "rotate", "none");
        tower_.config().set("capture", "interval_s", 0.5);
    }

    // The first kEventsPerCamera CamEvents of every camera (fails when they do not come).
    std::vector<Json> first_events() {
        for (const char* cam : {"RGB", "NIR"}) {
            // The probe checks each message once, under its lock: count here, never
            // call the probe from inside the predicate.
            int n = 0;
            const bool enough = wait_event(probe_, [&](const Json& j) {
                                    return j.at("camera") == cam && ++n >= kEventsPerCamera;
                                }).has_value();
            EXPECT_TRUE(enough) << "fewer than " << kEventsPerCamera << " CamEvents for " << cam
                                << "\n"
                                << tower_.log();
        }
        return events(probe_);
    }
};

// The decoded preview of `event`, checked against its header and the event's size.
void expect_preview_of(const Json& event, const Received& msg, const std::filesystem::path& dir) {
    SCOPED_TRACE(event.dump());
    EXPECT_EQ(msg.topic, topic("Preview/" + event.at("camera").get<std::string>()));
    EXPECT_FALSE(msg.retained);
    std::string error;
    const auto parsed = parse_preview_payload(msg.payload, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->header.timestamp, event.at("timestamp").get<UnixMs>());
    const std::vector<std::uint8_t> jxl(parsed->jxl.begin(), parsed->jxl.end());
    const int channels = event.at("camera") == "RGB" ? 3 : 1;
    const Pnm img = djxl_decode(jxl, dir, channels);
    EXPECT_EQ(img.width, parsed->header.width);
    EXPECT_EQ(img.height, parsed->header.height);
    EXPECT_EQ(std::max(img.width, img.height), static_cast<std::uint32_t>(kPreviewPx));
    // Same orientation and aspect as the saved file (CamEvent width/height are displayed).
    const auto ew = event.at("width").get<long long>(), eh = event.at("height").get<long long>();
    EXPECT_EQ(img.width > img.height, ew > eh);
    EXPECT_LE(std::llabs(img.width * eh - img.height * ew), std::max(ew, eh))
        << img.width << "x" << img.height << " is not the aspect of " << ew << "x" << eh;
}

TEST_F(PreviewE2E, EveryCamEventMarkedPreviewHasAPreviewOfTheConfiguredSizeAndItsRotation) {
    use_cameras();
    tower_.config()
        .set("delivery", "mode", "preview")
        .set("delivery", "preview_px", kPreviewPx)
        .set("delivery", "preview_qos", 1LL);  // QoS 1 end to end: the test may count on it
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const std::vector<Json> evs = first_events();
    ASSERT_GE(evs.size(), 2u * kEventsPerCamera);
    std::map<std::string, int> checked;
    for (const Json& e : evs) {
        ASSERT_EQ(e.value("preview", false), true) << "a CamEvent without preview: " << e;
        const std::string id = e.at("id");
        const auto msg = probe_.wait_for(
            [&](const Received& r) {
                std::string err;
                const auto p = is_preview(r) ? parse_preview_payload(r.payload, err) : std::nullopt;
                return p && p->header.id == id;
            },
            10s);
        ASSERT_TRUE(msg) << "no preview for " << id << "\n" << tower_.log();
        expect_preview_of(e, *msg, dir_.path());
        ++checked[e.at("camera")];
    }
    EXPECT_GE(checked["RGB"], kEventsPerCamera);
    EXPECT_GE(checked["NIR"], kEventsPerCamera);
    const auto s = wait_status(
        probe_, [&](const Json& j) { return j.at("counters").at("previews_sent") >= evs.size(); });
    ASSERT_TRUE(s) << "Status never counted " << evs.size() << " previews sent";
    EXPECT_EQ(s->at("counters").at("previews_failed"), 0);
    tower_.stop();
}

TEST_F(PreviewE2E, WithModeNoneNoPreviewIsPublishedAndCamEventsHaveNoPreviewField) {
    use_cameras();
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const std::vector<Json> evs = first_events();
    ASSERT_GE(evs.size(), 2u * kEventsPerCamera);
    std::vector<Received> seen = probe_.messages();
    // A Status after the events were published: every preview would have been sent first.
    const Json status = fresh_status();
    const std::vector<Received> later = probe_.messages();
    seen.insert(seen.end(), later.begin(), later.end());
    ASSERT_GE(seen.size(), evs.size());
    for (const Json& e : evs)
        EXPECT_FALSE(e.contains("preview")) << e;
    for (const Received& r : seen)
        EXPECT_FALSE(is_preview(r)) << "published on " << r.topic;
    EXPECT_EQ(status.at("counters").at("previews_sent"), 0);
    EXPECT_EQ(status.at("counters").at("previews_failed"), 0);
    tower_.stop();
}

TEST_F(PreviewE2E, ASighupTurnsPreviewModeOnWithoutARestart) {
    use_cameras();
    tower_.start();
    ASSERT_TRUE(wait_online(probe_, 15s)) << tower_.log();
    const auto before = wait_event(probe_, [](const Json&) { return true; });
    ASSERT_TRUE(before) << tower_.log();
    EXPECT_FALSE(before->contains("preview"));

    tower_.config().set("delivery", "mode", "preview").set("delivery", "preview_px", kPreviewPx);
    write_file(tower_.config_path(), tower_.config().ini());
    probe_.clear();
    tower_.process().signal(SIGHUP);
    const auto with = wait_event(probe_, [](const Json& e) { return e.value("preview", false); });
    ASSERT_TRUE(with) << "no CamEvent with a preview after the reload\n" << tower_.log();
    const std::string id = with->at("id");
    const auto msg = probe_.wait_for(
        [&](const Received& r) {
            std::string err;
            const auto p = is_preview(r) ? parse_preview_payload(r.payload, err) : std::nullopt;
            return p && p->header.id == id;
        },
        10s);
    ASSERT_TRUE(msg) << "no preview for " << id;
    expect_preview_of(*with, *msg, dir_.path());
    const auto s =
        wait_status(probe_, [](const Json& j) { return j.at("reload").at("reloads") == 1; });
    ASSERT_TRUE(s);
    EXPECT_EQ(s->at("reload").at("restart_needed"), Json::array());
    tower_.stop();
}

}  // namespace
}  // namespace fg::test
