// Model files as renderable parts: loadModel reads a glTF 2.0 (.gltf with external or
// data-URI buffers, .glb), OBJ (+MTL), Collada (.dae), DirectX (.x) or any other format
// assimp knows, flattens its node hierarchy into world-space triangle meshes and decodes the
// base-colour textures the parts use. Skinned meshes (meshes with bones) are not flattened:
// they keep their bind pose and their joints, and the model keeps its node hierarchy and
// animation clips (hatch/assets/skeleton.hpp) so that posePalettes can pose them at any time.
//
// This lives outside the library proper (hatch::hatch knows nothing of assimp or image
// files): it is the sample programs' and tests' model loader.
//
// Conventions of the output: the MeshData conventions of hatch/mesh.hpp (counter-clockwise
// front faces, unit normals, glTF tangents), and UVs with v = 0 at the top row of the
// texture image, as Vulkan samples it; a texture's first row is its top row.
#pragma once

#include "hatch/assets/skeleton.hpp"
#include "hatch/assets/up_axis.hpp"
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

/// One mesh instance of the model.
///
/// A rigid part (no joints) is in model space: its node transforms are applied to its
/// positions and normals.
///
/// A skinned part (an assimp mesh with bones) keeps its vertices as the file has them, in
/// mesh space and the bind pose, and its joints are the mesh's bones in aiMesh::mBones order
/// (each bone is the first node of its name, depth first). mesh.skin holds each vertex's four
/// largest influences, normalised to sum to 1 (smaller ones are dropped); mesh.jointCount is
/// joints.size(). A vertex that no bone influences follows one joint with full weight: the
/// joint whose node is the nearest ancestor of the part's node (or the node itself), else
/// the joint nearest the root of the hierarchy (fewest ancestors; the lowest index among
/// those), which is the skeleton's root joint in a usual rig. Its palette (posePalettes,
/// jointPalette) maps the bind pose into model space.
/// How a part's alpha (base colour alpha times its texture's alpha) is used.
enum class AlphaMode {
    Opaque, ///< ignored (glTF OPAQUE, and every format without a mode)
    Mask,   ///< a cutout at Part::alphaCutoff (glTF MASK)
    Blend,  ///< glTF BLEND: hatch draws no translucency; taken as a cutout at 0.5 (a warning)
};

struct Part {
    std::string name; ///< the node's name, or the mesh's
    MeshData mesh;    ///< valid: validateMesh(mesh) is empty
    /// Linear RGBA: baseColorFactor / diffuse colour (the mesh's vertex colours, where it
    /// has them, are in mesh.colors and multiply it per vertex).
    std::array<float, 4> baseColor{1, 1, 1, 1};
    std::optional<uint32_t> texture; ///< index into Model::textures
    uint32_t node = 0;               ///< the node instancing it, in Skeleton::nodes
    std::vector<Joint> joints;       ///< empty for a rigid part
    /// Both sides are meant to be seen (glTF doubleSided, assimp's two-sided flag): draw with
    /// Material::doubleSided.
    bool doubleSided = false;
    AlphaMode alphaMode = AlphaMode::Opaque;
    /// Mask: texels whose alpha is below it are cut out (glTF alphaCutoff, default 0.5).
    /// Blend: 0.5 as well.
    float alphaCutoff = 0.5f;
    /// How many vertex colours the mesh carries (MeshData::colors: COLOR_0 in glTF, vertex
    /// colours in OBJ, PLY, Collada); 0 when it has none.
    size_t vertexColors = 0;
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
    /// Of every part's positions in model space; skinned parts in the rest pose (the
    /// palette posePalettes gives without an animation).
    Bounds bounds;
    Skeleton skeleton; ///< every node of the file, and its animation clips
    /// The up axis the model was stood upright from (uprightRotation of it is applied above
    /// the root node: to rigid parts and to the skeleton alike), and where it came from:
    /// "the file (UpAxis metadata)", "the file (<up_axis>)", "ImportOptions::up", or
    /// "default" for files that say nothing (+Y as hatch uses it).
    UpAxis up;
    std::string upSource = "default";
    /// What the import let pass with a word: a texture it could not read (the part renders
    /// without it), alpha blending taken as a cutout. One line each, not escaped.
    std::vector<std::string> warnings;
};

