// encodeKtx2 / writeKtx2: the KTX 2.0 layout for an R8_UNORM 2D array with a full mip chain.
#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/ktx2.hpp"
#include "hatch/bake/spec_text.hpp"
#include "hatch/version.hpp"

namespace hatch::bake {

namespace {

constexpr size_t kHeaderSize = 12 + 9 * 4 + 4 * 4 + 2 * 8; ///< identifier, fields, index
constexpr size_t kLevelIndexEntrySize = 3 * 8;
constexpr size_t kLevelAlignment = 4; ///< lcm(texel block size 1, 4)

class ByteWriter {
public:
    void u8(uint8_t v) { bytes_.push_back(v); }
    void u32(uint32_t v) {
        for (int shift = 0; shift < 32; shift += 8)
            bytes_.push_back(static_cast<uint8_t>(v >> shift));
    }
    void u64(uint64_t v) {
        for (int shift = 0; shift < 64; shift += 8)
            bytes_.push_back(static_cast<uint8_t>(v >> shift));
    }
    void append(std::span<const uint8_t> data) {
        bytes_.insert(bytes_.end(), data.begin(), data.end());
    }
    void align(size_t alignment) {
        while (bytes_.size() % alignment != 0)
            bytes_.push_back(0);
    }
    size_t size() const { return bytes_.size(); }
    std::vector<uint8_t>& bytes() { return bytes_; }

private:
    std::vector<uint8_t> bytes_;
};

/// Basic Data Format Descriptor block for VK_FORMAT_R8_UNORM (Khronos Data Format 1.3+),
/// preceded by dfdTotalSize.
std::vector<uint8_t> r8UnormDfd() {
    constexpr uint32_t kBlockSize = 24 + 16; // header + one sample
    ByteWriter w;
    w.u32(4 + kBlockSize);          // dfdTotalSize
    w.u32(0);                       // vendorId 0 (KHR) | descriptorType 0 (basic) << 17
    w.u32(2u | (kBlockSize << 16)); // versionNumber 2 (1.3) | descriptorBlockSize << 16
    w.u8(1);                        // colorModel KHR_DF_MODEL_RGBSDA
    w.u8(1);                        // colorPrimaries KHR_DF_PRIMARIES_BT709
    w.u8(1);                        // transferFunction KHR_DF_TRANSFER_LINEAR
    w.u8(0);                        // flags: alpha straight
    w.u32(0);                       // texelBlockDimension0..3 = 1x1x1x1 (stored minus one)
    w.u32(1);                       // bytesPlane0 = 1, bytesPlane1..3 = 0
    w.u32(0);                       // bytesPlane4..7 = 0
    // Sample 0: bitOffset 0 | bitLength (8-1) << 16 | channelType RED (0) << 24, qualifiers 0
    w.u32(0u | (7u << 16) | (0u << 24));
    w.u32(0);   // samplePosition0..3
    w.u32(0);   // sampleLower
    w.u32(255); // sampleUpper
    return std::move(w.bytes());
}

/// Key/value data, entries sorted by key as the spec requires, each padded to 4 bytes.
std::vector<uint8_t> keyValueData(const Tam& tam) {
    const std::pair<std::string, std::string> entries[] = {
        {"KTXorientation", "rd"},
        {"KTXwriter", std::string("hatch ") + hatch::versionString()},
        {std::string(kKtx2SpecKey), specToText(tam.spec)},
    };
    ByteWriter w;
    for (const auto& [key, value] : entries) {
        w.u32(static_cast<uint32_t>(key.size() + 1 + value.size() + 1));
        w.append({reinterpret_cast<const uint8_t*>(key.data()), key.size()});
        w.u8(0);
        w.append({reinterpret_cast<const uint8_t*>(value.data()), value.size()});
        w.u8(0);
        w.align(4);
    }
    return std::move(w.bytes());
}

} // namespace

std::vector<uint8_t> encodeKtx2(const Tam& tam) {
    const uint32_t levelCount = tam.mipCount;
    const std::vector<uint8_t> dfd = r8UnormDfd();
    const std::vector<uint8_t> kvd = keyValueData(tam);
    const size_t dfdOffset = kHeaderSize + kLevelIndexEntrySize * levelCount;
    const size_t kvdOffset = dfdOffset + dfd.size();

    // Level data goes smallest first; note where each level lands.
    std::vector<uint64_t> offsets(levelCount);
    std::vector<uint64_t> lengths(levelCount);
    size_t end = kvdOffset + kvd.size();
    for (uint32_t m = levelCount; m-- > 0;) {
        end = (end + kLevelAlignment - 1) / kLevelAlignment * kLevelAlignment;
        offsets[m] = end;
        lengths[m] = tam.mipOffset(m + 1) - tam.mipOffset(m);
        end += lengths[m];
    }

    ByteWriter w;
    w.append(kKtx2Identifier);
    w.u32(kVkFormatR8Unorm);
    w.u32(1); // typeSize
    w.u32(tam.finestSize);
    w.u32(tam.finestSize);
    w.u32(0); // pixelDepth
    w.u32(tam.toneCount);
    w.u32(1); // faceCount
    w.u32(levelCount);
    w.u32(0); // supercompressionScheme: none
    w.u32(static_cast<uint32_t>(dfdOffset));
    w.u32(static_cast<uint32_t>(dfd.size()));
    w.u32(static_cast<uint32_t>(kvdOffset));
    w.u32(static_cast<uint32_t>(kvd.size()));
    w.u64(0); // sgdByteOffset
    w.u64(0); // sgdByteLength
    for (uint32_t m = 0; m < levelCount; ++m) {
        w.u64(offsets[m]);
        w.u64(lengths[m]);
        w.u64(lengths[m]); // uncompressedByteLength
    }
    w.append(dfd);
    w.append(kvd);
    for (uint32_t m = levelCount; m-- > 0;) {
        w.align(kLevelAlignment);
        w.append(std::span<const uint8_t>(tam.texels).subspan(tam.mipOffset(m), lengths[m]));
    }
    return std::move(w.bytes());
}

Result<void> writeKtx2(const Tam& tam, const std::string& path) {
    if (tam.mipCount == 0 || tam.texels.size() != tam.mipOffset(tam.mipCount))
        return makeError("cannot write '" + path + "': the TAM has " +
                         std::to_string(tam.texels.size()) + " texel bytes, expected " +
                         std::to_string(tam.mipOffset(tam.mipCount)));
    return writeFileAtomically(path, encodeKtx2(tam));
}

} // namespace hatch::bake
