// loadTexture: one image file, on its own.
#include "hatch/assets/model.hpp"

#include "texture_decode.hpp"

namespace hatch::assets {

Result<Texture> loadTexture(const std::filesystem::path& path, const LoadLimits& limits) {
    return decodeImageFile(path, {limits.maxTextureSide, limits.maxTextureBytes});
}

} // namespace hatch::assets
