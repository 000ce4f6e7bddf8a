// core/image_chunk: the chunk payload of image delivery (docs/delivery.md): ids, the
// layout of a file in chunks, the header line, and every way a payload is refused.
#include "core/image_chunk.hpp"

#include <gtest/gtest.h>

#include "core/sha256.hpp"

namespace fg {
namespace {

const std::string kSha(64, 'a');

ChunkHeader header(std::uint32_t index, std::uint32_t count, std::uint64_t offset,
                   std::uint64_t bytes) {
    return {"T01/RGB/1765572000123.jxl", index, count, offset, bytes, kSha};
}

std::string error_of(std::string_view payload) {
    const auto r = parse_chunk(payload);
    return std::holds_alternative<std::string>(r) ? std::get<std::string>(r) : "";
}

TEST(ImageId, ACamEventIdSplitsIntoTowerCameraAndMillisecondsAndBack) {
    const auto id = parse_image_id("T01/RGB/1765572000123.jxl");
    ASSERT_TRUE(id);
    EXPECT_EQ(*id, (ImageId{"T01", "RGB", 1765572000123}));
    EXPECT_EQ(id->file(), "RGB/1765572000123.jxl");
    EXPECT_EQ(id->text(), "T01/RGB/1765572000123.jxl");
}

TEST(ImageId, AnythingThatCouldNameAnotherPathIsNotAnId) {
    for (const char* bad : {"", "T01/RGB", "T01/RGB/", "../RGB/1.jxl", "T01/../1.jxl",
                            "/T01/RGB/1.jxl", "T01/RGB/1.jxl/x", "T01/RGB/.jxl", "T01/RGB/12a.jxl",
                            "T01/RGB/1.png", "T01/RGB/12345678901234567890.jxl", "T0 1/RGB/1.jxl",
                            "T01/RGBRGBRGBRGBRGBRGB/1.jxl", "T01//1.jxl"})
        EXPECT_FALSE(parse_image_id(bad)) << bad;
}

TEST(ChunkLayout, AFileIsCutEveryChunkBytesWithAShorterLastAndAnEmptyFileIsOneChunk) {
    EXPECT_EQ(chunk_count(0, 256), 1u);
    EXPECT_EQ(chunk_count(256, 256), 1u);
    EXPECT_EQ(chunk_count(257, 256), 2u);
    EXPECT_EQ(chunk_span(0, 0, 256).size, 0u);
    EXPECT_EQ(chunk_span(1, 600, 256).offset, 256u);
    EXPECT_EQ(chunk_span(1, 600, 256).size, 256u);
    EXPECT_EQ(chunk_span(2, 600, 256).offset, 512u);
    EXPECT_EQ(chunk_span(2, 600, 256).size, 88u);
}

TEST(ImageChunkCodec, AnEncodedChunkParsesBackToItsHeaderAndBytes) {
    const std::string data("\0\n\xff binary", 10);
    const ChunkHeader h = header(1, 3, 256, 600);
    const std::string payload = encode_chunk(h, data);
    EXPECT_EQ(payload.substr(0, payload.find('\n')),
              R"({"id":"T01/RGB/1765572000123.jxl","index":1,"count":3,"offset":256,)"
              R"("bytes":600,"sha256":")" +
                  kSha + "\"}");
    const auto r = parse_chunk(payload);
    ASSERT_TRUE(std::holds_alternative<ImageChunk>(r)) << std::get<std::string>(r);
    EXPECT_EQ(std::get<ImageChunk>(r).header, h);
    EXPECT_EQ(std::get<ImageChunk>(r).data, data);
}

TEST(ImageChunkCodec, UnknownHeaderFieldsAreIgnored) {
    const std::string payload = R"({"id":"T01/RGB/5.jxl","index":0,"count":1,"offset":0,)"
                                R"("bytes":2,"sha256":")" +
                                kSha + R"(","later":true})" + "\nab";
    EXPECT_EQ(error_of(payload), "");
}

TEST(ImageChunkCodec, EachBadHeaderIsRefusedNamingTheFieldAndWhatIsAllowed) {
    const auto with = [](const std::string& fields) { return "{" + fields + "}\nab"; };
    const std::string good_tail = R"("offset":0,"bytes":2,"sha256":")" + kSha + "\"";
    EXPECT_NE(error_of("no newline at all").find("no header line"), std::string::npos);
    EXPECT_NE(error_of(std::string(2000, ' ') + "\n").find("first 1024 bytes"), std::string::npos);
    EXPECT_NE(error_of("[1,2]\nab").find("not a JSON object"), std::string::npos);
    EXPECT_NE(error_of(with(R"("id":"../x/1.jxl","index":0,"count":1,)" + good_tail))
                  .find("\"id\" must be a CamEvent id"),
              std::string::npos);
    EXPECT_NE(error_of(with(R"("id":"T01/RGB/5.jxl","index":0,"count":0,)" + good_tail))
                  .find("\"count\" must be an integer in [1, 1048576]"),
              std::string::npos);
    EXPECT_NE(error_of(with(R"("id":"T01/RGB/5.jxl","index":1,"count":1,)" + good_tail))
                  .find("\"index\" must be an integer in [0, count - 1] (count 1)"),
              std::string::npos);
    EXPECT_NE(error_of(with(R"("id":"T01/RGB/5.jxl","index":-1,"count":1,)" + good_tail))
                  .find("\"index\""),
              std::string::npos);
    EXPECT_NE(error_of(with(R"("id":"T01/RGB/5.jxl","index":0,"count":1,"offset":0,)"
                            R"("bytes":2,"sha256":"ABC")"))
                  .find("\"sha256\" must be 64 lowercase hex digits"),
              std::string::npos);
    EXPECT_NE(error_of(with(R"("id":"T01/RGB/5.jxl","index":0,"count":1,"offset":1,)"
                            R"("bytes":2,"sha256":")" +
                            kSha + "\""))
                  .find("2 bytes at offset 1 do not fit in a file of 2 bytes"),
              std::string::npos);
}

TEST(Sha256, TheStandardTestVectorsAndAStreamedHashEqualTheOneShot) {
    // FIPS 180-2, appendix B.1 and the empty message.
    EXPECT_EQ(sha256_hex("abc"),
              "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
    EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
    Sha256 h;
    h.update("a");
    h.update("bc");
    EXPECT_EQ(h.hex_digest(), sha256_hex("abc"));
    EXPECT_EQ(h.hex_digest(), sha256_hex("")) << "a finished hash starts again empty";
    EXPECT_TRUE(is_sha256_hex(sha256_hex("x")));
    EXPECT_FALSE(is_sha256_hex(std::string(63, 'a')));
    EXPECT_FALSE(is_sha256_hex(std::string(64, 'A')));
}

}  // namespace
}  // namespace fg
