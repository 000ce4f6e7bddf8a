// io/metrics_textfile: the Prometheus file is replaced whole or not at all.

#include "io/metrics_textfile.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;

TEST(MetricsTextfile, ReplacesTheFileWholeAndLeavesNoTempFile) {
    test::TempDir dir("fg-metrics");
    const fs::path path = dir.path() / "prom" / "firegimbal.prom";
    ASSERT_EQ(write_metrics_textfile(path, "a 1\n"), "");
    ASSERT_EQ(write_metrics_textfile(path, "a 2\n"), "");
    EXPECT_EQ(test::read_file(path), "a 2\n");
    std::size_t entries = 0;
    for (const auto& e : fs::directory_iterator(path.parent_path())) {
        ++entries;
        EXPECT_EQ(e.path().filename(), "firegimbal.prom");
    }
    EXPECT_EQ(entries, 1u);
}

TEST(MetricsTextfile, AnUnwritablePathIsAnErrorNamingItAndTheOldFileStays) {
    test::TempDir dir("fg-metrics");
    const fs::path blocker = dir.path() / "not-a-folder";
    test::write_file(blocker, "x");
    const std::string err = write_metrics_textfile(blocker / "firegimbal.prom", "a 1\n");
    EXPECT_NE(err.find("metrics textfile: "), std::string::npos) << err;
    EXPECT_NE(err.find(blocker.string()), std::string::npos) << err;
    EXPECT_EQ(test::read_file(blocker), "x");
}

}  // namespace
}  // namespace fg
