// hatch-render's GIF encoder (samples/hatch-render/output/gif_*), read back by OpenImageIO's
// GIF reader (giflib), an independent decoder: frames of at most 256 colours come back exactly,
// through LZW code-width changes and table resets; a grey ramp of 256 levels within 2; the
// animation has one subimage a frame and loops; bad frame sets are errors.
#include "gif_writer.hpp"
#include "test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace {

using hatch::bake::Image8;
using hatch::render_cli::encodeGif;

Image8 rgbImage(uint32_t width, uint32_t height) {
    Image8 image;
    image.width = width;
    image.height = height;
    image.channels = 3;
    image.pixels.assign(size_t(width) * height * 3, 0);
    return image;
}

/// `count` colours whose 6-bit bins all differ (the encoder keeps such colours exactly).
std::vector<std::array<uint8_t, 3>> distinctColours(size_t count, std::mt19937& random) {
    std::vector<std::array<uint8_t, 3>> colours;
    std::vector<bool> taken(1u << 18, false);
    std::uniform_int_distribution<int> channel(0, 255);
    while (colours.size() < count) {
        const std::array<uint8_t, 3> c = {uint8_t(channel(random)), uint8_t(channel(random)),
                                          uint8_t(channel(random))};
        const uint32_t bin = uint32_t(c[0] >> 2) << 12 | uint32_t(c[1] >> 2) << 6 | (c[2] >> 2);
        if (!taken[bin]) {
            taken[bin] = true;
            colours.push_back(c);
        }
    }
    return colours;
}

/// Every subimage of a GIF file, as RGB.
std::vector<Image8> readGif(const std::string& file) {
    std::vector<Image8> frames;
    auto in = OIIO::ImageInput::open(file);
    if (!in) {
        ADD_FAILURE() << "OpenImageIO cannot open " << file << ": " << OIIO::geterror();
        return frames;
    }
    for (int subimage = 0; in->seek_subimage(subimage, 0); ++subimage) {
        const OIIO::ImageSpec& spec = in->spec();
        Image8 frame = rgbImage(uint32_t(spec.width), uint32_t(spec.height));
        std::vector<uint8_t> all(size_t(spec.width) * spec.height * spec.nchannels);
        if (!in->read_image(subimage, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, all.data())) {
            ADD_FAILURE() << in->geterror();
            return frames;
        }
        for (size_t p = 0; p < size_t(spec.width) * spec.height; ++p)
            for (int c = 0; c < 3; ++c)
                frame.pixels[p * 3 + c] = all[p * spec.nchannels + std::min(c, spec.nchannels - 1)];
        frames.push_back(std::move(frame));
    }
    return frames;
}

std::string written(const std::vector<Image8>& frames, const std::string& name, uint32_t fps = 10) {
    auto gif = encodeGif(name, frames, fps);
    EXPECT_TRUE(gif) << gif.error().message;
    const std::string file = hatch::test::scratchDir("gif_encoder") + "/" + name;
    std::ofstream(file, std::ios::binary)
        .write(reinterpret_cast<const char*>(gif->data()), std::streamsize(gif->size()));
    return file;
}

int largestDifference(const Image8& a, const Image8& b) {
    int largest = 0;
    for (size_t i = 0; i < a.pixels.size(); ++i)
        largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    return largest;
}

// Noise of 256 colours over 1024×512: no run repeats, so the code table fills and is cleared
// some 140 times, with every code width from 9 to 12 bits in between.
TEST(GifEncoder, ColoursOfOneFrameComeBackExactlyThroughTableResets) {
    std::mt19937 random(7);
    const auto colours = distinctColours(256, random);
    std::vector<Image8> frames;
    for (int f = 0; f < 2; ++f) {
        Image8 frame = rgbImage(1024, 512);
        std::uniform_int_distribution<size_t> pick(0, f == 0 ? 255 : 3); // noise; then few runs
        for (size_t p = 0; p < size_t(frame.width) * frame.height; ++p) {
            const auto& colour = colours[pick(random)];
            std::copy(colour.begin(), colour.end(), frame.pixels.begin() + ptrdiff_t(p * 3));
        }
        frames.push_back(std::move(frame));
    }
    const auto back = readGif(written(frames, "noise.gif"));
    ASSERT_EQ(back.size(), frames.size());
    for (size_t f = 0; f < frames.size(); ++f) {
        ASSERT_EQ(back[f].width, frames[f].width);
        ASSERT_EQ(back[f].height, frames[f].height);
        EXPECT_EQ(back[f].pixels, frames[f].pixels) << "frame " << f;
    }
}

