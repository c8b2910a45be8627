#include "resources/tam_layers.hpp"

#include <algorithm>

namespace hatch::detail {

std::vector<uint8_t> boxFilteredMips(const TamTexture& tam) {
    std::vector<uint8_t> out(tam.texels.begin(), tam.texels.end());
    size_t offset = 0;
    for (uint32_t m = 0; m + 1 < tam.mipLevels; ++m) {
        const uint32_t size = tam.size >> m;
        const uint32_t half = size / 2;
        const size_t next = offset + size_t(size) * size * tam.layers;
        for (uint32_t t = 0; t < tam.layers; ++t) {
            const uint8_t* src = out.data() + offset + size_t(size) * size * t;
            uint8_t* dst = out.data() + next + size_t(half) * half * t;
            for (uint32_t y = 0; y < half; ++y)
                for (uint32_t x = 0; x < half; ++x) {
                    const uint32_t sum = src[2 * y * size + 2 * x] + src[2 * y * size + 2 * x + 1] +
                                         src[(2 * y + 1) * size + 2 * x] +
                                         src[(2 * y + 1) * size + 2 * x + 1];
                    dst[y * half + x] = uint8_t((sum + 2) / 4);
                }
        }
        offset = next;
    }
    return out;
}

std::vector<uint8_t> tonePairs(std::span<const uint8_t> texels, uint32_t size, uint32_t layers,
                               uint32_t mipLevels) {
    std::vector<uint8_t> out(texels.size() * 4);
    size_t offset = 0;
    for (uint32_t m = 0; m < mipLevels; ++m) {
        const size_t area = size_t(size >> m) * (size >> m);
        const uint8_t* tones = texels.data() + offset;
        // E[j] for j in -2 … layers: white below the lightest tone, the darkest above.
        auto extended = [&](int j, size_t i) -> int {
            if (j < 0)
                return 255;
            return tones[area * size_t(std::min(j, int(layers) - 1)) + i];
        };
        auto wide = [&](int j, size_t i) {
            return (extended(j - 1, i) + 2 * extended(j, i) + extended(j + 1, i) + 2) / 4;
        };
        for (uint32_t k = 0; k < layers; ++k) {
            uint8_t* dst = out.data() + 4 * (offset + area * k);
            for (size_t i = 0; i < area; ++i) {
                dst[4 * i + 0] = uint8_t(extended(int(k) - 1, i));
                dst[4 * i + 1] = uint8_t(extended(int(k), i));
                dst[4 * i + 2] = uint8_t(wide(int(k) - 1, i));
                dst[4 * i + 3] = uint8_t(wide(int(k), i));
            }
        }
        offset += area * layers;
    }
    return out;
}

} // namespace hatch::detail
