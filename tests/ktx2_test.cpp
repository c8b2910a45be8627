// KTX2 writer and reader: round trip, a byte-exact golden file checked field by field, malformed
// input, and the atomic file writes underneath.
//
// Regenerate tests/golden/tiny.ktx2 (after an intended format, spec text or version change) with
//   HATCH_UPDATE_GOLDEN=1 ./ktx2_test --gtest_filter=Ktx2.GoldenFile
#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"

#include "test_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string_view>

#include <sys/stat.h>
#include <unistd.h>

using namespace hatch::bake;
namespace fs = std::filesystem;

namespace {

TamSpec tinySpec() {
    TamSpec spec;
    spec.toneCount = 2;
    spec.finestSize = 16;
    spec.levelCount = 2;
    spec.seed = 7;
    return spec;
}

uint8_t pattern(uint32_t tone, uint32_t mip, uint32_t x, uint32_t y) {
    return static_cast<uint8_t>(x * 7 + y * 13 + tone * 50 + mip * 3);
}

/// toneCount 2, 16 px, 2 TAM levels (16, 8) filled with `pattern`, mips 4, 2, 1 box-filtered.
Tam tinyTam() {
    Tam tam = makeEmptyTam(tinySpec());
    for (uint32_t m = 0; m < tam.spec.levelCount; ++m)
        for (uint32_t t = 0; t < tam.toneCount; ++t) {
            auto image = tam.image(t, m);
            const uint32_t size = tam.mipSize(m);
            for (uint32_t y = 0; y < size; ++y)
                for (uint32_t x = 0; x < size; ++x)
                    image[y * size + x] = pattern(t, m, x, y);
        }
    boxFilterSmallMips(tam);
    return tam;
}

uint32_t u32(const std::vector<uint8_t>& b, size_t at) {
    return uint32_t(b.at(at)) | uint32_t(b.at(at + 1)) << 8 | uint32_t(b.at(at + 2)) << 16 |
           uint32_t(b.at(at + 3)) << 24;
}

uint64_t u64(const std::vector<uint8_t>& b, size_t at) {
    return uint64_t(u32(b, at)) | uint64_t(u32(b, at + 4)) << 32;
}

void putU64(std::vector<uint8_t>& b, size_t at, uint64_t v) {
    for (int i = 0; i < 8; ++i)
        b.at(at + size_t(i)) = static_cast<uint8_t>(v >> (8 * i));
}

void putU32(std::vector<uint8_t>& b, size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i)
        b.at(at + size_t(i)) = static_cast<uint8_t>(v >> (8 * i));
}

std::string decodeError(const std::vector<uint8_t>& bytes) {
    auto image = decodeKtx2(bytes);
    return image.ok() ? std::string() : image.error().message;
}

constexpr size_t kLevelIndex = 80; ///< first level index entry

std::vector<std::string> filesIn(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    return names;
}

} // namespace

TEST(Ktx2, TinySpecIsValid) {
    EXPECT_EQ(validate(tinySpec()), "");
}

TEST(Ktx2, EncodeDecodeRoundTrip) {
    const Tam tam = tinyTam();
    auto image = decodeKtx2(encodeKtx2(tam));
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(image->vkFormat, kVkFormatR8Unorm);
    EXPECT_EQ(image->width, 16u);
    EXPECT_EQ(image->height, 16u);
    EXPECT_EQ(image->layerCount, 2u);
    EXPECT_EQ(image->levelCount, 5u);
    ASSERT_EQ(image->levels.size(), 5u);
    for (uint32_t m = 0; m < 5; ++m) {
        const auto begin = tam.texels.begin() + static_cast<std::ptrdiff_t>(tam.mipOffset(m));
        const auto end = tam.texels.begin() + static_cast<std::ptrdiff_t>(tam.mipOffset(m + 1));
        EXPECT_EQ(image->levels[m], std::vector<uint8_t>(begin, end)) << "mip " << m;
    }
    ASSERT_EQ(image->keyValues.size(), 3u);
    EXPECT_EQ(image->keyValues[0], (std::pair<std::string, std::string>{"KTXorientation", "rd"}));
    EXPECT_EQ(image->keyValues[1].first, "KTXwriter");
    EXPECT_EQ(image->keyValues[1].second.rfind("hatch ", 0), 0u);
    EXPECT_EQ(image->keyValues[2].first, "hatch.spec");
    EXPECT_EQ(ktx2Value(*image, "hatch.spec"), specToText(tam.spec));
    EXPECT_FALSE(ktx2Value(*image, "missing").has_value());

    auto back = tamFromKtx2(*image);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->spec, tam.spec);
    EXPECT_EQ(back->toneCount, tam.toneCount);
    EXPECT_EQ(back->finestSize, tam.finestSize);
    EXPECT_EQ(back->mipCount, tam.mipCount);
    EXPECT_EQ(back->texels, tam.texels);
    EXPECT_TRUE(back->strokes.empty());
}

