// Retention planning (core/retention_policy.hpp) on plain data: which images go,
// in which order, and what is never deleted.

#include "core/retention_policy.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace fg {
namespace {

constexpr std::uint64_t kMb = 1024 * 1024;
constexpr std::int64_t kDay = 24LL * 3600 * 1000;

ImageIndex index_of(const std::vector<std::tuple<std::string, UnixMs, std::uint64_t, bool>>& v) {
    ImageIndex index;
    for (const auto& [camera, ts, bytes, undelivered] : v)
        index.add({ts, camera}, {bytes, undelivered});
    return index;
}

std::vector<std::string> files(const RetentionPlan& plan) {
    std::vector<std::string> out;
    for (const auto& d : plan.deletions)
        out.push_back(d.key.relative_path());
    return out;
}

RetentionState used(const ImageIndex& index, std::uint64_t incoming = 0) {
    return {index.total_bytes(), std::nullopt, 0, incoming};
}

TEST(RetentionPolicy, WithinEveryLimitNothingIsDeleted) {
    const auto index = index_of({{"RGB", 1, kMb, false}, {"RGB", 2, kMb, false}});
    const auto plan = plan_retention(index, {3 * kMb, kMb, 0}, {2 * kMb, 10 * kMb, 5, 0});
    EXPECT_TRUE(plan.deletions.empty());
    EXPECT_EQ(plan.short_by, 0u);
}

TEST(RetentionPolicy, OverMaxTotalTheOldestGoFirstAcrossCameras) {
    const auto index = index_of({{"RGB", 10, kMb, false},
                                 {"NIR", 5, kMb, false},
                                 {"RGB", 20, kMb, false},
                                 {"NIR", 15, kMb, false},
                                 {"RGB", 30, kMb, false},
                                 {"NIR", 25, kMb, false}});
    const auto plan = plan_retention(index, {4 * kMb, 0, 0}, used(index));
    EXPECT_EQ(files(plan), (std::vector<std::string>{"NIR/5.jxl", "RGB/10.jxl"}));
    EXPECT_EQ(plan.bytes, 2 * kMb);
}

TEST(RetentionPolicy, BeforeAWriteRoomIsMadeForTheIncomingBytes) {
    const auto index =
        index_of({{"RGB", 1, kMb, false}, {"RGB", 2, kMb, false}, {"RGB", 3, kMb, false}});
    const auto plan = plan_retention(index, {3 * kMb, 0, 0}, used(index, kMb));
    EXPECT_EQ(files(plan), (std::vector<std::string>{"RGB/1.jxl"}));
}

TEST(RetentionPolicy, BelowMinFreeTheOldestGoUntilTheFreeSpaceIsBack) {
    const auto index = index_of({{"RGB", 1, kMb, false},
                                 {"RGB", 2, kMb, false},
                                 {"RGB", 3, kMb, false},
                                 {"RGB", 4, kMb, false}});
    // 0.5 MB free, 2 MB wanted free plus a 0.5 MB write: 2 MB to free.
    const auto plan = plan_retention(index, {0, 2 * kMb, 0}, {4 * kMb, kMb / 2, 0, kMb / 2});
    EXPECT_EQ(files(plan), (std::vector<std::string>{"RGB/1.jxl", "RGB/2.jxl"}));
}

TEST(RetentionPolicy, UnknownFreeSpaceIsNotAReasonToDelete) {
    const auto index = index_of({{"RGB", 1, kMb, false}, {"RGB", 2, kMb, false}});
    EXPECT_TRUE(plan_retention(index, {0, 2 * kMb, 0}, used(index)).deletions.empty());
}

TEST(RetentionPolicy, UndeliveredImagesGoOnlyWhenNothingElseIsLeftAndAreCounted) {
    const auto index = index_of({{"RGB", 1, kMb, true},
                                 {"RGB", 2, kMb, false},
                                 {"NIR", 3, kMb, true},
                                 {"RGB", 4, kMb, false},
                                 {"RGB", 9, kMb, true},
                                 {"NIR", 9, kMb, true}});
    const auto some = plan_retention(index, {5 * kMb, 0, 0}, used(index));
    EXPECT_EQ(files(some), (std::vector<std::string>{"RGB/2.jxl"}));
    EXPECT_EQ(some.undelivered, 0u);

    const auto more = plan_retention(index, {2 * kMb, 0, 0}, used(index));
    EXPECT_EQ(files(more),
              (std::vector<std::string>{"RGB/2.jxl", "RGB/4.jxl", "RGB/1.jxl", "NIR/3.jxl"}));
    EXPECT_EQ(more.undelivered, 2u);
}

TEST(RetentionPolicy, TheNewestImageOfEachCameraIsNeverDeletedEvenWhenShortOfSpace) {
    const auto index =
        index_of({{"RGB", 1, kMb, false}, {"RGB", 2, kMb, false}, {"NIR", 3, kMb, false}});
    const auto plan = plan_retention(index, {kMb, 0, 0}, used(index));
    EXPECT_EQ(files(plan), (std::vector<std::string>{"RGB/1.jxl"}));
    EXPECT_EQ(plan.short_by, kMb) << "RGB/2 and NIR/3 stay: the limit cannot be met";
}

TEST(RetentionPolicy, OldImagesGoByAgeExceptEachCamerasNewestAndTheUndelivered) {
    const UnixMs now = 100 * kDay;
    const auto index = index_of({{"RGB", now - 9 * kDay, 10, false},
                                 {"RGB", now - 8 * kDay, 10, true},
                                 {"RGB", now - 1 * kDay, 10, false},
                                 {"NIR", now - 30 * kDay, 10, false},
                                 {"ACR", now - 40 * kDay, 10, false},
                                 {"ACR", now - 39 * kDay, 10, false}});
    const auto plan = plan_retention(index, {0, 0, 7 * kDay}, {60, std::nullopt, now, 0});
    EXPECT_EQ(files(plan),
              (std::vector<std::string>{"ACR/" + std::to_string(now - 40 * kDay) + ".jxl",
                                        "RGB/" + std::to_string(now - 9 * kDay) + ".jxl"}));
    for (const auto& d : plan.deletions)
        EXPECT_TRUE(d.by_age);
    EXPECT_EQ(plan.undelivered, 0u);
}

TEST(RetentionPolicy, AgeDeletionsCountTowardsTheSpaceNeeded) {
    const UnixMs now = 10 * kDay;
    const auto index =
        index_of({{"RGB", 1, kMb, false}, {"RGB", 2, kMb, false}, {"RGB", now, kMb, false}});
    const auto plan = plan_retention(index, {2 * kMb, 0, kDay}, {3 * kMb, std::nullopt, now, 0});
    EXPECT_EQ(files(plan), (std::vector<std::string>{"RGB/1.jxl", "RGB/2.jxl"}));
}

TEST(ImageIndexTest, TracksBytesAndEachCamerasNewestThroughAddsAndErases) {
    ImageIndex index;
    index.add({5, "RGB"}, {100, false});
    index.add({7, "RGB"}, {50, true});
    EXPECT_EQ(index.total_bytes(), 150u);
    EXPECT_TRUE(index.is_newest_of_camera({7, "RGB"}));
    EXPECT_FALSE(index.is_newest_of_camera({5, "RGB"}));
    ASSERT_TRUE(index.erase({7, "RGB"}));
    EXPECT_TRUE(index.is_newest_of_camera({5, "RGB"}));
    EXPECT_FALSE(index.erase({7, "RGB"}));
    EXPECT_EQ(index.total_bytes(), 100u);
    EXPECT_EQ(index.size(), 1u);
}

TEST(ImageIndexTest, AFileNameOfACamEventGivesItsKeyAndOtherTextsNone) {
    EXPECT_EQ(image_key_of("RGB/1765572000123.jxl"), (ImageKey{1765572000123, "RGB"}));
    EXPECT_FALSE(image_key_of("RGB/.1.jxl.abc123.tmp"));
    EXPECT_FALSE(image_key_of("/1.jxl"));
    EXPECT_FALSE(image_key_of("a/b/1.jxl"));
    EXPECT_FALSE(image_key_of("1.jxl"));
}

}  // namespace
}  // namespace fg
