#include "hatch/bake/tam.hpp"

namespace hatch::bake {

size_t Tam::mipOffset(uint32_t mip) const {
    size_t offset = 0;
    for (uint32_t m = 0; m < mip; ++m)
        offset += size_t(mipSize(m)) * mipSize(m) * toneCount;
    return offset;
}

std::span<const uint8_t> Tam::image(uint32_t tone, uint32_t mip) const {
    const size_t n = size_t(mipSize(mip)) * mipSize(mip);
    return {texels.data() + mipOffset(mip) + n * tone, n};
}

std::span<uint8_t> Tam::image(uint32_t tone, uint32_t mip) {
    const size_t n = size_t(mipSize(mip)) * mipSize(mip);
    return {texels.data() + mipOffset(mip) + n * tone, n};
}

Tam makeEmptyTam(const TamSpec& spec) {
    Tam tam;
    tam.spec = spec;
    tam.toneCount = spec.toneCount;
    tam.finestSize = spec.finestSize;
    tam.mipCount = hatch::bake::mipCount(spec);
    tam.texels.assign(tam.mipOffset(tam.mipCount), 255);
    tam.report.resize(size_t(spec.toneCount) * spec.levelCount);
    return tam;
}

void boxFilterSmallMips(Tam& tam) {
    for (uint32_t mip = tam.spec.levelCount; mip < tam.mipCount; ++mip) {
        const uint32_t size = tam.mipSize(mip);
        for (uint32_t t = 0; t < tam.toneCount; ++t) {
            auto src = std::span<const uint8_t>(tam.image(t, mip - 1));
            auto dst = tam.image(t, mip);
            const uint32_t srcSize = size * 2;
            for (uint32_t y = 0; y < size; ++y)
                for (uint32_t x = 0; x < size; ++x) {
                    const uint32_t sum =
                        src[(2 * y) * srcSize + 2 * x] + src[(2 * y) * srcSize + 2 * x + 1] +
                        src[(2 * y + 1) * srcSize + 2 * x] + src[(2 * y + 1) * srcSize + 2 * x + 1];
                    dst[y * size + x] = static_cast<uint8_t>((sum + 2) / 4);
                }
        }
    }
}

} // namespace hatch::bake
