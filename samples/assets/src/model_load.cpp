// loadModel: import, flatten the nodes, convert each mesh instance, attach its material's
// colour and texture, and check the result.
#include "hatch/assets/model.hpp"

#include "material_read.hpp"
#include "mesh_convert.hpp"
#include "node_walk.hpp"
#include "scene_import.hpp"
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

Bounds boundsOf(const std::vector<Part>& parts) {
    constexpr float kHuge = std::numeric_limits<float>::max();
    Bounds bounds{{kHuge, kHuge, kHuge}, {-kHuge, -kHuge, -kHuge}};
    for (const Part& part : parts)
        for (const Vertex& v : part.mesh.vertices)
            for (size_t c = 0; c < 3; ++c) {
                bounds.min[c] = std::min(bounds.min[c], v.position[c]);
                bounds.max[c] = std::max(bounds.max[c], v.position[c]);
            }
    return bounds;
}

Result<Model> buildModel(const fs::path& path, const aiScene& scene, const LoadLimits& limits) {
    auto instances = meshInstances(scene);
    if (!instances)
        return modelError(path, instances.error().message);
    if (auto totals = checkTotals(scene, *instances, limits); !totals)
        return modelError(path, totals.error().message);

    Model model;
    TextureSet textures(scene, path, limits);
    for (const MeshInstance& instance : *instances) {
        const aiMesh& source = *scene.mMeshes[instance.mesh];
        Part part;
        part.name = instance.name;
        part.mesh = convertMesh(source, instance.world);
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
    model.textures = textures.take();
    model.bounds = boundsOf(model.parts);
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
