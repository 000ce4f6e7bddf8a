#include "io/jxl_encoder.hpp"

#include <jxl/encode.h>

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>

namespace fg {
namespace {

// libjxl's codestream level 5 limit; anything larger is a bug upstream (config caps 8192x8192).
constexpr std::uint64_t kMaxPixels = std::uint64_t{1} << 28;

const char* error_name(JxlEncoderError e) {
    switch (e) {
        case JXL_ENC_ERR_OK:
            return "JXL_ENC_ERR_OK";
        case JXL_ENC_ERR_GENERIC:
            return "JXL_ENC_ERR_GENERIC";
        case JXL_ENC_ERR_OOM:
            return "JXL_ENC_ERR_OOM (out of memory)";
        case JXL_ENC_ERR_JBRD:
            return "JXL_ENC_ERR_JBRD";
        case JXL_ENC_ERR_BAD_INPUT:
            return "JXL_ENC_ERR_BAD_INPUT";
        case JXL_ENC_ERR_NOT_SUPPORTED:
            return "JXL_ENC_ERR_NOT_SUPPORTED";
        case JXL_ENC_ERR_API_USAGE:
            return "JXL_ENC_ERR_API_USAGE";
    }
    return "unknown JxlEncoderError";
}

std::string failed(JxlEncoder* enc, const char* call) {
    return std::string(call) + " failed: " + error_name(JxlEncoderGetError(enc));
}

std::string format_name(PixelFormat f) {
    return f == PixelFormat::Mono8 ? "Mono8" : "RGB8";
}

}  // namespace

DisplayedSize displayed_size(const Frame& frame) {
    if (frame.rotate == Rotation::Ccw90) return {frame.height, frame.width};
    return {frame.width, frame.height};
}

std::string validate_for_encoding(const Frame& frame, const JxlSettings& settings) {
    if (frame.width == 0 || frame.height == 0) {
        return "frame of camera '" + frame.camera + "' has size " + std::to_string(frame.width) +
               "x" + std::to_string(frame.height) + ": width and height must be at least 1";
    }
    const std::uint64_t pixels = std::uint64_t{frame.width} * frame.height;
    if (pixels > kMaxPixels) {
        return "frame of camera '" + frame.camera + "' has " + std::to_string(pixels) +
               " pixels: at most " + std::to_string(kMaxPixels) + " allowed";
    }
    const std::uint64_t expected = pixels * static_cast<std::uint64_t>(channels(frame.format));
    if (frame.pixels.size() != expected) {
        return "frame of camera '" + frame.camera + "' has " + std::to_string(frame.pixels.size()) +
               " pixel bytes: " + format_name(frame.format) + " " + std::to_string(frame.width) +
               "x" + std::to_string(frame.height) + " needs exactly " + std::to_string(expected);
    }
    return validate_jxl_settings(settings);
}

std::string validate_jxl_settings(const JxlSettings& settings) {
    if (!(settings.distance >= 0.0 && settings.distance <= 25.0)) {
        return "jxl distance " + std::to_string(settings.distance) +
               " is out of range: allowed 0 (lossless) to 25";
    }
    if (settings.effort < 1 || settings.effort > 9) {
        return "jxl effort " + std::to_string(settings.effort) + " is out of range: allowed 1 to 9";
    }
    return {};
}

JxlEncoderKind resolve_jxl_encoder(JxlEncoderChoice choice, double distance, int effort) {
    switch (choice) {
        case JxlEncoderChoice::Fast:
            return JxlEncoderKind::Fast;
        case JxlEncoderChoice::Libjxl:
            return JxlEncoderKind::Libjxl;
        case JxlEncoderChoice::Auto:
            break;
    }
    return distance == 0.0 && effort == 1 ? JxlEncoderKind::Fast : JxlEncoderKind::Libjxl;
}

const char* jxl_encoder_name(JxlEncoderKind kind) {
    return kind == JxlEncoderKind::Fast ? "fast" : "libjxl";
}

void JxlFrameEncoder::Deleter::operator()(JxlEncoderStruct* enc) const {
    JxlEncoderDestroy(enc);
}

JxlFrameEncoder::JxlFrameEncoder() : enc_(JxlEncoderCreate(nullptr)) {
    if (!enc_) throw std::runtime_error("JxlEncoderCreate failed: cannot create a JPEG XL encoder");
}

JxlFrameEncoder::~JxlFrameEncoder() = default;

EncodeResult JxlFrameEncoder::encode(const Frame& frame, const JxlSettings& settings) {
    EncodeResult result;
    result.error = encode(frame, settings, result.bytes);
    return result;
}

std::string JxlFrameEncoder::encode(const Frame& frame, const JxlSettings& settings,
                                    std::vector<std::uint8_t>& out) {
    std::string error = validate_for_encoding(frame, settings);
    if (error.empty()) error = encode_checked(frame, settings, out);
    if (!error.empty()) out.clear();
    return error;
}

std::string JxlFrameEncoder::encode_checked(const Frame& frame, const JxlSettings& settings,
                                            std::vector<std::uint8_t>& out) {
    if (settings.encoder == JxlEncoderKind::Fast) {
        if (settings.distance != 0.0) {
            return "the fast JPEG XL encoder is lossless only: distance must be 0, not " +
                   std::to_string(settings.distance);
        }
        return encode_fast(frame, out);
    }
    if (!enc_) {
        enc_.reset(JxlEncoderCreate(nullptr));
        if (!enc_) return "JxlEncoderCreate failed: cannot create a JPEG XL encoder";
    }
    std::string error = encode_into(frame, settings, out);
    // JxlEncoderGetError is sticky: start the next frame with a fresh encoder.
    if (!error.empty()) enc_.reset(JxlEncoderCreate(nullptr));
    return error;
}

std::string JxlFrameEncoder::encode_into(const Frame& frame, const JxlSettings& settings,
                                         std::vector<std::uint8_t>& out) {
    // Reset drops the frame settings (and any runner): configure() sets them again every frame.
    JxlEncoderReset(enc_.get());
    if (std::string err = configure(frame, settings); !err.empty()) return err;
    // Lossless frames here compress 2-4x: half the input usually avoids any regrowth.
    out.resize(std::max<std::size_t>(64 * 1024, frame.pixels.size() / 2));
    return drain_output(out);
}

std::string JxlFrameEncoder::encode_fast(const Frame& frame, std::vector<std::uint8_t>& out) {
    // The orientation goes into the header, as with libjxl: the pixels stay in sensor order.
    const fastjxl::ImageView view{frame.pixels.data(), frame.width, frame.height,
                                  static_cast<unsigned>(channels(frame.format)),
                                  frame.rotate == Rotation::Ccw90 ? 8U : 1U};
    return fast_.encode(view, frame.pixels.size(), {}, out);
}

std::string JxlFrameEncoder::configure(const Frame& frame, const JxlSettings& settings) {
    JxlEncoder* enc = enc_.get();
    const bool lossless = settings.distance == 0.0;
    const auto nchan = static_cast<std::uint32_t>(channels(frame.format));

    JxlBasicInfo info;
    JxlEncoderInitBasicInfo(&info);
    info.xsize = frame.width;
    info.ysize = frame.height;
    info.bits_per_sample = 8;
    info.num_color_channels = nchan;
    // Lossless requires the original profile, else SetFrameLossless fails (DESIGN.md part 4).
    info.uses_original_profile = lossless ? JXL_TRUE : JXL_FALSE;
    info.orientation =
        frame.rotate == Rotation::Ccw90 ? JXL_ORIENT_ROTATE_90_CCW : JXL_ORIENT_IDENTITY;
    if (JxlEncoderSetBasicInfo(enc, &info) != JXL_ENC_SUCCESS) {
        return failed(enc, "JxlEncoderSetBasicInfo");
    }

    JxlColorEncoding color;
    JxlColorEncodingSetToSRGB(&color, nchan == 1 ? JXL_TRUE : JXL_FALSE);
    if (JxlEncoderSetColorEncoding(enc, &color) != JXL_ENC_SUCCESS) {
        return failed(enc, "JxlEncoderSetColorEncoding");
    }

    JxlEncoderFrameSettings* fs = JxlEncoderFrameSettingsCreate(enc, nullptr);
    if (fs == nullptr) return failed(enc, "JxlEncoderFrameSettingsCreate");
    if (JxlEncoderFrameSettingsSetOption(fs, JXL_ENC_FRAME_SETTING_EFFORT, settings.effort) !=
        JXL_ENC_SUCCESS) {
        return failed(enc, "JxlEncoderFrameSettingsSetOption(EFFORT)");
    }
    if (lossless) {
        // Ignoring this return code silently writes the frame lossy.
        if (JxlEncoderSetFrameLossless(fs, JXL_TRUE) != JXL_ENC_SUCCESS) {
            return failed(enc, "JxlEncoderSetFrameLossless");
        }
    } else if (JxlEncoderSetFrameDistance(fs, static_cast<float>(settings.distance)) !=
               JXL_ENC_SUCCESS) {
        return failed(enc, "JxlEncoderSetFrameDistance");
    }

    const JxlPixelFormat format{nchan, JXL_TYPE_UINT8, JXL_NATIVE_ENDIAN, 0};
    if (JxlEncoderAddImageFrame(fs, &format, frame.pixels.data(), frame.pixels.size()) !=
        JXL_ENC_SUCCESS) {
        return failed(enc, "JxlEncoderAddImageFrame");
    }
    JxlEncoderCloseInput(enc);
    return {};
}

std::string JxlFrameEncoder::drain_output(std::vector<std::uint8_t>& out) {
    JxlEncoder* enc = enc_.get();
    std::size_t used = 0;
    while (true) {
        std::uint8_t* next = out.data() + used;
        std::size_t avail = out.size() - used;
        const JxlEncoderStatus status = JxlEncoderProcessOutput(enc, &next, &avail);
        used = static_cast<std::size_t>(next - out.data());
        if (status == JXL_ENC_SUCCESS) break;
        if (status != JXL_ENC_NEED_MORE_OUTPUT) return failed(enc, "JxlEncoderProcessOutput");
        out.resize(out.size() * 2);
    }
    out.resize(used);
    return {};
}

}  // namespace fg
