#include "io/camera/aravis_debayer.hpp"

#include <stdexcept>

namespace fg {

namespace {

// Parity of the red site's column and row.
struct RedSite {
    std::uint32_t x;
    std::uint32_t y;
};

RedSite red_site(BayerPattern p) {
    switch (p) {
        case BayerPattern::RG:
            return {0, 0};
        case BayerPattern::GR:
            return {1, 0};
        case BayerPattern::GB:
            return {0, 1};
        case BayerPattern::BG:
            return {1, 1};
    }
    return {0, 0};
}

// Mirrored access keeps a neighbour's parity, so the site formulas hold at the borders.
class Mosaic {
  public:
    Mosaic(const std::uint8_t* src, std::uint32_t w, std::uint32_t h) : src_(src), w_(w), h_(h) {}
    int at(long x, long y) const {
        if (x < 0) x = 1;
        if (x >= static_cast<long>(w_)) x = static_cast<long>(w_) - 2;
        if (y < 0) y = 1;
        if (y >= static_cast<long>(h_)) y = static_cast<long>(h_) - 2;
        return src_[static_cast<std::size_t>(y) * w_ + static_cast<std::size_t>(x)];
    }
    std::uint8_t cross(long x, long y) const {
        return static_cast<std::uint8_t>(
            (at(x - 1, y) + at(x + 1, y) + at(x, y - 1) + at(x, y + 1) + 2) / 4);
    }
    std::uint8_t diagonal(long x, long y) const {
        return static_cast<std::uint8_t>(
            (at(x - 1, y - 1) + at(x + 1, y - 1) + at(x - 1, y + 1) + at(x + 1, y + 1) + 2) / 4);
    }
    std::uint8_t horizontal(long x, long y) const {
        return static_cast<std::uint8_t>((at(x - 1, y) + at(x + 1, y) + 1) / 2);
    }
    std::uint8_t vertical(long x, long y) const {
        return static_cast<std::uint8_t>((at(x, y - 1) + at(x, y + 1) + 1) / 2);
    }

  private:
    const std::uint8_t* src_;
    std::uint32_t w_, h_;
};

}  // namespace

std::optional<BayerPattern> bayer_pattern(std::string_view name) {
    if (name == "BayerRG8") return BayerPattern::RG;
    if (name == "BayerGR8") return BayerPattern::GR;
    if (name == "BayerGB8") return BayerPattern::GB;
    if (name == "BayerBG8") return BayerPattern::BG;
    return std::nullopt;
}

void debayer_bilinear(const std::uint8_t* src, std::uint32_t width, std::uint32_t height,
                      BayerPattern pattern, std::vector<std::uint8_t>& rgb) {
    if (width < 2 || height < 2) throw std::invalid_argument("debayer: image smaller than 2x2");
    const RedSite red = red_site(pattern);
    const Mosaic m(src, width, height);
    rgb.resize(static_cast<std::size_t>(width) * height * 3);
    std::uint8_t* out = rgb.data();
    for (long y = 0; y < static_cast<long>(height); ++y) {
        const bool red_row = (static_cast<std::uint32_t>(y) & 1U) == red.y;
        for (long x = 0; x < static_cast<long>(width); ++x, out += 3) {
            const bool red_col = (static_cast<std::uint32_t>(x) & 1U) == red.x;
            const auto here = static_cast<std::uint8_t>(m.at(x, y));
            if (red_row && red_col) {  // R site
                out[0] = here, out[1] = m.cross(x, y), out[2] = m.diagonal(x, y);
            } else if (!red_row && !red_col) {  // B site
                out[0] = m.diagonal(x, y), out[1] = m.cross(x, y), out[2] = here;
            } else if (red_row) {  // G site between reds (left/right) and blues (up/down)
                out[0] = m.horizontal(x, y), out[1] = here, out[2] = m.vertical(x, y);
            } else {  // G site between blues (left/right) and reds (up/down)
                out[0] = m.vertical(x, y), out[1] = here, out[2] = m.horizontal(x, y);
            }
        }
    }
}

}  // namespace fg
