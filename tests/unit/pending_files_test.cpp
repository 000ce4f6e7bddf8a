// core/pending_files.hpp: a file is kept while its CamEvent or its chunks are pending,
// and freed only when the last of them ends, in either order.

#include "core/pending_files.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

TEST(PendingFiles, AFileIsFreedOnlyWhenItsLastHoldEnds) {
    PendingFiles p;
    EXPECT_TRUE(p.hold("RGB/1.jxl")) << "the first hold makes it pending";
    EXPECT_FALSE(p.hold("RGB/1.jxl")) << "the second changes nothing retention must hear";
    EXPECT_FALSE(p.release("RGB/1.jxl")) << "the CamEvent was acked, the chunks still wait";
    EXPECT_TRUE(p.pending("RGB/1.jxl"));
    EXPECT_TRUE(p.release("RGB/1.jxl"));
    EXPECT_FALSE(p.pending("RGB/1.jxl"));
    EXPECT_EQ(p.size(), 0u);
}

TEST(PendingFiles, ReleasingAFileThatIsNotHeldChangesNothing) {
    PendingFiles p;
    EXPECT_FALSE(p.release("RGB/1.jxl"));
    EXPECT_TRUE(p.hold("RGB/1.jxl"));
    EXPECT_TRUE(p.release("RGB/1.jxl"));
    EXPECT_FALSE(p.release("RGB/1.jxl"));
    EXPECT_EQ(p.size(), 0u);
}

TEST(PendingFiles, FilesAreCountedApart) {
    PendingFiles p;
    EXPECT_TRUE(p.hold("RGB/1.jxl"));
    EXPECT_TRUE(p.hold("NIR/1.jxl"));
    EXPECT_TRUE(p.release("NIR/1.jxl"));
    EXPECT_TRUE(p.pending("RGB/1.jxl"));
}

}  // namespace
}  // namespace fg
