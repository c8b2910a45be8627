// DarknessImage sampling and conversion.
#include "hatch/mapping_quality/screen_image.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::mapping_quality {

float DarknessImage::sample(double x, double y) const {
    const double fx = std::clamp(x - 0.5, 0.0, double(width - 1));
    const double fy = std::clamp(y - 0.5, 0.0, double(height - 1));
    const uint32_t x0 = uint32_t(fx), y0 = uint32_t(fy);
    const uint32_t x1 = std::min(x0 + 1, width - 1), y1 = std::min(y0 + 1, height - 1);
    const float tx = float(fx - x0), ty = float(fy - y0);
    const float top = at(x0, y0) * (1 - tx) + at(x1, y0) * tx;
    const float bottom = at(x0, y1) * (1 - tx) + at(x1, y1) * tx;
    return top * (1 - ty) + bottom * ty;
}

DarknessImage darknessFromRgba(std::span<const uint8_t> rgba, uint32_t width, uint32_t height) {
    DarknessImage image{width, height, std::vector<float>(size_t(width) * height, 0.0f)};
    const size_t pixels = std::min(image.darkness.size(), rgba.size() / 4);
    for (size_t i = 0; i < pixels; ++i) {
        const float luminance =
            (0.2126f * rgba[i * 4] + 0.7152f * rgba[i * 4 + 1] + 0.0722f * rgba[i * 4 + 2]) /
            255.0f;
        image.darkness[i] = 1.0f - luminance;
    }
    return image;
}

} // namespace hatch::mapping_quality