TEST(Ktx2, WriteReadFileRoundTrip) {
    const std::string dir = hatch::test::scratchDir("ktx2_write_read");
    const std::string path = dir + "/tiny.ktx2";
    const Tam tam = tinyTam();
    ASSERT_TRUE(writeKtx2(tam, path).ok());
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"tiny.ktx2"}); // no temporary left
    auto image = readKtx2(path);
    ASSERT_TRUE(image.ok()) << image.error().message;
    auto back = tamFromKtx2(*image);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->texels, tam.texels);
    EXPECT_EQ(back->spec, tam.spec);
}

TEST(Ktx2, NonDefaultSpecSurvivesTheFile) {
    TamSpec spec = tinySpec();
    spec.toneCount = 3;
    spec.toneCurve = ToneCurve::Explicit;
    spec.toneTargets = {0.1, 0.35, 0.9};
    spec.style = HatchStyle::Custom;
    spec.layerAngles = {10, 70, 130};
    spec.columnLayers = {1, 3, 7};
    spec.strokeImage = "strokes/pen.png";
    spec.toneMeasure = ToneMeasure::NonWhiteFraction;
    ASSERT_EQ(validate(spec), "");
    const Tam tam = makeEmptyTam(spec);
    auto image = decodeKtx2(encodeKtx2(tam));
    ASSERT_TRUE(image.ok()) << image.error().message;
    auto back = tamFromKtx2(*image);
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(back->spec, spec);
}

