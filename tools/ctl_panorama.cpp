#include "ctl_panorama.hpp"

#include <jxl/decode.h>
#include <jxl/decode_cxx.h>

#include <iostream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/messages.hpp"
#include "core/panorama_message.hpp"
#include "core/time.hpp"

namespace fg::ctl {
namespace {

// The codestream's pixels as 8-bit grey or RGB (the panorama has no alpha and the
// identity orientation); "" or what failed.
std::string decode(std::string_view jxl, cv::Mat& out) {
    JxlDecoderPtr dec = JxlDecoderMake(nullptr);
    if (!dec || JxlDecoderSubscribeEvents(dec.get(), JXL_DEC_BASIC_INFO | JXL_DEC_FULL_IMAGE) !=
                    JXL_DEC_SUCCESS)
        return "libjxl decoder could not be set up";
    JxlDecoderSetInput(dec.get(), reinterpret_cast<const std::uint8_t*>(jxl.data()), jxl.size());
    JxlDecoderCloseInput(dec.get());
    JxlBasicInfo info{};
    JxlPixelFormat format{1, JXL_TYPE_UINT8, JXL_NATIVE_ENDIAN, 0};
    while (true) {
        switch (JxlDecoderProcessInput(dec.get())) {
            case JXL_DEC_BASIC_INFO:
                if (JxlDecoderGetBasicInfo(dec.get(), &info) != JXL_DEC_SUCCESS)
                    return "JxlDecoderGetBasicInfo failed";
                format.num_channels = info.num_color_channels == 1 ? 1 : 3;
                out.create(static_cast<int>(info.ysize), static_cast<int>(info.xsize),
                           format.num_channels == 1 ? CV_8UC1 : CV_8UC3);
                break;
            case JXL_DEC_NEED_IMAGE_OUT_BUFFER: {
                std::size_t need = 0;
                if (out.empty() ||
                    JxlDecoderImageOutBufferSize(dec.get(), &format, &need) != JXL_DEC_SUCCESS ||
                    need != out.total() * out.elemSize() ||
                    JxlDecoderSetImageOutBuffer(dec.get(), &format, out.data, need) !=
                        JXL_DEC_SUCCESS)
                    return "libjxl refused the output buffer";
                break;
            }
            case JXL_DEC_FULL_IMAGE:
                break;
            case JXL_DEC_SUCCESS:
                return out.empty() ? "no image in the codestream" : "";
            case JXL_DEC_NEED_MORE_INPUT:
                return "the JPEG XL codestream is truncated";
            default:
                return "not a valid JPEG XL codestream";
        }
    }
}

}  // namespace

int run_panorama(const Options& o, Client& client) {
    const std::string prefix = topic_for(o.tower, "Panorama/");
    client.subscribe(o.camera.empty() ? prefix + "+" : prefix + o.camera);
    const auto m = client.next(
        [&](const Message& msg) {
            return o.camera.empty() ? msg.topic.starts_with(prefix)
                                    : msg.topic == prefix + o.camera;
        },
        ms_from_seconds(o.timeout_s));
    if (!m) {
        const std::string which = o.camera.empty() ? "any camera" : "camera " + o.camera;
        throw CtlError(kExTimeout,
                       "no panorama of " + which + " retained for tower " + o.tower + " within " +
                           std::to_string(static_cast<int>(o.timeout_s)) +
                           " s (is [delivery] panorama on, the [sweep] plan a headings plan, "
                           "and has a lap completed since the broker started?)");
    }
    std::string error;
    const auto parsed = parse_panorama_payload(m->payload, error);
    if (!parsed) throw CtlError(kExUnavailable, "on " + m->topic + ": " + error);
    cv::Mat image;
    if (std::string err = decode(parsed->jxl, image); !err.empty())
        throw CtlError(kExUnavailable, "panorama on " + m->topic + ": " + err);
    if (image.channels() == 3) cv::cvtColor(image, image, cv::COLOR_RGB2BGR);  // OpenCV's order
    bool written = false;
    try {
        written = cv::imwrite(o.output, image);
    } catch (const cv::Exception& e) {
        throw CtlError(kExUsage, "cannot write " + o.output + ": " + e.what());
    }
    if (!written) throw CtlError(kExUsage, "cannot write " + o.output + " as PNG");
    std::cout << "wrote " << o.output << ": camera " << parsed->header.camera << ", " << image.cols
              << "x" << image.rows << ", lap " << parsed->header.lap << ", "
              << parsed->header.stops.size() << " stops, image " << parsed->header.timestamp
              << std::endl;
    return kExOk;
}

}  // namespace fg::ctl
