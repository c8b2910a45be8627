// The TAM as the renderer samples it. Each tone of the Appendix B blend mixes two adjacent
// tones (white paper counting as the lightest), so the renderer stores them as pairs, with
// the same pair filtered across tones beside it: layer k of an RGBA8 array holds
//   R: tone k - 1 (white for k = 0)       G: tone k
//   B: wide(k - 1)                        A: wide(k)
// where wide(j) = (E[j-1] + 2 E[j] + E[j+1]) / 4 over the tones extended with white below
// and the darkest tone above: the blend box-filtered over two columns, at column j. One
// trilinear sample fetches both sides of a blend and their filtered versions, which the
// filtered tone path mixes in where a pixel spans more than one column.
#pragma once

#include "hatch/renderer.hpp"

#include <cstdint>
#include <vector>

namespace hatch::detail {

/// The box-filtered twin of a TAM (R8, same layout as TamTexture::texels): each mip is the
/// 2×2 average of the mip above, from the finest level down (what an ordinary mipmapped
/// texture of the finest level holds).
std::vector<uint8_t> boxFilteredMips(const TamTexture& tam);

/// R8 tone layers (TamTexture layout, mip-major) → RGBA8 pair layers as above, mip-major,
/// `layers` per mip.
std::vector<uint8_t> tonePairs(std::span<const uint8_t> texels, uint32_t size, uint32_t layers,
                               uint32_t mipLevels);

} // namespace hatch::detail
