#include "ctl_panorama.hpp"

#include <jxl/decode.h>
#include <jxl/decode_cxx.h>
#include <png.h>

#include <iostream>
#include <vector>

#include "core/messages.hpp"
#include "core/panorama_message.hpp"
#include "core/time.hpp"

namespace fg::ctl {
namespace {

struct Pixels {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::uint32_t channels = 1;  ///< 1 grey, 3 RGB
    std::vector<std::uint8_t> data;
    bool empty() const { return data.empty(); }
};

// The codestream's pixels as 8-bit grey or RGB (the panorama has no alpha and the
// identity orientation); "" or what failed.
std::string decode(std::string_view jxl, Pixels& out) {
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
                out.width = info.xsize;
                out.height = info.ysize;
                out.channels = format.num_channels;
                out.data.assign(std::size_t{out.width} * out.height * out.channels, 0);
                break;
            case JXL_DEC_NEED_IMAGE_OUT_BUFFER: {
                std::size_t need = 0;
                if (out.empty() ||
                    JxlDecoderImageOutBufferSize(dec.get(), &format, &need) != JXL_DEC_SUCCESS ||
                    need != out.data.size() ||
                    JxlDecoderSetImageOutBuffer(dec.get(), &format, out.data.data(), need) !=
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

// libpng's simplified API: the whole image in one call, errors as text.
std::string write_png(const std::string& path, const Pixels& p) {
    png_image image{};
    image.version = PNG_IMAGE_VERSION;
    image.width = p.width;
    image.height = p.height;
    image.format = p.channels == 1 ? PNG_FORMAT_GRAY : PNG_FORMAT_RGB;
    if (png_image_write_to_file(&image, path.c_str(), 0, p.data.data(), 0, nullptr) != 0) return "";
    std::string why = image.message;
    png_image_free(&image);
    return why.empty() ? "libpng failed" : why;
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
    Pixels image;
    if (std::string err = decode(parsed->jxl, image); !err.empty())
        throw CtlError(kExUnavailable, "panorama on " + m->topic + ": " + err);
    if (std::string err = write_png(o.output, image); !err.empty())
        throw CtlError(kExUsage, "cannot write " + o.output + " as PNG: " + err);
    std::cout << "wrote " << o.output << ": camera " << parsed->header.camera << ", " << image.width
              << "x" << image.height << ", lap " << parsed->header.lap << ", "
              << parsed->header.stops.size() << " stops, image " << parsed->header.timestamp
              << std::endl;
    return kExOk;
}

}  // namespace fg::ctl
