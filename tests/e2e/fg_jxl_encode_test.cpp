// fg-jxl-encode, the real binary: a PGM/PPM becomes a .jxl that djxl decodes to the same
// pixels, with one line on stdout naming the encoder, size, channels, bytes and time; bad
// input files exit 65 with an error naming the file and what is wrong, and write nothing.

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include "tests/support/process.hpp"

namespace fg {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

const std::string kTool = std::string(FG_BIN_DIR) + "/fg-jxl-encode";

struct ToolRun {
    int exit_code = -1;
    std::string output;  ///< stdout and stderr
};

class FgJxlEncode : public ::testing::Test {
  protected:
    ToolRun run_tool(std::vector<std::string> args) {
        args.insert(args.begin(), kTool);
        const fs::path log = dir_.path() / ("run" + std::to_string(runs_++) + ".log");
        auto proc = test::Process::spawn(args, log);
        const auto rc = proc.wait_exit(60s);
        return {rc.value_or(-1), test::read_file(log)};
    }
    fs::path write(const std::string& name, const std::string& bytes) {
        const fs::path p = dir_.path() / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }
    std::string path(const std::string& name) const { return (dir_.path() / name).string(); }

    test::TempDir dir_{"fg-jxl-encode-test"};
    int runs_ = 0;
};

std::string pattern(std::size_t n) {
    std::string s(n, '\0');
    for (std::size_t i = 0; i < n; ++i)
        s[i] = static_cast<char>((i * 7 + i / 13) & 0xFF);
    return s;
}

TEST_F(FgJxlEncode, EncodesAPgmThatDjxlDecodesToTheSamePixelsAndPrintsOneLine) {
    const std::string raster = pattern(300 * 200);
    write("in.pgm", "P5\n# a comment\n300 200\n255\n" + raster);
    const ToolRun r = run_tool({path("in.pgm"), path("out.jxl"), "--repeat", "3"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::regex_match(
        r.output, std::regex("encoder=fast width=300 height=200 channels=1 bytes=[1-9][0-9]* "
                             "best_ms=[0-9]+\\.[0-9]{3}\n")))
        << r.output;
    auto djxl = test::Process::spawn({"/usr/bin/djxl", path("out.jxl"), path("back.pgm")},
                                     dir_.path() / "djxl.log");
    ASSERT_EQ(djxl.wait_exit(60s).value_or(-1), 0) << test::read_file(dir_.path() / "djxl.log");
    EXPECT_TRUE(test::read_file(dir_.path() / "back.pgm") == "P5\n300 200\n255\n" + raster);
}

TEST_F(FgJxlEncode, EncodesAPpmWithLibjxlWhenAsked) {
    write("in.ppm", "P6 64 48 255\n" + pattern(64 * 48 * 3));
    const ToolRun r =
        run_tool({path("in.ppm"), path("out.jxl"), "--encoder", "libjxl", "--effort", "2"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.rfind("encoder=libjxl width=64 height=48 channels=3 bytes=", 0), 0u)
        << r.output;
    EXPECT_GT(fs::file_size(path("out.jxl")), 0u);
}

TEST_F(FgJxlEncode, LossySettingsChooseLibjxlByDefault) {
    write("in.pgm", "P5 32 32 255\n" + pattern(32 * 32));
    const ToolRun r = run_tool({path("in.pgm"), path("out.jxl"), "--distance", "1.5"});
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.rfind("encoder=libjxl ", 0), 0u) << r.output;
}

void expect_data_error(const ToolRun& r, const std::string& file, const std::string& what) {
    EXPECT_EQ(r.exit_code, 65) << r.output;
    EXPECT_NE(r.output.find(file), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << r.output;
}

TEST_F(FgJxlEncode, ExitsWithDataErrorNamingTheFileForAFileThatIsNotAPnm) {
    write("photo.pgm", "\x89PNG\r\n\x1a\n....");
    expect_data_error(run_tool({path("photo.pgm"), path("out.jxl")}), "photo.pgm",
                      "not a binary PNM");
    EXPECT_FALSE(fs::exists(path("out.jxl")));
}

TEST_F(FgJxlEncode, ExitsWithDataErrorForAMaxvalOtherThan255) {
    write("deep.pgm", "P5 4 4 65535\n" + pattern(32));
    expect_data_error(run_tool({path("deep.pgm"), path("out.jxl")}), "deep.pgm", "maxval 65535");
    EXPECT_FALSE(fs::exists(path("out.jxl")));
}

TEST_F(FgJxlEncode, ExitsWithDataErrorForATruncatedRaster) {
    write("short.ppm", "P6 10 10 255\n" + pattern(299));
    expect_data_error(run_tool({path("short.ppm"), path("out.jxl")}), "short.ppm",
                      "truncated: the raster has 299 of 300 bytes");
    EXPECT_FALSE(fs::exists(path("out.jxl")));
}

TEST_F(FgJxlEncode, RejectsTheFastEncoderWithLossySettingsAsAUsageError) {
    write("in.pgm", "P5 8 8 255\n" + pattern(64));
    const ToolRun r =
        run_tool({path("in.pgm"), path("out.jxl"), "--encoder", "fast", "--distance", "1"});
    EXPECT_EQ(r.exit_code, 64) << r.output;
    EXPECT_NE(r.output.find("--encoder fast"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(path("out.jxl")));
}

}  // namespace
}  // namespace fg
