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
                                      {"NIR", {"4000.jxl", "5000.jxl"}}});
    EXPECT_EQ(plan.to_announce,
              (std::vector<UnannouncedFile>{{"RGB", 1001, "1001.jxl"}, {"RGB", 1003, "1003.jxl"}}));
    EXPECT_TRUE(plan.baselines.empty());
}

TEST(UnannouncedFiles, ACameraFolderTheJournalDoesNotKnowGetsABaselineNotAFlood) {
    const ReconcilePlan plan =
        plan_recovered_events(Marks{}, Listing{{"RGB", {"1.jxl", "30.jxl", "2.jxl"}}, {"NEW", {}}});
    EXPECT_TRUE(plan.to_announce.empty());
    EXPECT_EQ(plan.baselines, (Marks{{"NEW", 0}, {"RGB", 30}}));
}

TEST(UnannouncedFiles, OnlyNamesTheEncoderPoolWritesCount) {
    const ReconcilePlan plan = plan_recovered_events(
        Marks{{"RGB", 10}},
        Listing{{"RGB",
                 {".11.jxl.AbCdEf.tmp", "12.jpg", "x13.jxl", "014.jxl", "15.jxl.bak", ".jxl",
                  "-16.jxl", "99999999999999999999999.jxl", "17.jxl"}}});
    EXPECT_EQ(plan.to_announce, (std::vector<UnannouncedFile>{{"RGB", 17, "17.jxl"}}));
    EXPECT_EQ(saved_file_timestamp("1765572000123.jxl"), 1765572000123);
    EXPECT_EQ(saved_file_timestamp("0.jxl"), 0);
    EXPECT_EQ(saved_file_timestamp("1765572000123.jxl.tmp"), std::nullopt);
}

TEST(UnannouncedFiles, AWatermarkWithoutAFolderAnnouncesNothing) {
    const ReconcilePlan plan = plan_recovered_events(Marks{{"GONE", 5}}, Listing{});
    EXPECT_TRUE(plan.to_announce.empty());
    EXPECT_TRUE(plan.baselines.empty());
}

}  // namespace
}  // namespace fg
