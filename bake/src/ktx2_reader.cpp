// decodeKtx2 / readKtx2 / tamFromKtx2: a bounds-checked reader for uncompressed KTX 2.0 files.
#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"

#include <algorithm>
#include <limits>

namespace hatch::bake {

namespace {

constexpr size_t kHeaderSize = 80;     ///< identifier, fields and index
constexpr size_t kLevelEntrySize = 24; ///< byteOffset, byteLength, uncompressedByteLength
constexpr size_t kDfdBlockHeaderSize = 24;

/// Little-endian reads; callers check bounds with `fits` first.
uint32_t u32At(std::span<const uint8_t> b, size_t at) {
    return uint32_t(b[at]) | uint32_t(b[at + 1]) << 8 | uint32_t(b[at + 2]) << 16 |
           uint32_t(b[at + 3]) << 24;
}

uint64_t u64At(std::span<const uint8_t> b, size_t at) {
    return uint64_t(u32At(b, at)) | uint64_t(u32At(b, at + 4)) << 32;
}

bool fits(uint64_t offset, uint64_t length, size_t size) {
    return offset <= size && length <= size - offset;
}

/// a * b, or nullopt on overflow.
std::optional<uint64_t> multiply(uint64_t a, uint64_t b) {
    if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a)
        return std::nullopt;
    return a * b;
}

struct Header {
    uint32_t vkFormat, typeSize, width, height, depth, layers, faces, levels, scheme;
    uint32_t dfdOffset, dfdLength, kvdOffset, kvdLength;
    uint64_t sgdOffset, sgdLength;
};

Header readHeader(std::span<const uint8_t> b) {
    Header h{};
    uint32_t* fields[] = {&h.vkFormat,  &h.typeSize,  &h.width,    &h.height, &h.depth,
                          &h.layers,    &h.faces,     &h.levels,   &h.scheme, &h.dfdOffset,
                          &h.dfdLength, &h.kvdOffset, &h.kvdLength};
    size_t at = kKtx2Identifier.size();
    for (uint32_t* field : fields) {
        *field = u32At(b, at);
        at += 4;
    }
    h.sgdOffset = u64At(b, at);
    h.sgdLength = u64At(b, at + 8);
    return h;
}

Result<void> checkHeader(const Header& h) {
    if (h.scheme != 0)
        return makeError("supercompression scheme " + std::to_string(h.scheme) +
                         " is not supported");
    if (h.faces != 1)
        return makeError("face count " + std::to_string(h.faces) + " is not supported");
    if (h.width == 0 || h.height == 0 || h.depth != 0)
        return makeError("only 2D textures are supported (size " + std::to_string(h.width) + "x" +
                         std::to_string(h.height) + "x" + std::to_string(h.depth) + ")");
    uint32_t maxLevels = 1;
    for (uint32_t s = std::max(h.width, h.height); s > 1; s >>= 1)
        ++maxLevels;
    if (h.levels > maxLevels)
        return makeError("level count " + std::to_string(h.levels) + " exceeds the " +
                         std::to_string(maxLevels) + " levels of a " + std::to_string(h.width) +
                         "x" + std::to_string(h.height) + " image");
    if (h.sgdLength != 0)
        return makeError("unexpected supercompression global data");
    return {};
}

/// Bytes per texel from the basic DFD block; errors for block-compressed formats.
Result<uint32_t> readDfd(std::span<const uint8_t> b, const Header& h) {
    if (!fits(h.dfdOffset, h.dfdLength, b.size()))
        return makeError("data format descriptor lies outside the file");
    if (h.dfdLength < 4 + kDfdBlockHeaderSize)
        return makeError("data format descriptor is missing or too short (" +
                         std::to_string(h.dfdLength) + " bytes)");
    const auto dfd = b.subspan(h.dfdOffset, h.dfdLength);
    if (u32At(dfd, 0) != h.dfdLength)
        return makeError("dfdTotalSize " + std::to_string(u32At(dfd, 0)) +
                         " differs from dfdByteLength " + std::to_string(h.dfdLength));
    const uint32_t typeAndVendor = u32At(dfd, 4);
    const uint32_t blockSize = u32At(dfd, 8) >> 16;
    if (typeAndVendor != 0)
        return makeError("the first descriptor block is not a Khronos basic block");
    if (blockSize < kDfdBlockHeaderSize || blockSize > h.dfdLength - 4)
        return makeError("descriptor block size " + std::to_string(blockSize) + " is invalid");
    if (u32At(dfd, 16) != 0)
        return makeError("block-compressed formats are not supported");
    const uint32_t bytesPerTexel = dfd[20];
    if (bytesPerTexel == 0)
        return makeError("data format descriptor gives 0 bytes per texel");
    return bytesPerTexel;
}

Result<std::vector<std::pair<std::string, std::string>>> readKeyValues(std::span<const uint8_t> b,
                                                                       const Header& h) {
    std::vector<std::pair<std::string, std::string>> entries;
    if (h.kvdLength == 0)
        return entries;
    if (!fits(h.kvdOffset, h.kvdLength, b.size()))
        return makeError("key/value data lies outside the file");
    const auto kvd = b.subspan(h.kvdOffset, h.kvdLength);
    size_t at = 0;
    while (at < kvd.size()) {
        if (kvd.size() - at < 4)
            return makeError("key/value data ends inside an entry length");
        const uint32_t length = u32At(kvd, at);
        at += 4;
        if (length < 2 || length > kvd.size() - at)
            return makeError("key/value entry length " + std::to_string(length) + " is invalid");
        const auto entry = kvd.subspan(at, length);
        const auto nul = std::find(entry.begin(), entry.end(), uint8_t(0));
        if (nul == entry.end() || nul == entry.begin())
            return makeError("key/value entry without a NUL-terminated key");
        std::string key(entry.begin(), nul);
        std::string value(nul + 1, entry.end());
        if (!value.empty() && value.back() == '\0')
            value.pop_back();
        entries.emplace_back(std::move(key), std::move(value));
        const size_t padded = (size_t(length) + 3) / 4 * 4;
        if (padded > kvd.size() - at)
            return makeError("key/value data length does not match its entries");
        at += padded;
    }
    return entries;
}

Result<std::vector<std::vector<uint8_t>>> readLevels(std::span<const uint8_t> b, const Header& h,
                                                     uint32_t levelCount, uint32_t bytesPerTexel) {
    std::vector<std::vector<uint8_t>> levels;
    for (uint32_t m = 0; m < levelCount; ++m) {
        const size_t entry = kHeaderSize + kLevelEntrySize * m;
        const uint64_t offset = u64At(b, entry);
        const uint64_t length = u64At(b, entry + 8);
        const uint64_t uncompressed = u64At(b, entry + 16);
        const std::string name = "level " + std::to_string(m);
        const uint64_t w = std::max(1u, h.width >> m);
        const uint64_t hh = std::max(1u, h.height >> m);
        const auto expected = multiply(w * hh, uint64_t(std::max(1u, h.layers)) * bytesPerTexel);
        if (!expected || length != *expected)
            return makeError(name + " has " + std::to_string(length) + " bytes, expected " +
                             (expected ? std::to_string(*expected) : std::string("too many")));
        if (uncompressed != length)
            return makeError(name + " has an uncompressed length of " +
                             std::to_string(uncompressed) + " bytes, expected its byte length " +
                             std::to_string(length));
        if (!fits(offset, length, b.size()))
            return makeError(name + " (offset " + std::to_string(offset) + ", " +
                             std::to_string(length) + " bytes) lies outside the file of " +
                             std::to_string(b.size()) + " bytes");
        if (offset % 4 != 0)
            return makeError(name + " is not 4-byte aligned");
        const auto data = b.subspan(size_t(offset), size_t(length));
        levels.emplace_back(data.begin(), data.end());
    }
    return levels;
}

/// A byte range of the file and what it holds, for the overlap check.
struct Region {
    uint64_t offset, length;
    std::string what;
};

/// No level overlaps another level, the header and level index, the DFD or the key/value
/// data (which the checks above have already placed inside the file).
Result<void> checkNoOverlap(std::span<const uint8_t> b, const Header& h, uint32_t levelCount) {
    std::vector<Region> regions = {
        {0, kHeaderSize + uint64_t(kLevelEntrySize) * levelCount, "the header and level index"},
        {h.dfdOffset, h.dfdLength, "the data format descriptor"},
        {h.kvdOffset, h.kvdLength, "the key/value data"}};
    for (uint32_t m = 0; m < levelCount; ++m) {
        const size_t entry = kHeaderSize + kLevelEntrySize * m;
        regions.push_back({u64At(b, entry), u64At(b, entry + 8), "level " + std::to_string(m)});
    }
    std::erase_if(regions, [](const Region& r) { return r.length == 0; });
    std::sort(regions.begin(), regions.end(),
              [](const Region& a, const Region& c) { return a.offset < c.offset; });
    for (size_t i = 1; i < regions.size(); ++i)
        if (regions[i].offset < regions[i - 1].offset + regions[i - 1].length)
            return makeError(regions[i].what + " overlaps " + regions[i - 1].what);
    return {};
}

} // namespace

