// TamTexture: a Tonal Art Map as the renderer takes it, independent of how it was made (the
// baker, a KTX2 file, or the caller's own data).
#pragma once

#include <cstdint>
#include <span>

namespace hatch {

/// A Tonal Art Map ready to sample: R8 intensities (255 = white paper), `layers` tones from
/// light to dark, a full mip chain from `size` down to 1×1. Texels are mip-major: for mip m,
/// for layer t, (size >> m)² bytes row-major (the layout of hatch::bake::Tam and of KTX2).
struct TamTexture {
    uint32_t size = 0;
    uint32_t layers = 0;
    uint32_t mipLevels = 0;
    std::span<const uint8_t> texels;
};

} // namespace hatch
