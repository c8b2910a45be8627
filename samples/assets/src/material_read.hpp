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
};

/// The base colour is glTF's baseColorFactor where the material has one, else the diffuse
/// colour (alpha from the opacity); the texture is the first base-colour or diffuse texture.
MaterialInfo readMaterial(const aiMaterial& material);

} // namespace hatch::assets
