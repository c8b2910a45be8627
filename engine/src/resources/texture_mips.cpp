#include "resources/texture_mips.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace hatch::detail {

namespace {

float srgbToLinear(float c) {
    return c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
}

float linearToSrgb(float c) {
    return c <= 0.0031308f ? c * 12.92f : 1.055f * std::pow(c, 1.0f / 2.4f) - 0.055f;
}

/// Byte → linear value, per channel kind (alpha is always linear).
struct Decoder {
    std::array<float, 256> colour{};
    bool srgb = false;

    explicit Decoder(bool isSrgb) : srgb(isSrgb) {
        for (int i = 0; i < 256; ++i)
            colour[size_t(i)] = isSrgb ? srgbToLinear(float(i) / 255.0f) : float(i) / 255.0f;
    }
    float decode(uint8_t byte, int channel) const {
        return channel == 3 ? float(byte) / 255.0f : colour[byte];
    }
    uint8_t encode(float value, int channel) const {
        const float v = channel == 3 || !srgb ? value : linearToSrgb(value);
        return uint8_t(std::clamp(std::lround(v * 255.0f), 0L, 255L));
    }
};

} // namespace

uint32_t fullMipCount(uint32_t width, uint32_t height) {
    uint32_t count = 1;
    for (uint32_t s = std::max(width, height); s > 1; s >>= 1)
        ++count;
    return count;
}

std::vector<uint8_t> rgbaMipChain(uint32_t width, uint32_t height, std::span<const uint8_t> rgba,
                                  bool srgb) {
    const Decoder decoder(srgb);
    std::vector<uint8_t> out(rgba.begin(), rgba.end());
    size_t offset = 0;
    uint32_t w = width, h = height;
    const uint32_t levels = fullMipCount(width, height);
    for (uint32_t level = 1; level < levels; ++level) {
        const uint32_t nw = std::max(1u, w / 2), nh = std::max(1u, h / 2);
        const size_t next = out.size();
        out.resize(next + size_t(nw) * nh * 4);
        for (uint32_t y = 0; y < nh; ++y)
            for (uint32_t x = 0; x < nw; ++x)
                for (int c = 0; c < 4; ++c) {
                    // The 2×2 source block, clamped where a dimension is already 1.
                    float sum = 0;
                    for (uint32_t dy = 0; dy < 2; ++dy)
                        for (uint32_t dx = 0; dx < 2; ++dx) {
                            const uint32_t sx = std::min(2 * x + dx, w - 1);
                            const uint32_t sy = std::min(2 * y + dy, h - 1);
                            sum += decoder.decode(
                                out[offset + (size_t(sy) * w + sx) * 4 + size_t(c)], c);
                        }
                    out[next + (size_t(y) * nw + x) * 4 + size_t(c)] = decoder.encode(sum / 4, c);
                }
        offset = next;
        w = nw;
        h = nh;
    }
    return out;
}

} // namespace hatch::detail
