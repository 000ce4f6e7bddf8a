#include "io/preview_encoder.hpp"

#include <exception>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <string_view>
#include <utility>

#include "core/messages.hpp"
#include "core/preview_message.hpp"
#include "io/jxl_encoder.hpp"

namespace fg {

namespace {

// The frame shrunk to `size`, same format and rotation. The source is only read.
Frame shrink(const Frame& frame, PreviewSize size) {
    const int type = frame.format == PixelFormat::Mono8 ? CV_8UC1 : CV_8UC3;
    const cv::Mat src(static_cast<int>(frame.height), static_cast<int>(frame.width), type,
                      const_cast<std::uint8_t*>(frame.pixels.data()));
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size.width) * size.height *
                                    static_cast<std::size_t>(channels(frame.format)));
    cv::Mat dst(static_cast<int>(size.height), static_cast<int>(size.width), type, bytes.data());
    cv::resize(src, dst, dst.size(), 0, 0, cv::INTER_AREA);  // writes into `bytes`
    Frame out;
    out.camera = frame.camera;
    out.format = frame.format;
    out.width = size.width;
    out.height = size.height;
    out.pixels = PixelBuffer(std::move(bytes));
    out.rotate = frame.rotate;
    out.tag = frame.tag;
    return out;
}

MadePreview encode_preview(const Frame& frame, const PreviewSettings& settings) {
    MadePreview made;
    const std::size_t need = static_cast<std::size_t>(frame.width) * frame.height *
                             static_cast<std::size_t>(channels(frame.format));
    const PreviewSize size = preview_size(frame.width, frame.height, settings.long_side);
    if (size.width == 0 || frame.pixels.size() < need) {
        made.error = "preview: frame " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + " has no complete pixels to shrink";
        return made;
    }
    const JxlSettings jxl{settings.distance, kPreviewEffort, JxlEncoderKind::Libjxl};
    JxlFrameEncoder encoder;  // per call: attach() runs on several workers at once
    const bool same = size.width == frame.width && size.height == frame.height;
    made.error = same ? encoder.encode(frame, jxl, made.jxl)
                      : encoder.encode(shrink(frame, size), jxl, made.jxl);
    if (!made.error.empty()) made.error = "preview: " + made.error;
    made.shown = displayed(size, frame.rotate);
    return made;
}

}  // namespace

MadePreview make_preview(const Frame& frame, const PreviewSettings& settings) {
    try {
        return encode_preview(frame, settings);
    } catch (const std::exception& e) {  // OpenCV or an allocation: the worker must go on
        MadePreview failed;
        failed.error = std::string("preview: ") + e.what();
        return failed;
    }
}

PreviewEncoder::PreviewEncoder(std::string tower, PreviewSettings settings)
    : tower_(std::move(tower)), settings_(settings) {
    // One thread per worker, like the encoders: OpenCV's own pool would add threads that
    // compete with the other workers for the same cores. Process-wide; called before the
    // workers start (the app's --display draws with its own code, not OpenCV's resize).
    cv::setNumThreads(0);
}

void PreviewEncoder::set(PreviewSettings settings) {
    std::lock_guard lock(mu_);
    settings_ = settings;
}

PreviewSettings PreviewEncoder::settings() const {
    std::lock_guard lock(mu_);
    return settings_;
}

void PreviewEncoder::attach(const Frame& frame, SavedFrame& saved) const {
    const PreviewSettings s = settings();
    if (!s.enabled) return;
    MadePreview made = make_preview(frame, s);
    if (!made.error.empty()) {
        saved.preview_error = std::move(made.error);
        return;
    }
    try {
        PreviewHeader h{event_id(tower_, saved.relative_path),
                        saved.camera,
                        saved.unix_ms,
                        made.shown.width,
                        made.shown.height,
                        0};
        const std::string_view jxl(reinterpret_cast<const char*>(made.jxl.data()), made.jxl.size());
        saved.preview = preview_payload(std::move(h), jxl);
    } catch (const std::exception& e) {
        saved.preview_error = std::string("preview: ") + e.what();
    }
}

}  // namespace fg
