// KTX 2.0 files for TAMs: uncompressed VK_FORMAT_R8_UNORM 2D array textures, one layer per
// tone, the full mip chain to 1x1, and the spec in the key/value entry "hatch.spec"
// (spec_text.hpp), so a TAM can be re-baked from its file.
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/result.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hatch::bake {

/// The 12 bytes every KTX 2.0 file starts with ("«KTX 20»\r\n\x1A\n").
inline constexpr std::array<uint8_t, 12> kKtx2Identifier = {0xAB, 0x4B, 0x54, 0x58, 0x20, 0x32,
                                                            0x30, 0xBB, 0x0D, 0x0A, 0x1A, 0x0A};
inline constexpr uint32_t kVkFormatR8Unorm = 9;
/// Key/value entry holding specToText(tam.spec).
inline constexpr std::string_view kKtx2SpecKey = "hatch.spec";

/// The file bytes for a TAM: header, level index, DFD, key/value data ("KTXorientation"="rd",
/// "KTXwriter"="hatch <version>", "hatch.spec"), then the levels smallest first.
std::vector<uint8_t> encodeKtx2(const Tam& tam);

/// encodeKtx2, written with writeFileAtomically.
Result<void> writeKtx2(const Tam& tam, const std::string& path);

/// A decoded uncompressed KTX 2.0 file (2D or 2D array, one face).
struct Ktx2Image {
    uint32_t vkFormat = 0;
    uint32_t width = 0;
    uint32_t height = 0;
    uint32_t layerCount = 0; ///< as in the file: 0 = not an array texture
    uint32_t levelCount = 0; ///< levels actually stored (a file's 0 reads as 1)
    /// In file order; values without the terminating NUL.
    std::vector<std::pair<std::string, std::string>> keyValues;
    /// levels[m] = all layers of mip m (m = 0 is the largest), tightly packed.
    std::vector<std::vector<uint8_t>> levels;
};

/// The largest file readKtx2 reads: more than the largest TAM a valid spec makes.
inline constexpr uint64_t kMaxKtx2Bytes = uint64_t(256) << 20;

/// Parses and checks a KTX 2.0 file: identifier, sizes, every offset and length within the
/// file, level byte lengths against the DFD's bytes per texel, and no level overlapping
/// another level, the header, the level index, the DFD or the key/value data. Never reads out
/// of bounds.
Result<Ktx2Image> decodeKtx2(std::span<const uint8_t> bytes);

/// readFile (regular files of at most kMaxKtx2Bytes) + decodeKtx2; errors name the path.
Result<Ktx2Image> readKtx2(const std::string& path);

/// The value of a key/value entry, if present.
std::optional<std::string> ktx2Value(const Ktx2Image& image, std::string_view key);

/// Rebuilds a Tam (texels and spec from "hatch.spec") from a file this library wrote. The spec
/// must be valid and match the image; report and strokes are left empty.
Result<Tam> tamFromKtx2(const Ktx2Image& image);

} // namespace hatch::bake
