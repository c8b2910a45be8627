// readMaterial: what hatch uses of an assimp material: the base colour and its texture.
#pragma once

#include <assimp/material.h>

#include <array>
#include <optional>
#include <string>

namespace hatch::assets {

struct MaterialInfo {
    std::array<float, 4> baseColor{1, 1, 1, 1};
    /// As written in the file: a path relative to the model, or "*N" for embedded texture N.
    std::optional<std::string> texture;
    bool twoSided = false;    ///< glTF doubleSided, assimp's AI_MATKEY_TWOSIDED
    std::string alphaMode;    ///< glTF's "OPAQUE", "MASK", "BLEND"; empty elsewhere
    float alphaCutoff = 0.5f; ///< glTF alphaCutoff (its default 0.5), clamped to [0, 1]
};

/// The base colour is glTF's baseColorFactor where the material has one, else the diffuse
/// colour (alpha from the opacity); the texture is the first base-colour or diffuse texture.
/// A cutoff that is not finite is 0.5.
MaterialInfo readMaterial(const aiMaterial& material);

} // namespace hatch::assets
