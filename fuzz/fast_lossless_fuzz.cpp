// fastjxl against libjxl 0.7's decoder: random small Mono8/RGB8 images (size, channels,
// orientation and pixels from the input) must decode without error to exactly the input
// pixels and orientation. Any mismatch or decoder error aborts (a crash for libFuzzer).

#include <jxl/decode.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "fastjxl/fast_lossless_encoder.hpp"

namespace {

[[noreturn]] void fail(const char* what) {
    std::fprintf(stderr, "fast_lossless_fuzz: %s\n", what);
    std::abort();
}

std::vector<std::uint8_t> decode(const std::vector<std::uint8_t>& jxl, unsigned ch,
                                 JxlBasicInfo& info) {
    JxlDecoder* dec = JxlDecoderCreate(nullptr);
    JxlDecoderSubscribeEvents(dec, JXL_DEC_BASIC_INFO | JXL_DEC_FULL_IMAGE);
    JxlDecoderSetKeepOrientation(dec, JXL_TRUE);
    JxlDecoderSetInput(dec, jxl.data(), jxl.size());
    JxlDecoderCloseInput(dec);
    const JxlPixelFormat format{ch, JXL_TYPE_UINT8, JXL_NATIVE_ENDIAN, 0};
    std::vector<std::uint8_t> pixels;
    for (;;) {
        const JxlDecoderStatus s = JxlDecoderProcessInput(dec);
        if (s == JXL_DEC_BASIC_INFO) {
            JxlDecoderGetBasicInfo(dec, &info);
        } else if (s == JXL_DEC_NEED_IMAGE_OUT_BUFFER) {
            std::size_t n = 0;
            JxlDecoderImageOutBufferSize(dec, &format, &n);
            pixels.resize(n);
            JxlDecoderSetImageOutBuffer(dec, &format, pixels.data(), n);
        } else if (s == JXL_DEC_SUCCESS) {
            break;
        } else if (s != JXL_DEC_FULL_IMAGE) {
            fail("libjxl rejected the codestream");
        }
    }
    JxlDecoderDestroy(dec);
    return pixels;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 4) return 0;
    // Sizes up to 300 cross the 256-pixel group boundary.
    const std::uint32_t w = 1 + (data[0] | ((data[1] & 1U) << 8)) % 300;
    const std::uint32_t h = 1 + (data[2] | ((data[1] & 2U) << 7)) % 300;
    const unsigned ch = (data[3] & 1U) != 0 ? 3 : 1;
    const unsigned orientation = 1 + ((data[3] >> 1) & 7U);
    std::vector<std::uint8_t> px(std::size_t{w} * h * ch);
    // The rest of the input, repeated: runs, gradients and noise all come up.
    for (std::size_t i = 0; i < px.size(); ++i) {
        px[i] = size > 4 ? data[4 + i % (size - 4)] : 0;
    }
    fg::fastjxl::FastLosslessEncoder encoder;
    std::vector<std::uint8_t> jxl;
    if (!encoder.encode({px.data(), w, h, ch, orientation}, px.size(), {}, jxl).empty()) {
        fail("the encoder rejected a valid image");
    }
    JxlBasicInfo info{};
    if (decode(jxl, ch, info) != px) fail("decoded pixels differ from the input");
    if (info.orientation != static_cast<JxlOrientation>(orientation)) fail("orientation lost");
    return 0;
}
