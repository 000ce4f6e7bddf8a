// Black-box: the scene_dump tool (docs/simulator-scene.md) writes a binary PPM
// of the requested size, the view depends on the heading, and bad arguments
// are a usage error that writes nothing.

#include <gtest/gtest.h>

#include <filesystem>

#include "tests/support/process.hpp"

namespace fg::test {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

class SceneDump : public ::testing::Test {
  protected:
    std::optional<int> run(const std::vector<std::string>& args) {
        std::vector<std::string> argv = {bin_path("scene_dump")};
        argv.insert(argv.end(), args.begin(), args.end());
        return Process::spawn(argv, log()).wait_exit(30s);
    }
    fs::path log() const { return dir_.path() / "scene_dump.log"; }
    TempDir dir_{"fg-scene-dump"};
};

TEST_F(SceneDump, WritesAnRgbPpmOfTheRequestedSizeThatDependsOnTheHeading) {
    const fs::path a = dir_.path() / "a.ppm", b = dir_.path() / "b.ppm";
    ASSERT_EQ(run({a.string(), "123.4", "64", "48"}), 0) << read_file(log());
    ASSERT_EQ(run({b.string(), "300", "64", "48"}), 0) << read_file(log());
    const std::string header = "P6\n64 48\n255\n";
    const std::string first = read_file(a);
    ASSERT_EQ(first.size(), header.size() + 64u * 48u * 3u);
    EXPECT_EQ(first.substr(0, header.size()), header);
    EXPECT_NE(first, read_file(b)) << "the same view at 123.4 and 300 degrees";
}

TEST_F(SceneDump, ABadArgumentIsAUsageErrorNamingItAndWritesNothing) {
    const fs::path out = dir_.path() / "out.ppm";
    EXPECT_EQ(run({out.string(), "north"}), 64);
    EXPECT_NE(read_file(log()).find("heading 'north' is not a number"), std::string::npos)
        << read_file(log());
    EXPECT_EQ(run({out.string(), "0", "0", "48"}), 64);
    EXPECT_NE(read_file(log()).find("width '0': allowed a whole number 1..16384"),
              std::string::npos)
        << read_file(log());
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace fg::test
