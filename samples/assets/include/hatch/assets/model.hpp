// Model files as renderable parts: loadModel reads a glTF 2.0 (.gltf with external or
// data-URI buffers, .glb), OBJ (+MTL), Collada (.dae), DirectX (.x) or any other format
// assimp knows, flattens its node hierarchy into world-space triangle meshes and decodes the
// base-colour textures the parts use.
//
// This lives outside the library proper (hatch::hatch knows nothing of assimp or image
// files): it is the sample programs' and tests' model loader.
//
// Conventions of the output: the MeshData conventions of hatch/mesh.hpp (counter-clockwise
// front faces, unit normals, glTF tangents), and UVs with v = 0 at the top row of the
// texture image, as Vulkan samples it; a texture's first row is its top row.
#pragma once

#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace hatch::assets {

/// A decoded base-colour texture: RGBA8, row-major, top row first.
struct Texture {
    uint32_t width = 0;
    uint32_t height = 0;
    std::vector<uint8_t> rgba; ///< width * height * 4 bytes
    std::string source;        ///< the file it came from, or "embedded #N" / "MODEL (embedded)"
};

/// One mesh instance of the model, in model space (its node transforms applied).
struct Part {
    std::string name;                           ///< the node's name, or the mesh's
    MeshData mesh;                              ///< valid: validateMesh(mesh) is empty
    std::array<float, 4> baseColor{1, 1, 1, 1}; ///< linear RGBA: baseColorFactor / diffuse
    std::optional<uint32_t> texture;            ///< index into Model::textures
};

/// An axis-aligned box.
struct Bounds {
    std::array<float, 3> min{0, 0, 0};
    std::array<float, 3> max{0, 0, 0};

    std::array<float, 3> center() const;
    /// The largest side, 0 for a single point.
    float largestSide() const;
};

struct Model {
    std::vector<Part> parts; ///< at least one
    std::vector<Texture> textures;
    Bounds bounds; ///< of every part's positions
};

/// Limits on what a file may ask for; files beyond them are refused, not loaded partly.
struct LoadLimits {
    uint64_t maxFileBytes = uint64_t(1) << 30;
    uint64_t maxVertices = 16u << 20; ///< over all parts
    uint64_t maxTriangles = 16u << 20;
    uint32_t maxTextureSide = 16384;
    uint64_t maxTextureBytes = uint64_t(1) << 30; ///< RGBA8 over all textures
};

/// Loads the model at `path`. Every failure is an Error whose message starts with the path:
/// a missing or unreadable file, bytes no importer understands, a truncated or malformed
/// file, a model without triangles, a texture that is missing or cannot be decoded (the
/// message names the texture), or sizes beyond `limits`. Never throws, never aborts, prints
/// nothing.
Result<Model> loadModel(const std::filesystem::path& path, const LoadLimits& limits = {});

/// Loads an image file (PNG, JPEG, TGA, ... anything OpenImageIO reads) as a texture, within
/// the texture limits of `limits`. Errors name the file.
Result<Texture> loadTexture(const std::filesystem::path& path, const LoadLimits& limits = {});

} // namespace hatch::assets
