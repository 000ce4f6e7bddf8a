// core/panorama_message: the Panorama/<camera> payload, header line + JPEG XL.

#include "core/panorama_message.hpp"

#include <gtest/gtest.h>

namespace fg {
namespace {

TEST(PanoramaMessage, APayloadIsOneJsonLineThenTheCodestreamAndParsesBack) {
    const std::string jxl("\xff\x0a\n\x00jxl", 7);  // a newline inside the codestream too
    const std::string p = panorama_payload({"RGB", 1765572000123, 1200, 64, 0, {0, 90.5}, 3}, jxl);
    EXPECT_EQ(p.substr(0, p.find('\n')),
              R"({"camera":"RGB","timestamp":1765572000123,"width":1200,"height":64,"bytes":7,)"
              R"("stops":[0.0,90.5],"lap":3})");
    std::string error;
    const auto parsed = parse_panorama_payload(p, error);
    ASSERT_TRUE(parsed) << error;
    EXPECT_EQ(parsed->header.camera, "RGB");
    EXPECT_EQ(parsed->header.timestamp, 1765572000123);
    EXPECT_EQ(parsed->header.width, 1200u);
    EXPECT_EQ(parsed->header.height, 64u);
    EXPECT_EQ(parsed->header.stops, (std::vector<double>{0, 90.5}));
    EXPECT_EQ(parsed->header.lap, 3u);
    EXPECT_EQ(parsed->jxl, jxl);
}

TEST(PanoramaMessage, ABadPayloadIsRefusedNamingWhatIsWrong) {
    std::string error;
    EXPECT_FALSE(parse_panorama_payload("no header", error));
    EXPECT_NE(error.find("no header line"), std::string::npos) << error;
    const std::string ok = panorama_payload({"RGB", 1, 2, 3, 0, {0}, 1}, "abc");
    EXPECT_FALSE(parse_panorama_payload(ok.substr(0, ok.size() - 1), error));
    EXPECT_NE(error.find("header says 3 bytes, 2 follow"), std::string::npos) << error;
    EXPECT_FALSE(parse_panorama_payload(
        R"({"camera":"../x","timestamp":1,"width":1,"height":1,"bytes":0,"stops":[],"lap":1})"
        "\n",
        error));
    EXPECT_NE(error.find("\"camera\""), std::string::npos) << error;
    EXPECT_FALSE(parse_panorama_payload(
        R"({"camera":"RGB","timestamp":1,"width":1,"height":1,"bytes":0,"stops":["x"],"lap":1})"
        "\n",
        error));
    EXPECT_NE(error.find("\"stops\""), std::string::npos) << error;
}

}  // namespace
}  // namespace fg
