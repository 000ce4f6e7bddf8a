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
    };
}

}  // namespace fg::config
