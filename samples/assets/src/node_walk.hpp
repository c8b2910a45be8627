// meshInstances: the node hierarchy flattened into (mesh, world transform) pairs.
#pragma once

#include "hatch/result.hpp"

#include <assimp/scene.h>

#include <string>
#include <vector>

namespace hatch::assets {

struct MeshInstance {
    unsigned mesh = 0; ///< index into aiScene::mMeshes
    aiMatrix4x4 world; ///< the product of the transforms from the root down to the node
    std::string name;  ///< the node's name, else the mesh's
};

/// Every mesh reference of every node, depth first, in the order of the file. A mesh that
/// several nodes reference appears once per node. Fails on a hierarchy deeper than 1000
/// nodes or with more than a million node instances, or a mesh index out of range (a
/// malformed file).
Result<std::vector<MeshInstance>> meshInstances(const aiScene& scene);

} // namespace hatch::assets
