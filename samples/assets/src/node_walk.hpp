// walkNodes: the node hierarchy as a list of Nodes (parents first), and the (mesh, world
// transform) pairs of every mesh reference.
#pragma once

#include "hatch/assets/skeleton.hpp"
#include "hatch/result.hpp"

#include <assimp/scene.h>

#include <string>
#include <unordered_map>
#include <vector>

namespace hatch::assets {

struct MeshInstance {
    unsigned mesh = 0; ///< index into aiScene::mMeshes
    uint32_t node = 0; ///< index into NodeWalk::nodes
    aiMatrix4x4 world; ///< the product of the transforms from the root down to the node
    std::string name;  ///< the node's name, else the mesh's
};

struct NodeWalk {
    std::vector<Node> nodes; ///< depth first, in the order of the file
    std::vector<MeshInstance> instances;
};

/// Every node, and every mesh reference of every node, depth first in the order of the
/// file. A node (or mesh) that several parents (nodes) reference appears once per path.
/// Fails on a hierarchy deeper than 1000 nodes or with more than a million node instances,
/// or a mesh index out of range (a malformed file).
Result<NodeWalk> walkNodes(const aiScene& scene);

/// The first node of each name, in the order of `nodes` (as aiNode::FindNode finds it).
using NodeNames = std::unordered_map<std::string, uint32_t>;
NodeNames nodeNames(const std::vector<Node>& nodes);

} // namespace hatch::assets