/// Choices of how a file is imported (the limits are LoadLimits).
struct ImportOptions {
    /// The model's up axis, replacing what the file says (Collada <up_axis>, FBX UpAxis).
    std::optional<UpAxis> up;
    /// A texture that is missing or cannot be decoded fails the load instead of being left
    /// out with a warning.
    bool strictTextures = false;
};

/// Limits on what a file may ask for; files beyond them are refused, not loaded partly.
struct LoadLimits {
    uint64_t maxFileBytes = uint64_t(1) << 30;
    uint64_t maxVertices = 16u << 20; ///< over all parts
    uint64_t maxTriangles = 16u << 20;
    uint32_t maxTextureSide = 16384;
    /// Over all textures: their RGBA8 bytes, and while one decodes, its decoded channels too
    /// (a header claiming many channels counts them all). A caller loading several models
    /// and textures for one scene passes what is left of one budget (see hatch-render).
    uint64_t maxTextureBytes = uint64_t(1) << 30;
    /// Not empty: the model and every file it names (textures, buffers, material libraries)
    /// must lie under this folder (pathIsUnder, hatch/assets/confine.hpp), and only formats
    /// the import pre-scan knows (glTF, Collada, .x, OBJ, PLY, STL) are read.
    std::filesystem::path baseDir;
};

/// Loads the model at `path`. Every failure is an Error whose message starts with the path:
/// a missing or unreadable file, bytes no importer understands, a truncated or malformed
/// file, a model without triangles, a texture beyond the limits or, with
/// ImportOptions::strictTextures, one that is missing or cannot be decoded (the message names
/// the texture; without it such a texture is a warning in Model::warnings and its parts have
/// none), or sizes beyond `limits`; for skinning and animation, a mesh
/// with more than kMaxJointsPerMesh bones, a bone without a node of its name, a weight that
/// is negative or not finite or on a vertex out of range, an offset matrix, key or duration
/// that is not finite, or a rotation key of no length. Animation channels of nodes that do
/// not exist are dropped. Bones and animation channels are bound to nodes by identity where
/// the file gives it (assimp's aiBone::mNode), else by name preferring joints and nodes
/// without meshes, so a mesh and a bone of one name are told apart. Never throws, never
/// aborts, prints nothing.
Result<Model> loadModel(const std::filesystem::path& path, const LoadLimits& limits = {},
                        const ImportOptions& options = {});

/// The box around every part of `model` over clip `animation`: the rest pose's box
/// (Model::bounds) joined with the posed boxes at `samples` evenly spaced times of the clip
/// and at every key time of its channels (at most 4096 poses in all). Without a clip (or one
/// out of range), Model::bounds. Frame an animated model with it, not with the rest pose.
Bounds clipBounds(const Model& model, std::optional<size_t> animation, uint32_t samples = 64);

/// The joint palette of every part (DrawItem::joints; empty for a rigid part) at `seconds`
/// into clip `animation` of model.skeleton.animations, or in the rest pose without one; see
/// nodeLocals for the sampling. Joint j of part p: global(node, t) × offset, which maps the
/// part's bind-pose vertices into model space, like its rigid parts (skeleton.hpp). Where
/// the file's rest pose is its bind pose (as in most files), the rest palette puts every
/// vertex where the bind pose has it in model space: for glTF, where it is. Draw every part
/// with the same DrawItem::model.
std::vector<std::vector<float>> posePalettes(const Model& model, std::optional<size_t> animation,
                                             double seconds);

/// Loads an image file (PNG, JPEG, TGA, ... anything OpenImageIO reads) as a texture, within
/// the texture limits of `limits`. Errors name the file.
Result<Texture> loadTexture(const std::filesystem::path& path, const LoadLimits& limits = {});

} // namespace hatch::assets
