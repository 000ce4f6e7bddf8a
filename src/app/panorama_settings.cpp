#include "app/panorama_settings.hpp"

#include "core/sweep_plan_config.hpp"

namespace fg {

PanoramaSettings panorama_settings(const Config& c) {
    PanoramaSettings s;
    s.enabled = c.delivery.panorama;
    s.tile_height = static_cast<std::uint32_t>(c.delivery.panorama_height);
    s.keep = static_cast<std::size_t>(c.delivery.panorama_keep);
    const SweepPlanSettings plan = sweep_plan_settings(c);
    if (plan.kind == SweepKind::Headings)
        for (const SweepStop& stop : plan.stops)
            s.stops.push_back(stop.heading_deg);
    return s;
}

}  // namespace fg
