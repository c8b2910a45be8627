// readMaterial: assimp material keys to MaterialInfo.
#include "material_read.hpp"

#include <assimp/GltfMaterial.h>

#include <algorithm>
#include <cmath>

namespace hatch::assets {

namespace {

float unit(float value) {
    return std::isfinite(value) ? std::clamp(value, 0.0f, 1.0f) : 1.0f;
}

std::optional<std::string> firstTexture(const aiMaterial& material) {
    for (const aiTextureType type : {aiTextureType_BASE_COLOR, aiTextureType_DIFFUSE}) {
        if (material.GetTextureCount(type) == 0)
            continue;
        aiString path;
        if (material.GetTexture(type, 0, &path) == AI_SUCCESS && path.length > 0)
            return std::string(path.C_Str());
    }
    return std::nullopt;
}

} // namespace

MaterialInfo readMaterial(const aiMaterial& material) {
    MaterialInfo info;
    aiColor4D color(1, 1, 1, 1);
    if (material.Get(AI_MATKEY_BASE_COLOR, color) != AI_SUCCESS) {
        color = aiColor4D(1, 1, 1, 1);
        if (material.Get(AI_MATKEY_COLOR_DIFFUSE, color) != AI_SUCCESS)
            color = aiColor4D(1, 1, 1, 1);
        float opacity = 1;
        if (material.Get(AI_MATKEY_OPACITY, opacity) == AI_SUCCESS)
            color.a = opacity;
    }
    info.baseColor = {unit(color.r), unit(color.g), unit(color.b), unit(color.a)};
    info.texture = firstTexture(material);
    int twoSided = 0;
    if (material.Get(AI_MATKEY_TWOSIDED, twoSided) == AI_SUCCESS)
        info.twoSided = twoSided != 0;
    aiString mode;
    if (material.Get(AI_MATKEY_GLTF_ALPHAMODE, mode) == AI_SUCCESS)
        info.alphaMode = mode.C_Str();
    float cutoff = 0.5f;
    if (material.Get(AI_MATKEY_GLTF_ALPHACUTOFF, cutoff) == AI_SUCCESS)
        info.alphaCutoff = std::isfinite(cutoff) ? std::clamp(cutoff, 0.0f, 1.0f) : 0.5f;
    return info;
}

} // namespace hatch::assets
