// Start-up reconcile planning (core/unannounced_files.hpp): which saved files
// get a recovered CamEvent, given the journal's per-camera watermarks.

#include "core/unannounced_files.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

using Listing = std::map<std::string, std::vector<std::string>>;
using Marks = std::map<std::string, UnixMs>;

TEST(UnannouncedFiles, OnlyFilesNewerThanTheCamerasWatermarkAreAnnouncedOldestFirst) {
    const ReconcilePlan plan =
        plan_recovered_events(Marks{{"RGB", 1000}, {"NIR", 5000}},
                              Listing{{"RGB", {"1003.jxl", "999.jxl", "1000.jxl", "1001.jxl"}},
                                      {"NIR", {"4000.jxl", "5000.jxl"}}},
                              {"RGB", "NIR"});
    EXPECT_EQ(plan.to_announce,
              (std::vector<UnannouncedFile>{{"RGB", 1001, "1001.jxl"}, {"RGB", 1003, "1003.jxl"}}));
    EXPECT_TRUE(plan.baselines.empty());
}

TEST(UnannouncedFiles, ACameraFolderTheJournalDoesNotKnowGetsABaselineNotAFlood) {
    const ReconcilePlan plan = plan_recovered_events(
        Marks{}, Listing{{"RGB", {"1.jxl", "30.jxl", "2.jxl"}}, {"NEW", {}}}, {"RGB", "NEW"});
    EXPECT_TRUE(plan.to_announce.empty());
    EXPECT_EQ(plan.baselines, (Marks{{"NEW", 0}, {"RGB", 30}}));
}

TEST(UnannouncedFiles, OnlyNamesTheEncoderPoolWritesCount) {
    const ReconcilePlan plan = plan_recovered_events(
        Marks{{"RGB", 10}},
        Listing{{"RGB",
                 {".11.jxl.AbCdEf.tmp", "12.jpg", "x13.jxl", "014.jxl", "15.jxl.bak", ".jxl",
                  "-16.jxl", "99999999999999999999999.jxl", "17.jxl"}}},
        {"RGB"});
    EXPECT_EQ(plan.to_announce, (std::vector<UnannouncedFile>{{"RGB", 17, "17.jxl"}}));
    EXPECT_EQ(saved_file_timestamp("1765572000123.jxl"), 1765572000123);
    EXPECT_EQ(saved_file_timestamp("0.jxl"), 0);
    EXPECT_EQ(saved_file_timestamp("1765572000123.jxl.tmp"), std::nullopt);
}

TEST(UnannouncedFiles, AWatermarkWithoutAFolderAnnouncesNothing) {
    const ReconcilePlan plan = plan_recovered_events(Marks{{"GONE", 5}}, Listing{}, {"GONE"});
    EXPECT_TRUE(plan.to_announce.empty());
    EXPECT_TRUE(plan.baselines.empty());
}

// A new camera's first image is renamed before its CamEvent is journaled: a crash in
// between must find a watermark (0) at the next start, not a folder to take as an archive.
TEST(UnannouncedFiles, AConfiguredCameraWithoutAFolderOrAWatermarkGetsTheBaselineZero) {
    const ReconcilePlan first =
        plan_recovered_events(Marks{{"RGB", 7}}, Listing{{"RGB", {}}}, {"RGB", "NIR"});
    EXPECT_EQ(first.baselines, (Marks{{"NIR", 0}}));
    EXPECT_TRUE(first.to_announce.empty());

    const ReconcilePlan after_crash = plan_recovered_events(
        Marks{{"RGB", 7}, {"NIR", 0}}, Listing{{"RGB", {}}, {"NIR", {"40.jxl"}}}, {"RGB", "NIR"});
    EXPECT_EQ(after_crash.to_announce, (std::vector<UnannouncedFile>{{"NIR", 40, "40.jxl"}}));
    EXPECT_TRUE(after_crash.baselines.empty());
}

TEST(UnannouncedFiles, AFolderOfACameraNoLongerConfiguredStillGetsABaseline) {
    const ReconcilePlan plan = plan_recovered_events(Marks{}, Listing{{"OLD", {"3.jxl"}}}, {});
    EXPECT_EQ(plan.baselines, (Marks{{"OLD", 3}}));
}

}  // namespace
}  // namespace fg
