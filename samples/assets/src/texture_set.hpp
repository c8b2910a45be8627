// TextureSet: the textures of one model, each decoded once however many parts use it.
#pragma once

#include "hatch/assets/model.hpp"

#include <assimp/scene.h>

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace hatch::assets {

class TextureSet {
public:
    /// `modelPath` is the model file: external textures are relative to its folder.
    TextureSet(const aiScene& scene, std::filesystem::path modelPath, const LoadLimits& limits);

    /// The index of the texture a material refers to as `reference` ("*N" for embedded
    /// texture N, an embedded texture's file name, or a path relative to the model), decoding
    /// it on first use. Errors name the texture.
    Result<uint32_t> indexOf(const std::string& reference);

    /// Whether a failure of indexOf may be left out with a warning: a texture that is missing
    /// or cannot be decoded, not one refused by a limit or the base folder.
    static bool tolerable(const Error& error);

    std::vector<Texture> take() { return std::move(textures_); }

private:
    Result<Texture> decode(const std::string& reference);

    const aiScene& scene_;
    std::filesystem::path modelPath_;
    uint32_t maxSide_;
    uint64_t bytesLeft_;
    std::filesystem::path baseDir_; ///< empty: anywhere
    std::map<std::string, uint32_t> indices_;
    std::vector<Texture> textures_;
};

} // namespace hatch::assets
