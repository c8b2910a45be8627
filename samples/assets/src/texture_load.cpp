// loadTexture: one image file, on its own.
#include "hatch/assets/model.hpp"

#include "texture_decode.hpp"

#include "hatch/assets/confine.hpp"

namespace hatch::assets {

Result<Texture> loadTexture(const std::filesystem::path& path, const LoadLimits& limits) {
    if (!limits.baseDir.empty() && !pathIsUnder(limits.baseDir, path))
        return makeError("texture '" + path.string() + "': outside the base folder " +
                         limits.baseDir.string());
    return decodeImageFile(path, {limits.maxTextureSide, limits.maxTextureBytes});
}

} // namespace hatch::assets
