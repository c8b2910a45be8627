// The images the mapping-quality measures work on: a rendered frame as darkness per pixel, and
// which pixels show the measured object.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace hatch::mapping_quality {

/// Darkness (1 - luminance, 0 white … 1 black) per pixel, row-major, top row first.
struct DarknessImage {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<float> darkness; ///< width × height

    float at(uint32_t x, uint32_t y) const { return darkness[size_t(y) * width + x]; }
    /// Bilinear sample at (x, y) in pixel units (pixel centres at integer + 0.5), clamped to
    /// the image.
    float sample(double x, double y) const;
};

/// The darkness of RGBA8 pixels (Rec. 709 luminance of the 8-bit values).
DarknessImage darknessFromRgba(std::span<const uint8_t> rgba, uint32_t width, uint32_t height);

/// Which pixels the object covers, row-major, top row first.
struct CoverageMask {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> covered; ///< width × height, 1 where covered

    bool at(uint32_t x, uint32_t y) const { return covered[size_t(y) * width + x] != 0; }
};

/// A rectangle of pixels: [x, x + width) × [y, y + height).
struct PixelRect {
    uint32_t x = 0;
    uint32_t y = 0;
    uint32_t width = 0;
    uint32_t height = 0;
};

} // namespace hatch::mapping_quality
