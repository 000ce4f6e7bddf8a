#pragma once
// [delivery] mode = preview (issue 14, docs/delivery.md): a saved frame -> a small lossy
// JPEG XL, long side [delivery] preview_px, the saved file's rotation (stored as its
// orientation, like the full image), libjxl 0.7 at preview_distance and a low effort.
// The encoder pool calls attach() on the worker that just saved the frame, before it
// reports the file, so the CamEvent can say whether a preview exists.
//
// Threads: attach() runs on encoder workers, several at once (each call has its own
// libjxl encoder); set() and settings() from any thread (the control thread's reload).
// Errors: attach() never throws; a failure is a message in SavedFrame::preview_error and
// the full image and its CamEvent go on unaffected.

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "core/frame.hpp"
#include "core/preview_geometry.hpp"
#include "io/encoder_pool.hpp"  // SavedFrame

namespace fg {

struct PreviewSettings {
    bool enabled = false;           ///< [delivery] mode = preview
    std::uint32_t long_side = 640;  ///< [delivery] preview_px
    double distance = 2.0;          ///< [delivery] preview_distance
};

/// libjxl 0.7 effort 3 ("falcon"): its fastest VarDCT, a few ms for a 640 px frame here.
inline constexpr int kPreviewEffort = 3;

/// One preview: the codestream, or the error.
struct MadePreview {
    std::vector<std::uint8_t> jxl;
    PreviewSize shown;  ///< as displayed (after the stored rotation)
    std::string error;  ///< empty on success
};

/// Shrinks `frame` (OpenCV INTER_AREA: each output pixel the mean of the area it covers)
/// and encodes it. Never throws.
MadePreview make_preview(const Frame& frame, const PreviewSettings& settings);

class PreviewEncoder {
  public:
    /// Also makes OpenCV run single-threaded in this process (see the .cpp); construct it
    /// before the encoder workers start.
    PreviewEncoder(std::string tower, PreviewSettings settings);

    /// Live reload: frames saved from now on use `settings`. Any thread.
    void set(PreviewSettings settings);
    PreviewSettings settings() const;

    /// When enabled: fills saved.preview with the Preview payload (core/preview_message)
    /// of `frame`, or saved.preview_error. Encoder worker thread; never throws.
    void attach(const Frame& frame, SavedFrame& saved) const;

  private:
    const std::string tower_;
    mutable std::mutex mu_;
    PreviewSettings settings_;  // guarded by mu_
};

}  // namespace fg
