// decodePng: PNG bytes to pixels through libpng with error and warning handlers of our own,
// so a damaged file is an error value and libpng never prints to stderr (OpenImageIO's PNG
// reader leaves libpng's default handlers, which do).
#pragma once

#include "hatch/result.hpp"

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

namespace hatch::bake {

/// The PNG signature (8 bytes).
bool isPng(std::span<const uint8_t> bytes);

struct PngPixels {
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t channels = 0;        ///< 1 grey, 2 grey + alpha, 3 RGB, 4 RGBA (palettes expanded)
    uint32_t bitDepth = 8;        ///< 8, or 16 (samples in native byte order)
    int alphaChannel = -1;        ///< channels - 1 when there is alpha (tRNS becomes alpha)
    std::vector<uint8_t> samples; ///< rows top first, width * channels samples each
};

/// Called with the width, height and channel count (after the transforms) before any pixel is
/// decoded; an error stops the decoding and is decodePng's error.
using PngSizeCheck =
    std::function<Result<void>(uint32_t width, uint32_t height, uint32_t channels)>;

/// Decodes the first image of a PNG, after `check` has accepted its size. With `eightBit`,
/// 16-bit samples are scaled (rounded) to 8 bits. Errors carry libpng's message ("PNG: ...");
/// warnings are ignored.
Result<PngPixels> decodePng(std::span<const uint8_t> bytes, const PngSizeCheck& check,
                            bool eightBit);

} // namespace hatch::bake
