// core/file_naming: names unique and strictly increasing per camera, whatever the clock does.

#include "core/file_naming.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

TEST(FileNaming, NamesFollowTheClockWhileItMovesForward) {
    FileNamer n;
    EXPECT_EQ(n.next("RGB", 1000), 1000);
    EXPECT_EQ(n.next("RGB", 5000), 5000);
}

TEST(FileNaming, NamesKeepIncreasingWhenTheClockStepsBack) {
    FileNamer n;
    EXPECT_EQ(n.next("RGB", 10'000), 10'000);
    EXPECT_EQ(n.next("RGB", 4'000), 10'001);  // stepped back 6 s
    EXPECT_EQ(n.next("RGB", 4'500), 10'002);
    EXPECT_EQ(n.next("RGB", 20'000), 20'000);  // caught up
}

TEST(FileNaming, TwoFramesInOneMillisecondGetDifferentNames) {
    FileNamer n;
    EXPECT_EQ(n.next("RGB", 7), 7);
    EXPECT_EQ(n.next("RGB", 7), 8);
}

TEST(FileNaming, EachCameraHasItsOwnSequence) {
    FileNamer n;
    EXPECT_EQ(n.next("RGB", 100), 100);
    EXPECT_EQ(n.next("NIR", 100), 100);
    EXPECT_EQ(n.next("RGB", 50), 101);
    EXPECT_EQ(n.last("NIR"), 100);
}

TEST(FileNaming, ASeededLastNameFromTheLastRunIsNeverReused) {
    FileNamer n;
    n.seed("RGB", 1'765'572'000'123);  // the journal's watermark from before a restart
    n.seed("RGB", 1'765'572'000'000);  // an older seed does not lower it
    EXPECT_EQ(n.next("RGB", 86'400'000), 1'765'572'000'124);  // rebooted into 1970
    EXPECT_EQ(n.next("ACR", 86'400'000), 86'400'000);
}

}  // namespace
}  // namespace fg