// The golden file is checked by parsing it here independently of the reader, so a writer bug
// that the reader shares cannot hide.
TEST(Ktx2, GoldenFile) {
    const std::string path = hatch::test::dataDir() + "/golden/tiny.ktx2";
    const std::vector<uint8_t> encoded = encodeKtx2(tinyTam());
    const char* update = std::getenv("HATCH_UPDATE_GOLDEN");
    if (update && std::string_view(update) == "1") {
        ASSERT_TRUE(writeFileAtomically(path, encoded).ok());
    }
    auto golden = readFile(path);
    ASSERT_TRUE(golden.ok()) << golden.error().message;
    const std::vector<uint8_t>& b = *golden;
    EXPECT_EQ(b, encoded) << "encodeKtx2 no longer matches " << path;

    // Header.
    ASSERT_GE(b.size(), 80u + 5 * 24);
    const uint8_t identifier[12] = {0xAB, 'K',  'T',  'X',  ' ',  '2',
                                    '0',  0xBB, '\r', '\n', 0x1A, '\n'};
    EXPECT_TRUE(std::equal(identifier, identifier + 12, b.begin()));
    EXPECT_EQ(u32(b, 12), 9u);  // vkFormat R8_UNORM
    EXPECT_EQ(u32(b, 16), 1u);  // typeSize
    EXPECT_EQ(u32(b, 20), 16u); // pixelWidth
    EXPECT_EQ(u32(b, 24), 16u); // pixelHeight
    EXPECT_EQ(u32(b, 28), 0u);  // pixelDepth
    EXPECT_EQ(u32(b, 32), 2u);  // layerCount
    EXPECT_EQ(u32(b, 36), 1u);  // faceCount
    EXPECT_EQ(u32(b, 40), 5u);  // levelCount
    EXPECT_EQ(u32(b, 44), 0u);  // supercompressionScheme
    const uint32_t dfdOffset = u32(b, 48), dfdLength = u32(b, 52);
    const uint32_t kvdOffset = u32(b, 56), kvdLength = u32(b, 60);
    EXPECT_EQ(u64(b, 64), 0u); // sgdByteOffset
    EXPECT_EQ(u64(b, 72), 0u); // sgdByteLength

    // Data format descriptor: right after the level index, one basic block with one sample.
    EXPECT_EQ(dfdOffset, 80u + 5 * 24);
    EXPECT_EQ(dfdLength, 44u);
    EXPECT_EQ(u32(b, dfdOffset), 44u);                  // dfdTotalSize
    EXPECT_EQ(u32(b, dfdOffset + 4), 0u);               // vendor KHR, type basic
    EXPECT_EQ(u32(b, dfdOffset + 8), 2u | (40u << 16)); // version 1.3, block size 40
    EXPECT_EQ(u32(b, dfdOffset + 12), 0x00010101u);     // RGBSDA, BT709, linear, flags 0
    EXPECT_EQ(u32(b, dfdOffset + 16), 0u);              // texel block 1x1x1x1
    EXPECT_EQ(u32(b, dfdOffset + 20), 1u);              // bytesPlane0 = 1
    EXPECT_EQ(u32(b, dfdOffset + 24), 0u);
    EXPECT_EQ(u32(b, dfdOffset + 28), 7u << 16); // R, 8 bits at offset 0
    EXPECT_EQ(u32(b, dfdOffset + 32), 0u);       // sample position
    EXPECT_EQ(u32(b, dfdOffset + 36), 0u);       // sampleLower
    EXPECT_EQ(u32(b, dfdOffset + 40), 255u);     // sampleUpper

    // Key/value data: follows the DFD, entries sorted, 4-byte padded, lengths add up.
    EXPECT_EQ(kvdOffset, dfdOffset + dfdLength);
    std::vector<std::string> keys;
    size_t at = kvdOffset;
    while (at < size_t(kvdOffset) + kvdLength) {
        const uint32_t n = u32(b, at);
        const std::string entry(b.begin() + std::ptrdiff_t(at + 4),
                                b.begin() + std::ptrdiff_t(at + 4 + n));
        keys.push_back(entry.substr(0, entry.find('\0')));
        EXPECT_EQ(entry.back(), '\0') << "value of " << keys.back() << " is NUL-terminated";
        at += 4 + (n + 3) / 4 * 4;
    }
    EXPECT_EQ(at, size_t(kvdOffset) + kvdLength);
    EXPECT_EQ(keys, (std::vector<std::string>{"KTXorientation", "KTXwriter", "hatch.spec"}));

    // Level index: level 0 is the largest; the file stores the smallest first, each aligned
    // to 4, the largest ending the file.
    size_t previousEnd = size_t(kvdOffset) + kvdLength;
    for (uint32_t m = 5; m-- > 0;) {
        const uint64_t offset = u64(b, kLevelIndex + 24 * m);
        const uint64_t length = u64(b, kLevelIndex + 24 * m + 8);
        const uint64_t side = 16u >> m;
        EXPECT_EQ(length, 2 * side * side) << "level " << m;
        EXPECT_EQ(u64(b, kLevelIndex + 24 * m + 16), length) << "level " << m;
        EXPECT_EQ(offset % 4, 0u) << "level " << m;
        EXPECT_GE(offset, previousEnd) << "level " << m;
        EXPECT_LT(offset, previousEnd + 4) << "level " << m;
        previousEnd = size_t(offset + length);
    }
    EXPECT_EQ(previousEnd, b.size());

    // Level 0, layer 1 holds the pattern row-major.
    const uint64_t level0 = u64(b, kLevelIndex);
    for (uint32_t y = 0; y < 16; ++y)
        for (uint32_t x = 0; x < 16; ++x)
            ASSERT_EQ(b[level0 + 256 + y * 16 + x], pattern(1, 0, x, y)) << x << "," << y;
}

