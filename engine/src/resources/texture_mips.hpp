// Mip chains of RGBA8 surface textures, built on the CPU: each level halves the one above
// (floor, at least 1 texel) with a 2×2 box filter, averaged in linear light for sRGB data.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace hatch::detail {

/// Number of levels in a full chain from width × height down to 1 × 1.
uint32_t fullMipCount(uint32_t width, uint32_t height);

/// Every level of the chain, mip-major and tightly packed (level 0 is `rgba` itself).
std::vector<uint8_t> rgbaMipChain(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                                  bool srgb);

} // namespace hatch::detail