// Hatching is ink, paper and their mixes: a grey ramp of all 256 levels comes back within 2
// (bins of 4 levels, each its mean), and a flat frame (one long run) exactly.
TEST(GifEncoder, GreysComeBackWithinTwoLevels) {
    Image8 ramp = rgbImage(256, 64), flat = rgbImage(256, 64);
    for (uint32_t y = 0; y < ramp.height; ++y)
        for (uint32_t x = 0; x < ramp.width; ++x)
            for (int c = 0; c < 3; ++c) {
                ramp.pixels[(size_t(y) * ramp.width + x) * 3 + c] = uint8_t(x);
                flat.pixels[(size_t(y) * flat.width + x) * 3 + c] = 243;
            }
    const auto back = readGif(written({ramp, flat}, "ramp.gif"));
    ASSERT_EQ(back.size(), 2u);
    EXPECT_LE(largestDifference(back[0], ramp), 2);
    EXPECT_EQ(back[1].pixels, flat.pixels);
}

// More than 256 colours (65,536 here, 4,096 bins): median cut into 256 boxes. A smooth colour
// field comes back within 12 levels (8 measured): no part of it is lost to a far entry, as it
// is with the 256 fullest bins (225).
TEST(GifEncoder, ManyColoursComeBackFromTheirMedianCutBox) {
    Image8 field = rgbImage(256, 256);
    for (uint32_t y = 0; y < 256; ++y)
        for (uint32_t x = 0; x < 256; ++x) {
            uint8_t* p = &field.pixels[(size_t(y) * 256 + x) * 3];
            p[0] = uint8_t(x);
            p[1] = uint8_t(y);
            p[2] = uint8_t(255 - (x + y) / 2);
        }
    const auto back = readGif(written({field}, "field.gif"));
    ASSERT_EQ(back.size(), 1u);
    EXPECT_LE(largestDifference(back[0], field), 12);
}

// The file is an animation that loops (NETSCAPE2.0 with a count of 0) at 100 / fps hundredths
// of a second a frame.
TEST(GifEncoder, LoopsAtTheFrameRate) {
    const std::vector<Image8> frames(3, rgbImage(8, 4));
    auto gif = encodeGif("a.gif", frames, 25);
    ASSERT_TRUE(gif) << gif.error().message;
    const std::string bytes(gif->begin(), gif->end());
    EXPECT_EQ(bytes.substr(0, 6), "GIF89a");
    const size_t loop = bytes.find("NETSCAPE2.0");
    ASSERT_NE(loop, std::string::npos);
    EXPECT_EQ(bytes.substr(loop + 11, 5), std::string("\x03\x01\x00\x00\x00", 5));
    size_t controls = 0;
    for (size_t at = bytes.find("\x21\xf9\x04"); at != std::string::npos;
         at = bytes.find("\x21\xf9\x04", at + 1)) {
        ++controls;
        EXPECT_EQ(uint8_t(bytes[at + 4]), 4u); // 100 / 25 hundredths
        EXPECT_EQ(uint8_t(bytes[at + 5]), 0u);
    }
    EXPECT_EQ(controls, 3u);
    EXPECT_EQ(bytes.back(), '\x3b');
}

TEST(GifEncoder, BadFrameSetsAreErrorsNamingTheFile) {
    EXPECT_FALSE(encodeGif("none.gif", {}, 10));
    const auto mixed = encodeGif("mixed.gif", {rgbImage(8, 4), rgbImage(4, 8)}, 10);
    ASSERT_FALSE(mixed);
    EXPECT_NE(mixed.error().message.find("mixed.gif"), std::string::npos);
    EXPECT_FALSE(encodeGif("huge.gif", {rgbImage(70000, 1)}, 10));
    EXPECT_FALSE(encodeGif("still.gif", {rgbImage(8, 4)}, 0));
}

} // namespace
