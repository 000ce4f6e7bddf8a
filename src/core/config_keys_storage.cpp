#include "core/config_keys_storage.hpp"

#include "core/config_key_kinds.hpp"

namespace fg::config {

std::vector<GlobalKey> storage_retention_keys() {
    auto field = [](auto member) {
        return [member](Config& c) -> int& { return c.storage.*member; };
    };
    using S = Config::Storage;
    return {
        int_key<Config>({"storage", "max_total_mb", "MiB",
                         "the images under root never exceed this; oldest deleted first; 0 = "
                         "no limit"},
                        0, 100000000, field(&S::max_total_mb)),
        int_key<Config>({"storage", "min_free_mb", "MiB",
                         "free space on root's filesystem never drops below this; oldest "
                         "deleted first; 0 = no limit"},
                        0, 100000000, field(&S::min_free_mb)),
        int_key<Config>({"storage", "max_age_days", "days",
                         "images older than this are deleted (never a camera's newest); 0 = "
                         "keep forever"},
                        0, 36500, field(&S::max_age_days)),
    };
}

}  // namespace fg::config
