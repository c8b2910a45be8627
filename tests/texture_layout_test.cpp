// White-box tests of how the renderer lays out textures: the TAM's tone pairs and its
// box-filtered twin, and surface-texture mip chains.
#include "resources/tam_layers.hpp"
#include "resources/texture_mips.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace {

using namespace hatch;
using namespace hatch::detail;

// A 4×4 TAM of 3 tones and 3 mips whose texel values encode (mip, tone, index).
std::vector<uint8_t> labelledTam() {
    std::vector<uint8_t> texels;
    for (uint32_t mip = 0; mip < 3; ++mip)
        for (uint32_t tone = 0; tone < 3; ++tone)
            for (uint32_t i = 0; i < (4u >> mip) * (4u >> mip); ++i)
                texels.push_back(uint8_t(mip * 60 + tone * 20 + i));
    return texels;
}

TEST(TonePairs, EachLayerHoldsBothTonesAndTheirToneFilteredVersions) {
    const std::vector<uint8_t> texels = labelledTam();
    const std::vector<uint8_t> pairs = tonePairs(texels, 4, 3, 3);
    ASSERT_EQ(pairs.size(), texels.size() * 4);
    size_t offset = 0;
    for (uint32_t mip = 0; mip < 3; ++mip) {
        const size_t area = (4u >> mip) * (4u >> mip);
        for (size_t i = 0; i < area; ++i) {
            // The tones at this texel, extended: white below, the darkest repeated above.
            auto e = [&](int j) {
                return j < 0 ? 255 : int(texels[offset + area * size_t(std::min(j, 2)) + i]);
            };
            auto wide = [&](int j) { return (e(j - 1) + 2 * e(j) + e(j + 1) + 2) / 4; };
            for (int k = 0; k < 3; ++k) {
                const uint8_t* p = &pairs[4 * (offset + area * size_t(k) + i)];
                EXPECT_EQ(p[0], e(k - 1)) << mip << " " << k << " " << i;
                EXPECT_EQ(p[1], e(k)) << mip << " " << k << " " << i;
                EXPECT_EQ(p[2], wide(k - 1)) << mip << " " << k << " " << i;
                EXPECT_EQ(p[3], wide(k)) << mip << " " << k << " " << i;
            }
        }
        offset += area * 3;
    }
    // Spot checks by hand: mip 0, texel 0 has tones 0, 20, 40.
    EXPECT_EQ(pairs[0], 255);                             // white before tone 0
    EXPECT_EQ(pairs[2], (255 + 510 + 0 + 2) / 4);         // wide(-1): white, white, tone 0
    EXPECT_EQ(pairs[4 * 32 + 3], (20 + 80 + 40 + 2) / 4); // layer 2 (texel 0), wide(2)
}

TEST(BoxFilteredMips, EachLevelAveragesTheOneAbove) {
    std::vector<uint8_t> texels = labelledTam();
    const TamTexture tam{4, 3, 3, texels};
    const std::vector<uint8_t> box = boxFilteredMips(tam);
    ASSERT_EQ(box.size(), texels.size());
    // Level 0 is unchanged; level 1 texel (x, y) of tone t averages level 0's 2×2 block.
    EXPECT_TRUE(std::equal(texels.begin(), texels.begin() + 48, box.begin()));
    for (uint32_t t = 0; t < 3; ++t)
        for (uint32_t y = 0; y < 2; ++y)
            for (uint32_t x = 0; x < 2; ++x) {
                const uint8_t* src = &box[16 * t];
                const int sum = src[2 * y * 4 + 2 * x] + src[2 * y * 4 + 2 * x + 1] +
                                src[(2 * y + 1) * 4 + 2 * x] + src[(2 * y + 1) * 4 + 2 * x + 1];
                EXPECT_EQ(box[48 + 4 * t + 2 * y + x], (sum + 2) / 4);
            }
    // The 1×1 level is the mean of the 2×2 one, not the TAM's own coarsest level.
    for (uint32_t t = 0; t < 3; ++t) {
        const uint8_t* l1 = &box[48 + 4 * t];
        EXPECT_EQ(box[60 + t], (l1[0] + l1[1] + l1[2] + l1[3] + 2) / 4);
        EXPECT_NE(box[60 + t], texels[60 + t]);
    }
}

TEST(SurfaceMips, FullChainOfAnyRectangle) {
    EXPECT_EQ(fullMipCount(1, 1), 1u);
    EXPECT_EQ(fullMipCount(64, 1), 7u);
    EXPECT_EQ(fullMipCount(5, 3), 3u); // 5×3, 2×1, 1×1
    std::vector<uint8_t> rgba(5 * 3 * 4, 0);
    const auto chain = rgbaMipChain(5, 3, rgba, false);
    EXPECT_EQ(chain.size(), (15u + 2u + 1u) * 4u);
}

TEST(SurfaceMips, SrgbAveragesInLinearLight) {
    // A 2×1 black-and-white pair: the linear mean is 0.5, which is sRGB 188, not 128.
    const std::vector<uint8_t> rgba = {0, 0, 0, 0, 255, 255, 255, 255};
    const auto srgb = rgbaMipChain(2, 1, rgba, true);
    ASSERT_EQ(srgb.size(), 12u);
    EXPECT_EQ(srgb[8], 188);
    EXPECT_EQ(srgb[11], 128); // alpha is linear
    const auto unorm = rgbaMipChain(2, 1, rgba, false);
    EXPECT_EQ(unorm[8], 128);
}

} // namespace
