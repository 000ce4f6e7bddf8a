#pragma once
// The codecs jxl_settings_bench compares, behind one call: our fast lossless encoder and
// libjxl 0.7 through the daemon's JxlFrameEncoder, and baseline JPEG through libjpeg-turbo
// (what most camera towers store today). Each also decodes (libjxl's JxlDecoder, libjpeg),
// so the benchmark can check what the encoding kept.

#include <jpeglib.h>
#include <jxl/decode.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <new>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "io/jxl_encoder.hpp"

namespace fg::bench {

enum class Codec { FastLossless, Libjxl, Jpeg };

struct CodecSetting {
    Codec codec = Codec::FastLossless;
    double distance = 0;  ///< libjxl: 0 = lossless
    int effort = 1;       ///< libjxl
    int quality = 90;     ///< JPEG

    std::string name() const {
        if (codec == Codec::FastLossless) return "fast lossless";
        if (codec == Codec::Jpeg) return "JPEG q" + std::to_string(quality);
        if (distance == 0) return "libjxl lossless e" + std::to_string(effort);
        char d[16];
        std::snprintf(d, sizeof d, "%.1f", distance);
        return std::string("libjxl d") + d + " e" + std::to_string(effort);
    }
};

/// Baseline JPEG, libjpeg's defaults (4:2:0 chroma for RGB, integer DCT) at one quality.
/// A libjpeg error ends the program with libjpeg's message (its default handler).
class JpegCodec {
  public:
    JpegCodec() {
        enc_.err = jpeg_std_error(&enc_err_);
        jpeg_create_compress(&enc_);
        dec_.err = jpeg_std_error(&dec_err_);
        jpeg_create_decompress(&dec_);
    }
    ~JpegCodec() {
        jpeg_destroy_compress(&enc_);
        jpeg_destroy_decompress(&dec_);
        std::free(buffer_);
    }
    JpegCodec(const JpegCodec&) = delete;
    JpegCodec& operator=(const JpegCodec&) = delete;

    /// Encodes into a buffer kept between frames; returns the number of bytes.
    std::size_t encode(const std::uint8_t* pixels, std::uint32_t w, std::uint32_t h, int ch,
                       int quality) {
        // A buffer the size of the raw frame: never outgrown (libjpeg would replace it).
        const std::size_t raw = std::size_t{w} * h * static_cast<std::size_t>(ch) + 65536;
        if (capacity_ < raw) {
            std::free(buffer_);
            buffer_ = static_cast<unsigned char*>(std::malloc(raw));
            if (buffer_ == nullptr) throw std::bad_alloc();
            capacity_ = raw;
        }
        unsigned long size = capacity_;  // NOLINT(google-runtime-int): libjpeg's type
        jpeg_mem_dest(&enc_, &buffer_, &size);
        enc_.image_width = w;
        enc_.image_height = h;
        enc_.input_components = ch;
        enc_.in_color_space = ch == 1 ? JCS_GRAYSCALE : JCS_RGB;
        jpeg_set_defaults(&enc_);
        jpeg_set_quality(&enc_, quality, TRUE);
        jpeg_start_compress(&enc_, TRUE);
        const std::size_t stride = std::size_t{w} * static_cast<std::size_t>(ch);
        while (enc_.next_scanline < h) {
            JSAMPROW row = const_cast<JSAMPROW>(pixels + enc_.next_scanline * stride);
            jpeg_write_scanlines(&enc_, &row, 1);
        }
        jpeg_finish_compress(&enc_);
        return size;
    }

    const std::uint8_t* data() const { return buffer_; }

    std::vector<std::uint8_t> decode(const std::uint8_t* jpeg, std::size_t bytes) {
        jpeg_mem_src(&dec_, jpeg, bytes);
        jpeg_read_header(&dec_, TRUE);
        jpeg_start_decompress(&dec_);
        const std::size_t stride =
            std::size_t{dec_.output_width} * static_cast<std::size_t>(dec_.output_components);
        std::vector<std::uint8_t> out(stride * dec_.output_height);
        while (dec_.output_scanline < dec_.output_height) {
            JSAMPROW row = out.data() + dec_.output_scanline * stride;
            jpeg_read_scanlines(&dec_, &row, 1);
        }
        jpeg_finish_decompress(&dec_);
        return out;
    }

  private:
    jpeg_compress_struct enc_{};
    jpeg_error_mgr enc_err_{};
    jpeg_decompress_struct dec_{};
    jpeg_error_mgr dec_err_{};
    unsigned char* buffer_ = nullptr;
    std::size_t capacity_ = 0;
};

/// Decodes a JPEG XL codestream to interleaved 8-bit samples in sensor order (the
/// orientation is kept, not applied). Throws std::runtime_error naming the step that failed.
inline std::vector<std::uint8_t> decode_jxl(const std::vector<std::uint8_t>& jxl, int ch) {
    std::unique_ptr<JxlDecoder, void (*)(JxlDecoder*)> dec(JxlDecoderCreate(nullptr),
                                                           JxlDecoderDestroy);
    if (!dec || JxlDecoderSubscribeEvents(dec.get(), JXL_DEC_FULL_IMAGE) != JXL_DEC_SUCCESS ||
        JxlDecoderSetKeepOrientation(dec.get(), JXL_TRUE) != JXL_DEC_SUCCESS ||
        JxlDecoderSetInput(dec.get(), jxl.data(), jxl.size()) != JXL_DEC_SUCCESS) {
        throw std::runtime_error("JxlDecoder set-up failed");
    }
    JxlDecoderCloseInput(dec.get());
    const JxlPixelFormat format{static_cast<std::uint32_t>(ch), JXL_TYPE_UINT8, JXL_NATIVE_ENDIAN,
                                0};
    std::vector<std::uint8_t> out;
    for (;;) {
        const JxlDecoderStatus status = JxlDecoderProcessInput(dec.get());
        if (status == JXL_DEC_SUCCESS) return out;
        if (status == JXL_DEC_NEED_IMAGE_OUT_BUFFER) {
            std::size_t size = 0;
            if (JxlDecoderImageOutBufferSize(dec.get(), &format, &size) != JXL_DEC_SUCCESS) {
                throw std::runtime_error("JxlDecoderImageOutBufferSize failed");
            }
            out.resize(size);
            if (JxlDecoderSetImageOutBuffer(dec.get(), &format, out.data(), size) !=
                JXL_DEC_SUCCESS) {
                throw std::runtime_error("JxlDecoderSetImageOutBuffer failed");
            }
        } else if (status != JXL_DEC_FULL_IMAGE) {
            throw std::runtime_error("JxlDecoderProcessInput failed (status " +
                                     std::to_string(static_cast<int>(status)) + ")");
        }
    }
}

}  // namespace fg::bench