Result<Ktx2Image> decodeKtx2(std::span<const uint8_t> bytes) {
    if (bytes.size() < kHeaderSize)
        return makeError("truncated KTX2 header (" + std::to_string(bytes.size()) +
                         " bytes, need " + std::to_string(kHeaderSize) + ")");
    if (!std::equal(kKtx2Identifier.begin(), kKtx2Identifier.end(), bytes.begin()))
        return makeError("not a KTX 2.0 file (bad identifier)");
    const Header h = readHeader(bytes);
    if (Result<void> ok = checkHeader(h); !ok)
        return ok.error();
    const uint32_t levelCount = std::max(1u, h.levels);
    if (!fits(kHeaderSize, uint64_t(kLevelEntrySize) * levelCount, bytes.size()))
        return makeError("truncated KTX2 level index");
    auto bytesPerTexel = readDfd(bytes, h);
    if (!bytesPerTexel)
        return bytesPerTexel.error();
    auto keyValues = readKeyValues(bytes, h);
    if (!keyValues)
        return keyValues.error();
    auto levels = readLevels(bytes, h, levelCount, *bytesPerTexel);
    if (!levels)
        return levels.error();
    if (auto separate = checkNoOverlap(bytes, h, levelCount); !separate)
        return separate.error();

    Ktx2Image image;
    image.vkFormat = h.vkFormat;
    image.width = h.width;
    image.height = h.height;
    image.layerCount = h.layers;
    image.levelCount = levelCount;
    image.keyValues = std::move(*keyValues);
    image.levels = std::move(*levels);
    return image;
}

