#pragma once
// One frame -> one JPEG XL codestream (DESIGN.md part 4, docs/encoding.md), with libjxl 0.7 or
// with our own lossless encoder fastjxl (src/fastjxl, docs/fast-lossless.md): [jxl] encoder.
//
// Lossless (distance 0) stores the pixels bit-exact; otherwise JxlEncoderSetFrameDistance.
// Rotation::Ccw90 is stored as JxlBasicInfo.orientation (decoders apply it); the pixels are
// never rotated, which saves 3-14 ms per 5 MP frame here and in every decoder.
//
// Threads: one JxlFrameEncoder per worker thread; an instance is not thread-safe. It runs
// single-threaded (no parallel runner): two workers with one thread each out-run one encoder
// using two threads.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/frame.hpp"
#include "fastjxl/fast_lossless_encoder.hpp"

struct JxlEncoderStruct;  // libjxl's JxlEncoder, kept out of this header

namespace fg {

/// Which code writes the codestream.
enum class JxlEncoderKind {
    Fast,    ///< fastjxl: lossless only, one fixed speed (20-40x libjxl 0.7 effort 1)
    Libjxl,  ///< libjxl 0.7: any distance and effort
};

struct JxlSettings {
    double distance = 0.0;  ///< 0 = lossless; (0, 25] = lossy, 1.0 is visually lossless
    int effort = 1;         ///< [1, 9]; lossless effort 7+ takes seconds per 5 MP frame
    JxlEncoderKind encoder = JxlEncoderKind::Libjxl;
};

/// [jxl] encoder resolved: auto = fast when distance = 0 and effort = 1, else libjxl.
JxlEncoderKind resolve_jxl_encoder(JxlEncoderChoice choice, double distance, int effort);

/// "fast" or "libjxl", as the config file and the start-up log spell it.
const char* jxl_encoder_name(JxlEncoderKind kind);

/// Width and height as a viewer shows the frame: swapped when the orientation rotates it.
struct DisplayedSize {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
};
DisplayedSize displayed_size(const Frame& frame);

/// Why the settings are unusable ("" when they are fine): distance [0, 25], effort [1, 9].
std::string validate_jxl_settings(const JxlSettings& settings);

/// Why a frame or settings cannot be encoded ("" when they can), before libjxl sees them.
std::string validate_for_encoding(const Frame& frame, const JxlSettings& settings);

/// The codestream, or an error naming what failed ("JxlEncoderAddImageFrame failed: ...").
struct EncodeResult {
    std::vector<std::uint8_t> bytes;
    std::string error;  ///< empty on success
    bool ok() const { return error.empty(); }
};

class JxlFrameEncoder {
  public:
    /// Throws std::runtime_error when libjxl cannot create an encoder.
    JxlFrameEncoder();
    ~JxlFrameEncoder();
    JxlFrameEncoder(const JxlFrameEncoder&) = delete;
    JxlFrameEncoder& operator=(const JxlFrameEncoder&) = delete;

    /// Never throws for bad input: invalid frames and libjxl failures come back as errors.
    EncodeResult encode(const Frame& frame, const JxlSettings& settings);
    /// The same into `out`, whose memory is reused (an encoder worker keeps one for all
    /// its frames): "" or the error; `out` is empty after an error.
    std::string encode(const Frame& frame, const JxlSettings& settings,
                       std::vector<std::uint8_t>& out);

  private:
    struct Deleter {
        void operator()(JxlEncoderStruct* enc) const;
    };
    std::string encode_checked(const Frame& frame, const JxlSettings& settings,
                               std::vector<std::uint8_t>& out);
    std::string encode_into(const Frame& frame, const JxlSettings& settings,
                            std::vector<std::uint8_t>& out);
    std::string encode_fast(const Frame& frame, std::vector<std::uint8_t>& out);
    std::string configure(const Frame& frame, const JxlSettings& settings);
    /// Fills `out` (pre-sized by the caller) with the codestream, growing it as needed.
    std::string drain_output(std::vector<std::uint8_t>& out);

    std::unique_ptr<JxlEncoderStruct, Deleter> enc_;
    fastjxl::FastLosslessEncoder fast_;  ///< keeps its scratch buffers between frames
};

}  // namespace fg
