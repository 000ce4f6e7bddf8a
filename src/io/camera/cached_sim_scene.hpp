#pragma once
// A SimScene that draws each view once (issue 12 item 2). Rendering a 5 MP frame of
// the procedural scene costs about 40 ms of a core, so in the simulator the "camera"
// ate the cores the encoders need; a tower at rest, or a sweep's fixed stops lap after
// lap, asks for the same views again and again. The scene is a pure function of the
// heading, the format and the size (sim/scene_renderer.hpp), so a cached view is the
// same bytes a fresh render gives: determinism is kept, and a hit costs one copy.
//
// The cache is bounded in bytes; the least recently used view goes first. Headings
// are compared exactly: the simulated gimbal rests on the exact commanded value. While
// it settles it wobbles through headings never seen again, so a view is kept only
// when it is asked for the second time (the first miss just remembers its key): the
// unique views of a settling gimbal cannot push out the views of its stops.
//
// Threads: render() runs on every sim camera's thread at once; one mutex guards the
// cache, and a miss renders outside it. A hit copies outside it too: a view is shared
// (immutable) between the cache and the copies in progress, so evicting it while a
// camera still copies it is safe.

#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "io/camera/sim_scene.hpp"

namespace fg {

class CachedSimScene final : public SimScene {
  public:
    struct Stats {
        std::uint64_t hits = 0;
        std::uint64_t misses = 0;
        std::size_t bytes = 0;  ///< held now
        std::size_t views = 0;  ///< held now
    };

    /// `max_bytes` 0 keeps nothing (every call renders).
    CachedSimScene(std::shared_ptr<const SimScene> inner, std::size_t max_bytes);

    std::uint32_t max_side() const override { return inner_->max_side(); }
    void render(double heading_deg, PixelFormat fmt, std::uint32_t w, std::uint32_t h,
                std::vector<std::uint8_t>& pixels) const override;
    Stats stats() const;

  private:
    using Key = std::tuple<double, PixelFormat, std::uint32_t, std::uint32_t>;
    struct View {
        Key key;
        std::shared_ptr<const std::vector<std::uint8_t>> pixels;
    };

    bool copy_cached(const Key& key, std::vector<std::uint8_t>& pixels) const;
    /// The cached view, now the most recently used; null on a miss (counted).
    std::shared_ptr<const std::vector<std::uint8_t>> find(const Key& key) const;
    void keep(const Key& key, const std::vector<std::uint8_t>& pixels) const;

    static constexpr std::size_t kRememberedMisses = 256;

    std::shared_ptr<const SimScene> inner_;
    std::size_t max_bytes_;
    mutable std::list<Key> missed_;  ///< keys asked for once, newest first
    mutable std::mutex mu_;
    mutable std::list<View> views_;  ///< most recently used first
    mutable std::map<Key, std::list<View>::iterator> index_;
    mutable Stats stats_;
};

}  // namespace fg
