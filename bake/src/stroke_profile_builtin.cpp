#include "hatch/bake/stroke_profile.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::bake {

StrokeProfile builtinPenProfile() {
    // A pen stroke: pressure rises over the first sixth of the length and falls over the
    // last sixth (ink 55% → 100%), and the rim of the nib carries a little less ink than
    // its centre (92% at the edge). The edges themselves are anti-aliased analytically.
    StrokeProfile p;
    p.width = 96;
    p.height = 16;
    p.darkness.resize(size_t(p.width) * p.height);
    for (uint32_t y = 0; y < p.height; ++y)
        for (uint32_t x = 0; x < p.width; ++x) {
            const double u = (x + 0.5) / p.width;
            const double v = (y + 0.5) / p.height * 2.0 - 1.0;
            const double end = std::min(u, 1.0 - u) * 6.0; // 0 at the tips, ≥1 inside
            const double pressure = 0.55 + 0.45 * std::clamp(end, 0.0, 1.0);
            const double rim = 1.0 - 0.08 * v * v;
            p.darkness[y * p.width + x] = static_cast<uint8_t>(std::lround(255.0 * pressure * rim));
        }
    return p;
}

StrokeProfile uniformProfile() {
    StrokeProfile p;
    p.width = 1;
    p.height = 1;
    p.darkness = {255};
    return p;
}

} // namespace hatch::bake
