// The TAM as the renderer samples it. Each tone of the Appendix B blend mixes two adjacent
// tones (white paper counting as the lightest), so the renderer stores them as pairs: layer
// k of an R8G8 array holds tone k - 1 (255 for k = 0) in R and tone k in G, and one trilinear
// sample fetches both sides of a blend.
#pragma once

#include "hatch/renderer.hpp"

#include <cstdint>
#include <vector>

namespace hatch::detail {

/// The box-filtered twin of a TAM (R8, same layout as TamTexture::texels): each mip is the
/// 2×2 average of the mip above, from the finest level down (what an ordinary mipmapped
/// texture of the finest level holds).
std::vector<uint8_t> boxFilteredMips(const TamTexture& tam);

/// R8 tone layers (TamTexture layout, mip-major) → R8G8 pair layers, mip-major, `layers`
/// pairs per mip.
std::vector<uint8_t> tonePairs(std::span<const uint8_t> texels, uint32_t size, uint32_t layers,
                               uint32_t mipLevels);

} // namespace hatch::detail