TEST(Ktx2, RejectsEveryTruncation) {
    const std::vector<uint8_t> bytes = encodeKtx2(tinyTam());
    for (size_t size = 0; size < bytes.size(); ++size) {
        const std::vector<uint8_t> cut(bytes.begin(), bytes.begin() + std::ptrdiff_t(size));
        EXPECT_NE(decodeError(cut), "") << "accepted a file cut to " << size << " bytes";
    }
    EXPECT_NE(decodeError({}).find("truncated"), std::string::npos);
}

TEST(Ktx2, RejectsBadIdentifier) {
    std::vector<uint8_t> bytes = encodeKtx2(tinyTam());
    bytes[5] = '1';
    EXPECT_NE(decodeError(bytes).find("identifier"), std::string::npos);
}

TEST(Ktx2, RejectsLevelOffsetsBeyondTheFile) {
    const std::vector<uint8_t> good = encodeKtx2(tinyTam());
    for (uint64_t offset :
         {uint64_t(good.size()), uint64_t(good.size() - 4), ~uint64_t(0) - 3, uint64_t(1) << 40}) {
        std::vector<uint8_t> bytes = good;
        putU64(bytes, kLevelIndex, offset);
        const std::string error = decodeError(bytes);
        EXPECT_NE(error.find("outside the file"), std::string::npos) << offset << ": " << error;
    }
}

TEST(Ktx2, RejectsWrongLevelLengths) {
    std::vector<uint8_t> bytes = encodeKtx2(tinyTam());
    putU64(bytes, kLevelIndex + 24 * 2 + 8, ~uint64_t(0));
    EXPECT_NE(decodeError(bytes).find("level 2"), std::string::npos);
}

TEST(Ktx2, RejectsBadSections) {
    const std::vector<uint8_t> good = encodeKtx2(tinyTam());
    struct Patch {
        size_t at;
        uint32_t value;
        const char* expected;
    };
    const Patch patches[] = {
        {52, 0, "data format descriptor"},           // no DFD
        {48, 0xFFFFFFF0u, "data format descriptor"}, // DFD outside the file
        {60, 0xFFFFFFF0u, "key/value data"},         // KVD outside the file
        {56, 0, "key/value"},                        // KVD over the header
        {44, 2, "supercompression"},                 // zstd
        {36, 6, "face count"},                       // cubemap
        {40, 9, "level count"},                      // more levels than 16 px has
        {12 + 4 * 3, 0, "2D"},                       // height 0
    };
    for (const Patch& p : patches) {
        std::vector<uint8_t> bytes = good;
        putU32(bytes, p.at, p.value);
        const std::string error = decodeError(bytes);
        EXPECT_NE(error.find(p.expected), std::string::npos) << p.at << ": '" << error << "'";
    }
    std::vector<uint8_t> badEntry = good;
    putU32(badEntry, u32(good, 56), 0xFFFFu); // first key/value entry length
    EXPECT_NE(decodeError(badEntry).find("key/value entry"), std::string::npos);
}

TEST(Ktx2, SurvivesCorruptedHeaderBytes) {
    const std::vector<uint8_t> good = encodeKtx2(tinyTam());
    const size_t levelData = size_t(u64(good, kLevelIndex + 24 * 4));
    for (size_t at = 12; at < levelData; ++at)
        for (uint8_t value : {uint8_t(0), uint8_t(1), uint8_t(0x7F), uint8_t(0xFF)}) {
            std::vector<uint8_t> bytes = good;
            bytes[at] = value;
            auto image = decodeKtx2(bytes); // must return, either way
            if (image.ok())
                (void)tamFromKtx2(*image);
        }
}

TEST(Ktx2, SurvivesRandomCorruption) {
    const std::vector<uint8_t> good = encodeKtx2(tinyTam());
    std::mt19937 random(12345);
    std::uniform_int_distribution<size_t> position(12, 400);
    for (int trial = 0; trial < 3000; ++trial) {
        std::vector<uint8_t> bytes = good;
        for (int k = trial % 4; k >= 0; --k)
            putU32(bytes, position(random), static_cast<uint32_t>(random()));
        auto image = decodeKtx2(bytes);
        if (image.ok())
            (void)tamFromKtx2(*image);
    }
}

