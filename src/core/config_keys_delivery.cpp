#include "core/config_keys_delivery.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

namespace {

GlobalKey mode_key() {
    return enum_key<Config>(
        {"delivery", "mode", "",
         "what is sent of each saved image besides its CamEvent: none, preview (a small JPEG XL "
         "on Preview/<camera>) or full (the file itself, in chunks on Image/<camera>)"},
        std::vector<std::pair<std::string, DeliveryMode>>{{"none", DeliveryMode::EventsOnly},
                                                          {"preview", DeliveryMode::Preview},
                                                          {"full", DeliveryMode::Full}},
        [](Config& c) -> DeliveryMode& { return c.delivery.mode; }, "none");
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
        int_key<Config>({"delivery", "chunk_kb", "KiB",
                         "size of each Image chunk (full mode and fetch), of files queued from "
                         "now on"},
                        1, 65536, [](Config& c) -> int& { return c.delivery.chunk_kb; }),
        int_key<Config>({"delivery", "max_kbps", "kbit/s",
                         "rate cap of the Image chunks (CamEvents and Status always go first); "
                         "0 = no cap"},
                        0, 10000000, [](Config& c) -> int& { return c.delivery.max_kbps; }),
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
