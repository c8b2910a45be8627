// loadModel: import, walk the nodes, convert each mesh instance (flattened, or skinned in
// its bind pose), attach its material's colour and texture, read the animation clips, and
// check the result.
#include "hatch/assets/model.hpp"

#include "ai_matrix.hpp"
#include "animation_read.hpp"
#include "material_read.hpp"
#include "mesh_convert.hpp"
#include "node_walk.hpp"
#include "pose_bounds.hpp"
#include "pose_math.hpp"
#include "scene_import.hpp"
#include "skin_convert.hpp"
#include "texture_set.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fs = std::filesystem;

namespace hatch::assets {

namespace {

/// The vertex and triangle totals of every instance, checked before any conversion.
Result<void> checkTotals(const aiScene& scene, const std::vector<MeshInstance>& instances,
                         const LoadLimits& limits) {
    uint64_t vertices = 0, faces = 0;
    for (const MeshInstance& instance : instances) {
        vertices += scene.mMeshes[instance.mesh]->mNumVertices;
        faces += scene.mMeshes[instance.mesh]->mNumFaces;
    }
    if (vertices > limits.maxVertices)
        return makeError(std::to_string(vertices) + " vertices is more than the limit of " +
                         std::to_string(limits.maxVertices));
    if (faces > limits.maxTriangles)
        return makeError(std::to_string(faces) + " triangles is more than the limit of " +
                         std::to_string(limits.maxTriangles));
    return {};
}

/// The up axis the file says (FBX and others: assimp's UpAxis / UpAxisSign metadata; Collada:
/// <up_axis>), and the rotation still to apply above the root for `options`.
struct Upright {
    UpAxis up;
    std::string source = "default";
    aiMatrix4x4 rootFix;
};

Upright uprightFor(const ImportedScene& imported, const ImportOptions& options) {
    Upright upright;
    if (options.up) { // assimp was told to leave Collada's root alone
        upright.up = *options.up;
        upright.source = "ImportOptions::up";
        upright.rootFix = toAiMatrix(uprightRotation(*options.up));
        return upright;
    }
    if (imported.colladaUp) { // assimp's Collada importer has turned the root already
        upright.up = *imported.colladaUp;
        upright.source = "the file (<up_axis>)";
        return upright;
    }
    const aiMetadata* meta = imported.scene->mMetaData;
    int32_t axis = 1, sign = 1;
    if (meta && meta->Get("UpAxis", axis) && axis >= 0 && axis <= 2) {
        if (!meta->Get("UpAxisSign", sign))
            sign = 1;
        upright.up = UpAxis{uint32_t(axis), sign < 0};
        upright.source = "the file (UpAxis metadata)";
        upright.rootFix = toAiMatrix(uprightRotation(upright.up));
    }
    return upright;
}

/// The mesh's first vertex-colour set as RGBA8 (MeshData::colors: convertPart keeps assimp's
/// vertex order), each channel clamped to [0, 1]; a channel that is not finite is taken as 1.
/// Empty without one.
std::vector<VertexColor> vertexColors(const aiMesh& mesh) {
    std::vector<VertexColor> colors;
    if (!mesh.HasVertexColors(0))
        return colors;
    auto byte = [](float x) {
        return uint8_t(std::lround(std::isfinite(x) ? std::clamp(x, 0.0f, 1.0f) * 255.0f : 255.0f));
    };
    colors.reserve(mesh.mNumVertices);
    for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
        const aiColor4D& c = mesh.mColors[0][i];
        colors.push_back({{byte(c.r), byte(c.g), byte(c.b), byte(c.a)}});
    }
    return colors;
}

/// The instance's mesh: flattened into model space, or for a mesh with bones in its bind
/// pose with its skin and joints.
Result<Part> convertPart(const aiMesh& source, const MeshInstance& instance, const NodeWalk& walk,
                         const NodeNames& names) {
    const std::vector<Node>& nodes = walk.nodes;
    Part part;
    part.name = instance.name;
    part.node = instance.node;
    if (source.mNumBones == 0) {
        part.mesh = convertMesh(source, instance.world);
        return part;
    }
    part.mesh = convertMesh(source, aiMatrix4x4());
    auto skin = convertSkin(source, nodes, names, instance.node, &walk.indexOf);
    if (!skin)
        return skin.error();
    part.mesh.skin = std::move(skin->skin);
    part.mesh.jointCount = static_cast<uint32_t>(skin->joints.size());
    part.joints = std::move(skin->joints);
    return part;
}

/// The material's colour, texture, sides and alpha on `part`; a texture that cannot be read is
/// a warning (or, strict, an error).
Result<void> applyMaterial(const MaterialInfo& material, Part& part, TextureSet& textures,
                           const ImportOptions& options, std::vector<std::string>& warnings,
                           std::set<std::string>& missingTextures) {
    for (size_t c = 0; c < 4; ++c)
        part.baseColor[c] *= material.baseColor[c];
    part.doubleSided = material.twoSided;
    part.alphaCutoff = material.alphaCutoff;
    if (material.alphaMode == "MASK") {
        part.alphaMode = AlphaMode::Mask;
    } else if (material.alphaMode == "BLEND") {
        part.alphaMode = AlphaMode::Blend;
        part.alphaCutoff = 0.5f;
        warnings.push_back("mesh '" + part.name +
                           "': alpha blending (BLEND) is taken as a cutout at alpha 0.5");
    }
    if (!material.texture)
        return {};
    auto index = textures.indexOf(*material.texture);
    if (index) {
        part.texture = *index;
        return {};
    }
    if (options.strictTextures || !TextureSet::tolerable(index.error()))
        return index.error();
    if (missingTextures.insert(*material.texture).second) // one warning a texture
        warnings.push_back(index.error().message + " (mesh '" + part.name +
                           "' and any other that uses it are drawn without it)");
    return {};
}

Result<Model> buildModel(const fs::path& path, const ImportedScene& imported,
                         const LoadLimits& limits, const ImportOptions& options) {
    const aiScene& scene = *imported.scene;
    const Upright upright = uprightFor(imported, options);
    auto walk = walkNodes(scene, upright.rootFix);
    if (!walk)
        return modelError(path, walk.error().message);
    if (auto totals = checkTotals(scene, walk->instances, limits); !totals)
        return modelError(path, totals.error().message);
    const NodeNames names = nodeNames(walk->nodes);

    Model model;
    model.up = upright.up;
    model.upSource = upright.source;
    TextureSet textures(scene, path, limits);
    std::vector<bool> isJoint(walk->nodes.size(), false), holdsMesh(walk->nodes.size(), false);
    std::set<std::string> missingTextures;
    for (const MeshInstance& instance : walk->instances) {
        holdsMesh[instance.node] = true;
        const aiMesh& source = *scene.mMeshes[instance.mesh];
        auto converted = convertPart(source, instance, *walk, names);
        if (!converted)
            return modelError(path, std::string("mesh '")
                                        .append(instance.name)
                                        .append("': ")
                                        .append(converted.error().message));
        Part part = std::move(*converted);
        if (part.mesh.indices.empty())
            continue; // points or lines only
        part.mesh.colors = vertexColors(source);
        part.vertexColors = part.mesh.colors.size();
        if (const std::string problem = validateMesh(part.mesh); !problem.empty())
            return modelError(
                path, std::string("mesh '").append(part.name).append("': ").append(problem));
        if (source.mMaterialIndex < scene.mNumMaterials) {
            const MaterialInfo material = readMaterial(*scene.mMaterials[source.mMaterialIndex]);
            if (auto applied = applyMaterial(material, part, textures, options, model.warnings,
                                             missingTextures);
                !applied)
                return modelError(path, applied.error().message);
        }
        for (const Joint& joint : part.joints)
            isJoint[joint.node] = true;
        model.parts.push_back(std::move(part));
    }
    if (model.parts.empty())
        return modelError(path, "the model has no triangles");
    auto animations = readAnimations(scene, walk->nodes, isJoint, holdsMesh);
    if (!animations)
        return modelError(path, animations.error().message);
    model.textures = textures.take();
    model.skeleton.nodes = std::move(walk->nodes);
    model.skeleton.animations = std::move(*animations);
    model.bounds = poseBounds(model, posePalettes(model, std::nullopt, 0));
    return model;
}

} // namespace

Result<Model> loadModel(const fs::path& path, const LoadLimits& limits,
                        const ImportOptions& options) {
    auto imported = importScene(path, limits, options);
    if (!imported)
        return imported.error();
    try {
        return buildModel(path, *imported, limits, options);
    } catch (const std::exception& e) { // std::bad_alloc on a huge but valid model
        return modelError(path, std::string("cannot load the model: ").append(e.what()));
    }
}

} // namespace hatch::assets