TEST(Ktx2, TamFromKtx2NeedsAMatchingSpec) {
    auto image = decodeKtx2(encodeKtx2(tinyTam()));
    ASSERT_TRUE(image.ok());

    Ktx2Image noSpec = *image;
    noSpec.keyValues.pop_back();
    EXPECT_NE(tamFromKtx2(noSpec).error().message.find("hatch.spec"), std::string::npos);

    Ktx2Image badSpec = *image;
    badSpec.keyValues.back().second = "tone-count=many\n";
    EXPECT_NE(tamFromKtx2(badSpec).error().message.find("tone-count"), std::string::npos);

    Ktx2Image otherSize = *image;
    TamSpec spec = tinySpec();
    spec.finestSize = 32;
    otherSize.keyValues.back().second = specToText(spec);
    EXPECT_NE(tamFromKtx2(otherSize).error().message.find("does not match"), std::string::npos);

    Ktx2Image otherFormat = *image;
    otherFormat.vkFormat = 37;
    EXPECT_FALSE(tamFromKtx2(otherFormat).ok());
}

TEST(AtomicFile, WritesReplacesAndReads) {
    const std::string dir = hatch::test::scratchDir("atomic_write");
    const std::string path = dir + "/out.txt";
    ASSERT_TRUE(writeFileAtomically(path, std::string_view("first")).ok());
    ASSERT_TRUE(writeFileAtomically(path, std::string_view("second")).ok());
    auto bytes = readFile(path);
    ASSERT_TRUE(bytes.ok()) << bytes.error().message;
    EXPECT_EQ(std::string(bytes->begin(), bytes->end()), "second");
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"out.txt"});
    ASSERT_TRUE(writeFileAtomically(path, std::span<const uint8_t>()).ok());
    EXPECT_EQ(fs::file_size(path), 0u);
}

TEST(AtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
    const std::string dir = hatch::test::scratchDir("atomic_missing");
    const std::string path = dir + "/no/such/dir/out.ktx2";
    const auto result = writeFileAtomically(path, std::string_view("x"));
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find(path), std::string::npos);
    EXPECT_NE(result.error().message.find("No such file"), std::string::npos)
        << result.error().message;
    EXPECT_TRUE(filesIn(dir).empty());
    EXPECT_FALSE(writeKtx2(tinyTam(), path).ok());
}

TEST(AtomicFile, ParentThatIsAFileIsAnError) {
    const std::string dir = hatch::test::scratchDir("atomic_not_dir");
    ASSERT_TRUE(writeFileAtomically(dir + "/file", std::string_view("x")).ok());
    EXPECT_FALSE(writeFileAtomically(dir + "/file/out", std::string_view("y")).ok());
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"file"});
}

TEST(AtomicFile, FailedRenameLeavesNoTemporary) {
    const std::string dir = hatch::test::scratchDir("atomic_rename");
    const std::string target = dir + "/target";
    fs::create_directories(target + "/child"); // a non-empty directory cannot be replaced
    const auto result = writeFileAtomically(target, std::string_view("x"));
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find(target), std::string::npos);
    EXPECT_EQ(filesIn(dir), std::vector<std::string>{"target"});
}

TEST(AtomicFile, UnwritableDirectoryIsAnError) {
    if (::geteuid() == 0)
        GTEST_SKIP() << "root ignores directory permissions";
    const std::string dir = hatch::test::scratchDir("atomic_read_only");
    ASSERT_EQ(::chmod(dir.c_str(), 0555), 0);
    const auto result = writeFileAtomically(dir + "/out", std::string_view("x"));
    ::chmod(dir.c_str(), 0755);
    ASSERT_FALSE(result.ok());
    EXPECT_NE(result.error().message.find("Permission denied"), std::string::npos);
    EXPECT_TRUE(filesIn(dir).empty());
}

TEST(AtomicFile, ReadingAMissingFileNamesIt) {
    const std::string path = hatch::test::scratchDir("atomic_read") + "/absent.ktx2";
    auto bytes = readFile(path);
    ASSERT_FALSE(bytes.ok());
    EXPECT_NE(bytes.error().message.find(path), std::string::npos);
    auto image = readKtx2(path);
    ASSERT_FALSE(image.ok());
    EXPECT_NE(image.error().message.find(path), std::string::npos);
}
