// White-box tests of how the renderer lays out textures: the TAM's tone pairs and its
// box-filtered twin, and surface-texture mip chains.
#include "tam_layers.hpp"
#include "texture_mips.hpp"

#include <gtest/gtest.h>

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

TEST(TonePairs, EachLayerHoldsTheLighterAndTheDarkerTone) {
    const std::vector<uint8_t> texels = labelledTam();
    const std::vector<uint8_t> pairs = tonePairs(texels, 4, 3, 3);
    ASSERT_EQ(pairs.size(), texels.size() * 2);
    size_t offset = 0;
    for (uint32_t mip = 0; mip < 3; ++mip) {
        const size_t area = (4u >> mip) * (4u >> mip);
        for (uint32_t k = 0; k < 3; ++k)
            for (size_t i = 0; i < area; ++i) {
                const size_t at = offset + area * k + i;
                const int lighter = k == 0 ? 255 : texels[at - area];
                EXPECT_EQ(pairs[2 * at], lighter) << mip << " " << k << " " << i;
                EXPECT_EQ(pairs[2 * at + 1], texels[at]) << mip << " " << k << " " << i;
            }
        offset += area * 3;
    }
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
