// Image decoding for base-colour textures: files and in-memory encoded images through
// OpenImageIO, and assimp's uncompressed embedded texels. Every result is RGBA8, top row first.
#pragma once

#include "hatch/assets/model.hpp"

#include <assimp/texture.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

namespace hatch::assets {

/// Every decoder refuses a texture beyond its budget with ErrorCode::OutOfMemory (a limit, never
/// left out quietly); other failures (no such file, not an image) have other codes.

/// What one more texture may still take.
struct TextureBudget {
    uint32_t maxSide = 0;
    uint64_t bytesLeft = 0; ///< bytes: RGBA8, and while decoding the file's channels too
};

/// Decodes the image file at `path`. Errors name the file.
Result<Texture> decodeImageFile(const std::filesystem::path& path, const TextureBudget& budget);

/// Decodes an encoded image (PNG, JPEG, ...) held in memory; `formatHint` is a file
/// extension such as "png" (may be empty: the format is then guessed from the bytes).
/// Errors name `source`.
Result<Texture> decodeImageBytes(std::span<const uint8_t> bytes, std::string_view formatHint,
                                 const std::string& source, const TextureBudget& budget);

/// Decodes an assimp embedded texture: compressed (mHeight == 0) through decodeImageBytes,
/// else its ARGB8888 texels.
Result<Texture> decodeEmbedded(const aiTexture& texture, const std::string& source,
                               const TextureBudget& budget);

} // namespace hatch::assets
