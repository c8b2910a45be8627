// Image files of a bake: the contact sheet, per-cell PNGs, and loading a user's stroke image.
#include "hatch/bake/contact_sheet.hpp"
#include "hatch/bake/stroke_profile.hpp"

#include "test_paths.hpp"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

namespace hb = hatch::bake;
namespace fs = std::filesystem;

namespace {

/// 3 tones, finest 32, 2 TAM levels (sizes 16 and 32); every texel distinct per cell.
hb::Tam syntheticTam() {
    hb::TamSpec spec;
    spec.toneCount = 3;
    spec.finestSize = 32;
    spec.levelCount = 2;
    hb::Tam tam = hb::makeEmptyTam(spec);
    for (uint32_t tone = 0; tone < 3; ++tone)
        for (uint32_t level = 0; level < 2; ++level) {
            auto img = tam.image(tone, tam.mipOfLevel(level));
            for (size_t i = 0; i < img.size(); ++i)
                img[i] = static_cast<uint8_t>((tone * 37 + level * 71 + i * 3) % 150);
        }
    return tam;
}

struct ReadBack {
    int width = 0, height = 0, channels = 0;
    std::vector<uint8_t> pixels;
};

ReadBack readWithOiio(const std::string& path) {
    ReadBack r;
    OIIO::ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    auto in = OIIO::ImageInput::open(path, &config);
    if (!in)
        return r;
    r.width = in->spec().width;
    r.height = in->spec().height;
    r.channels = in->spec().nchannels;
    r.pixels.resize(size_t(r.width) * size_t(r.height) * size_t(r.channels));
    if (!in->read_image(0, 0, 0, r.channels, OIIO::TypeDesc::UINT8, r.pixels.data()))
        r = {};
    return r;
}

size_t entriesIn(const std::string& dir) {
    return size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

uint8_t at(const hb::Image8& img, uint32_t x, uint32_t y) {
    return img.pixels[size_t(y) * img.width + x];
}

} // namespace

TEST(ContactSheet, DimensionsFollowTheGrid) {
    const hb::Tam tam = syntheticTam();
    // margin 8: 8 + 3 × (32 + 8) wide; 8 + (16 + 8) + (32 + 8) tall.
    hb::Image8 sheet = hb::makeContactSheet(tam, {});
    EXPECT_EQ(sheet.width, 128u);
    EXPECT_EQ(sheet.height, 72u);
    EXPECT_EQ(sheet.channels, 1u);
    EXPECT_EQ(sheet.pixels.size(), 128u * 72u);

    hb::ContactSheetOptions tiled;
    tiled.tile = 2;
    sheet = hb::makeContactSheet(tam, tiled);
    EXPECT_EQ(sheet.width, 8u + 3u * (64u + 8u));
    EXPECT_EQ(sheet.height, 8u + (32u + 8u) + (64u + 8u));

    hb::ContactSheetOptions bare;
    bare.margin = 0;
    sheet = hb::makeContactSheet(tam, bare);
    EXPECT_EQ(sheet.width, 96u);
    EXPECT_EQ(sheet.height, 48u);
}

TEST(ContactSheet, CellRectsAreCentredInTheirColumn) {
    const hb::TamSpec spec = syntheticTam().spec;
    const hb::SheetRect coarse = hb::contactSheetCell(spec, {}, 2, 0);
    EXPECT_EQ(coarse.x, 8u + 2u * 40u + 8u);
    EXPECT_EQ(coarse.y, 8u);
    EXPECT_EQ(coarse.width, 16u);
    const hb::SheetRect fine = hb::contactSheetCell(spec, {}, 1, 1);
    EXPECT_EQ(fine.x, 8u + 40u);
    EXPECT_EQ(fine.y, 8u + 16u + 8u);
    EXPECT_EQ(fine.height, 32u);
}

TEST(ContactSheet, EveryCellLandsWhereExpected) {
    const hb::Tam tam = syntheticTam();
    for (uint32_t tile : {1u, 2u}) {
        hb::ContactSheetOptions options;
        options.tile = tile;
        const hb::Image8 sheet = hb::makeContactSheet(tam, options);
        for (uint32_t tone = 0; tone < 3; ++tone)
            for (uint32_t level = 0; level < 2; ++level) {
                const uint32_t size = 16u << level;
                const uint32_t x0 = 8 + tone * (32 * tile + 8) + (32 * tile - size * tile) / 2;
                const uint32_t y0 = level == 0 ? 8 : 8 + 16 * tile + 8;
                const auto cell = tam.image(tone, tam.mipOfLevel(level));
                for (uint32_t y = 0; y < size * tile; ++y)
                    for (uint32_t x = 0; x < size * tile; ++x)
                        ASSERT_EQ(at(sheet, x0 + x, y0 + y),
                                  cell[size_t(y % size) * size + x % size])
                            << "tile " << tile << " tone " << tone << " level " << level;
                EXPECT_EQ(at(sheet, x0 - 1, y0 - 1), 160) << "frame corner";
                EXPECT_EQ(at(sheet, x0 + size * tile, y0 + 3), 160) << "frame right edge";
            }
        EXPECT_EQ(at(sheet, 0, 0), 255) << "background";
        EXPECT_EQ(at(sheet, sheet.width - 1, sheet.height - 1), 255) << "background";
    }
}

TEST(ContactSheet, MalformedTamGivesEmptySheet) {
    hb::Tam tam = syntheticTam();
    tam.texels.resize(3);
    EXPECT_EQ(hb::makeContactSheet(tam, {}).width, 0u);
}

TEST(ContactSheet, PngRoundTripsThroughOiio) {
    const std::string dir = hatch::test::scratchDir("contact_sheet_png");
    const hb::Image8 sheet = hb::makeContactSheet(syntheticTam(), {});
    const std::string path = dir + "/sheet.png";
    const auto written = hb::writePng(sheet, path);
    ASSERT_TRUE(written.ok()) << written.error().message;
    const ReadBack back = readWithOiio(path);
    EXPECT_EQ(back.width, int(sheet.width));
    EXPECT_EQ(back.height, int(sheet.height));
    EXPECT_EQ(back.channels, 1);
    EXPECT_EQ(back.pixels, sheet.pixels);
    EXPECT_EQ(entriesIn(dir), 1u) << "no temporary file left behind";
}

TEST(ContactSheet, RgbaPngRoundTrips) {
    const std::string dir = hatch::test::scratchDir("contact_sheet_rgba");
    hb::Image8 img{3, 2, 4, {}};
    for (uint32_t i = 0; i < 3 * 2 * 4; ++i)
        img.pixels.push_back(static_cast<uint8_t>(i * 10));
    ASSERT_TRUE(hb::writePng(img, dir + "/rgba.png").ok());
    const ReadBack back = readWithOiio(dir + "/rgba.png");
    EXPECT_EQ(back.channels, 4);
    EXPECT_EQ(back.pixels, img.pixels);
}

TEST(ContactSheet, WritingIntoAMissingDirectoryFailsAndLeavesNothing) {
    const std::string dir = hatch::test::scratchDir("contact_sheet_missing");
    const std::string path = dir + "/missing/sheet.png";
    const auto written = hb::writePng(hb::makeContactSheet(syntheticTam(), {}), path);
    ASSERT_FALSE(written.ok());
    EXPECT_NE(written.error().message.find(path), std::string::npos) << written.error().message;
    EXPECT_FALSE(fs::exists(dir + "/missing"));
    EXPECT_EQ(entriesIn(dir), 0u);
}

TEST(ContactSheet, MalformedImageIsAnError) {
    const std::string dir = hatch::test::scratchDir("contact_sheet_malformed");
    EXPECT_FALSE(hb::writePng(hb::Image8{4, 4, 1, std::vector<uint8_t>(15)}, dir + "/a.png"));
    EXPECT_FALSE(hb::writePng(hb::Image8{0, 0, 1, {}}, dir + "/b.png"));
    EXPECT_FALSE(hb::writePng(hb::Image8{1, 1, 5, std::vector<uint8_t>(5)}, dir + "/c.png"));
    EXPECT_EQ(entriesIn(dir), 0u);
}

TEST(ContactSheet, CellPngsAreNamedAndMatchTheTexels) {
    const std::string dir = hatch::test::scratchDir("contact_sheet_cells");
    const hb::Tam tam = syntheticTam();
    const auto written = hb::writeCellPngs(tam, dir);
    ASSERT_TRUE(written.ok()) << written.error().message;
    EXPECT_EQ(entriesIn(dir), 6u);
    for (uint32_t tone = 0; tone < 3; ++tone)
        for (uint32_t level = 0; level < 2; ++level) {
            const uint32_t size = 16u << level;
            const std::string name = "tone0" + std::to_string(tone) + "_level" +
                                     std::to_string(level) + "_" + std::to_string(size) + ".png";
            const ReadBack back = readWithOiio(dir + "/" + name);
            ASSERT_EQ(back.width, int(size)) << name;
            const auto cell = tam.image(tone, tam.mipOfLevel(level));
            EXPECT_EQ(back.pixels, std::vector<uint8_t>(cell.begin(), cell.end())) << name;
        }
}

TEST(ContactSheet, CellPngsNeedAnExistingDirectory) {
    const std::string dir = hatch::test::scratchDir("contact_sheet_cells_missing");
    const auto written = hb::writeCellPngs(syntheticTam(), dir + "/nope");
    ASSERT_FALSE(written.ok());
    EXPECT_NE(written.error().message.find("nope"), std::string::npos);
    EXPECT_EQ(entriesIn(dir), 0u);
}

// ---- loadStrokeProfile (stroke_profile_load.cpp) ----

namespace {

void writeText(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

void expectOneLineErrorNaming(const hatch::Result<hb::StrokeProfile>& r, const std::string& path,
                              const std::string& reason) {
    ASSERT_FALSE(r.ok());
    const std::string& m = r.error().message;
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(reason), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

} // namespace

TEST(StrokeProfileLoad, GreyGradientBecomesDarkness) {
    const std::string path = hatch::test::scratchDir("profile_gradient") + "/gradient.png";
    hb::Image8 img{8, 4, 1, {}};
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 8; ++x)
            img.pixels.push_back(static_cast<uint8_t>(255 - 32 * x - y));
    ASSERT_TRUE(hb::writePng(img, path).ok());
    const auto profile = hb::loadStrokeProfile(path);
    ASSERT_TRUE(profile.ok()) << profile.error().message;
    EXPECT_EQ(profile->width, 8u);
    EXPECT_EQ(profile->height, 4u);
    for (uint32_t y = 0; y < 4; ++y)
        for (uint32_t x = 0; x < 8; ++x)
            EXPECT_EQ(profile->darkness[y * 8 + x], 32 * x + y) << x << "," << y;
}

TEST(StrokeProfileLoad, ColourUsesLuminanceAndAlphaScalesInk) {
    const std::string path = hatch::test::scratchDir("profile_rgba") + "/rgba.png";
    // black opaque, black half transparent, red opaque, black transparent, white half
    const hb::Image8 img{
        5, 1, 4, {0, 0, 0, 255, 0, 0, 0, 128, 255, 0, 0, 255, 0, 0, 0, 0, 255, 255, 255, 128}};
    ASSERT_TRUE(hb::writePng(img, path).ok());
    const auto profile = hb::loadStrokeProfile(path);
    ASSERT_TRUE(profile.ok()) << profile.error().message;
    EXPECT_EQ(profile->darkness, (std::vector<uint8_t>{255, 128, 201, 0, 0}));
}

TEST(StrokeProfileLoad, NonexistentPathIsAnError) {
    const std::string path = hatch::test::scratchDir("profile_missing") + "/nothing.png";
    expectOneLineErrorNaming(hb::loadStrokeProfile(path), path, "cannot open");
}

TEST(StrokeProfileLoad, TextFileNamedPngIsAnError) {
    const std::string path = hatch::test::scratchDir("profile_text") + "/text.png";
    writeText(path, "this is not an image\nsecond line\n");
    expectOneLineErrorNaming(hb::loadStrokeProfile(path), path, "cannot open");
}

TEST(StrokeProfileLoad, EmptyAndTruncatedFilesAreErrorsNotCrashes) {
    const std::string dir = hatch::test::scratchDir("profile_truncated");
    writeText(dir + "/empty.png", "");
    EXPECT_FALSE(hb::loadStrokeProfile(dir + "/empty.png").ok());

    hb::Image8 img{64, 64, 1, std::vector<uint8_t>(64 * 64)};
    for (size_t i = 0; i < img.pixels.size(); ++i)
        img.pixels[i] = static_cast<uint8_t>(i * 7919 % 251);
    ASSERT_TRUE(hb::writePng(img, dir + "/full.png").ok());
    const auto size = fs::file_size(dir + "/full.png");
    fs::copy_file(dir + "/full.png", dir + "/cut.png");
    fs::resize_file(dir + "/cut.png", size / 2);
    const auto cut = hb::loadStrokeProfile(dir + "/cut.png");
    if (!cut.ok()) {
        EXPECT_EQ(cut.error().message.find('\n'), std::string::npos);
    }
}

TEST(StrokeProfileLoad, AllWhiteImageHasNoInk) {
    const std::string path = hatch::test::scratchDir("profile_white") + "/white.png";
    ASSERT_TRUE(hb::writePng(hb::Image8{5, 3, 1, std::vector<uint8_t>(15, 255)}, path).ok());
    expectOneLineErrorNaming(hb::loadStrokeProfile(path), path, "no ink");
}

TEST(StrokeProfileLoad, TooLargeImageIsAnError) {
    const std::string path = hatch::test::scratchDir("profile_large") + "/wide.png";
    const uint32_t width = hb::kMaxProfileSide + 1;
    ASSERT_TRUE(hb::writePng(hb::Image8{width, 1, 1, std::vector<uint8_t>(width, 0)}, path).ok());
    expectOneLineErrorNaming(hb::loadStrokeProfile(path), path, "larger than");
}
