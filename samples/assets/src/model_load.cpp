// loadModel: import, walk the nodes, convert each mesh instance (flattened, or skinned in
// its bind pose), attach its material's colour and texture, read the animation clips, and
// check the result.
#include "hatch/assets/model.hpp"

#include "animation_read.hpp"
#include "material_read.hpp"
#include "mesh_convert.hpp"
#include "node_walk.hpp"
#include "pose_math.hpp"
#include "scene_import.hpp"
#include "skin_convert.hpp"
#include "texture_set.hpp"

#include <algorithm>
#include <limits>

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

/// Rigid parts' positions as they are, skinned parts' in the rest pose.
Bounds boundsOf(const Model& model) {
    constexpr float kHuge = std::numeric_limits<float>::max();
    Bounds bounds{{kHuge, kHuge, kHuge}, {-kHuge, -kHuge, -kHuge}};
    const std::vector<std::vector<float>> palettes = posePalettes(model, std::nullopt, 0);
    for (size_t p = 0; p < model.parts.size(); ++p) {
        const MeshData& mesh = model.parts[p].mesh;
        for (size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vertex& v = mesh.vertices[i];
            const std::array<float, 3> position =
                mesh.skin.empty()
                    ? std::array<float, 3>{v.position[0], v.position[1], v.position[2]}
                    : skinnedPosition(v, mesh.skin[i], palettes[p]);
            for (size_t c = 0; c < 3; ++c) {
                bounds.min[c] = std::min(bounds.min[c], position[c]);
                bounds.max[c] = std::max(bounds.max[c], position[c]);
            }
        }
    }
    return bounds;
}

/// The instance's mesh: flattened into model space, or for a mesh with bones in its bind
/// pose with its skin and joints.
Result<Part> convertPart(const aiMesh& source, const MeshInstance& instance,
                         const std::vector<Node>& nodes, const NodeNames& names) {
    Part part;
    part.name = instance.name;
    part.node = instance.node;
    if (source.mNumBones == 0) {
        part.mesh = convertMesh(source, instance.world);
        return part;
    }
    part.mesh = convertMesh(source, aiMatrix4x4());
    auto skin = convertSkin(source, nodes, names, instance.node);
    if (!skin)
        return skin.error();
    part.mesh.skin = std::move(skin->skin);
    part.mesh.jointCount = static_cast<uint32_t>(skin->joints.size());
    part.joints = std::move(skin->joints);
    return part;
}

Result<Model> buildModel(const fs::path& path, const aiScene& scene, const LoadLimits& limits) {
    auto walk = walkNodes(scene);
    if (!walk)
        return modelError(path, walk.error().message);
    if (auto totals = checkTotals(scene, walk->instances, limits); !totals)
        return modelError(path, totals.error().message);
    const NodeNames names = nodeNames(walk->nodes);

    Model model;
    TextureSet textures(scene, path, limits);
    for (const MeshInstance& instance : walk->instances) {
        const aiMesh& source = *scene.mMeshes[instance.mesh];
        auto converted = convertPart(source, instance, walk->nodes, names);
        if (!converted)
            return modelError(path, std::string("mesh '")
                                        .append(instance.name)
                                        .append("': ")
                                        .append(converted.error().message));
        Part part = std::move(*converted);
        if (part.mesh.indices.empty())
            continue; // points or lines only
        if (const std::string problem = validateMesh(part.mesh); !problem.empty())
            return modelError(
                path, std::string("mesh '").append(part.name).append("': ").append(problem));
        if (source.mMaterialIndex < scene.mNumMaterials) {
            const MaterialInfo material = readMaterial(*scene.mMaterials[source.mMaterialIndex]);
            part.baseColor = material.baseColor;
            if (material.texture) {
                auto index = textures.indexOf(*material.texture);
                if (!index)
                    return modelError(path, index.error().message);
                part.texture = *index;
            }
        }
        model.parts.push_back(std::move(part));
    }
    if (model.parts.empty())
        return modelError(path, "the model has no triangles");
    auto animations = readAnimations(scene, walk->nodes, names);
    if (!animations)
        return modelError(path, animations.error().message);
    model.textures = textures.take();
    model.skeleton.nodes = std::move(walk->nodes);
    model.skeleton.animations = std::move(*animations);
    model.bounds = boundsOf(model);
    return model;
}

} // namespace

Result<Model> loadModel(const fs::path& path, const LoadLimits& limits) {
    auto imported = importScene(path, limits);
    if (!imported)
        return imported.error();
    try {
        return buildModel(path, *imported->scene, limits);
    } catch (const std::exception& e) { // std::bad_alloc on a huge but valid model
        return modelError(path, std::string("cannot load the model: ").append(e.what()));
    }
}

} // namespace hatch::assets