Result<Ktx2Image> readKtx2(const std::string& path) {
    auto bytes = readFile(path, kMaxKtx2Bytes);
    if (!bytes)
        return bytes.error();
    auto image = decodeKtx2(*bytes);
    if (!image)
        return makeError(
            std::string(1, '\'').append(path).append("': ").append(image.error().message));
    return image;
}

std::optional<std::string> ktx2Value(const Ktx2Image& image, std::string_view key) {
    for (const auto& [k, v] : image.keyValues)
        if (k == key)
            return v;
    return std::nullopt;
}

Result<Tam> tamFromKtx2(const Ktx2Image& image) {
    if (image.vkFormat != kVkFormatR8Unorm)
        return makeError("vkFormat " + std::to_string(image.vkFormat) +
                         " is not VK_FORMAT_R8_UNORM");
    const auto specText = ktx2Value(image, kKtx2SpecKey);
    if (!specText)
        return makeError("no '" + std::string(kKtx2SpecKey) + "' entry: not a hatch TAM");
    auto spec = specFromText(*specText);
    if (!spec)
        return makeError(std::string(kKtx2SpecKey) + ": " + spec.error().message);
    if (const std::string problem = validate(*spec); !problem.empty())
        return makeError(std::string(kKtx2SpecKey) + ": " + problem);
    if (image.width != spec->finestSize || image.height != spec->finestSize ||
        image.layerCount != spec->toneCount || image.levelCount != mipCount(*spec) ||
        image.levels.size() != image.levelCount)
        return makeError("image " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ", " + std::to_string(image.layerCount) +
                         " layers, " + std::to_string(image.levelCount) +
                         " levels does not match its spec");
    Tam tam = makeEmptyTam(*spec);
    for (uint32_t m = 0; m < tam.mipCount; ++m) {
        const auto& level = image.levels[m];
        if (level.size() != tam.mipOffset(m + 1) - tam.mipOffset(m))
            return makeError("level " + std::to_string(m) + " has the wrong size");
        std::copy(level.begin(), level.end(),
                  tam.texels.begin() + static_cast<std::ptrdiff_t>(tam.mipOffset(m)));
    }
    return tam;
}

} // namespace hatch::bake
