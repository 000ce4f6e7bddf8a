#include "core/config_keys_delivery.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

namespace {

// `full` is a word of issue 14's contract but not built yet: say so instead of the
// generic "must be one of", so an operator does not hunt for a typo.
GlobalKey mode_key() {
    auto spec = enum_key<Config>(
        {"delivery", "mode", "",
         "what is sent of each saved image besides its CamEvent: none, or preview (a small "
         "JPEG XL on Preview/<camera>)"},
        std::vector<std::pair<std::string, DeliveryMode>>{{"none", DeliveryMode::EventsOnly},
                                                          {"preview", DeliveryMode::Preview}},
        [](Config& c) -> DeliveryMode& { return c.delivery.mode; }, "none");
    spec.set = [generic = spec.set, allowed = spec.allowed](
                   Config& c, std::string_view v) -> std::optional<std::string> {
        if (iequals(v, "full"))
            return "must be " + allowed + " (full, chunked file delivery, is not built yet)";
        return generic(c, v);
    };
    return spec;
}

}  // namespace

std::vector<GlobalKey> delivery_keys() {
    return {
        mode_key(),
        int_key<Config>({"delivery", "preview_px", "px",
                         "the preview's long side; a smaller frame is sent at its own size"},
                        32, 4096, [](Config& c) -> int& { return c.delivery.preview_px; }),
        num_key<Config>({"delivery", "preview_distance", "",
                         "the preview's JPEG XL Butteraugli distance (lossy; 1 = visually "
                         "lossless, higher = smaller)"},
                        {0.1, 25},
                        [](Config& c) -> double& { return c.delivery.preview_distance; }),
        int_choice_key<Config>(
            {"delivery", "preview_qos", "", "MQTT QoS of the Preview messages (never retained)"},
            {0, 1}, [](Config& c) -> int& { return c.delivery.preview_qos; }),
        enum_key<Config>(
            {"delivery", "panorama", "",
             "after each lap of a [sweep] headings plan, one 360-degree strip per "
             "camera, saved under <root>/panorama/ and retained on "
             "Panorama/<camera>"},
            std::vector<std::pair<std::string, bool>>{{"true", true}, {"false", false}},
            [](Config& c) -> bool& { return c.delivery.panorama; }, "true"),
        int_key<Config>({"delivery", "panorama_height", "px",
                         "the panorama's height: each stop's frame is shrunk to it"},
                        32, 2048, [](Config& c) -> int& { return c.delivery.panorama_height; }),
        int_key<Config>({"delivery", "panorama_keep", "",
                         "panoramas kept per camera; older ones are deleted after each save"},
                        1, 100000, [](Config& c) -> int& { return c.delivery.panorama_keep; }),
    };
}

}  // namespace fg::config
