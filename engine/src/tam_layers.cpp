#include "tam_layers.hpp"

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
    std::vector<uint8_t> out(texels.size() * 2);
    size_t offset = 0;
    for (uint32_t m = 0; m < mipLevels; ++m) {
        const size_t area = size_t(size >> m) * (size >> m);
        for (uint32_t k = 0; k < layers; ++k) {
            const uint8_t* darker = texels.data() + offset + area * k;
            const uint8_t* lighter = k > 0 ? darker - area : nullptr;
            uint8_t* dst = out.data() + 2 * (offset + area * k);
            for (size_t i = 0; i < area; ++i) {
                dst[2 * i] = lighter ? lighter[i] : 255;
                dst[2 * i + 1] = darker[i];
            }
        }
        offset += area * layers;
    }
    return out;
}

} // namespace hatch::detail
