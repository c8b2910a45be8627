// walkNodes: the node hierarchy as a list of Nodes (parents first), and the (mesh, world
// transform) pairs of every mesh reference.
#pragma once

#include "hatch/assets/skeleton.hpp"
#include "hatch/result.hpp"

#include <assimp/scene.h>

#include <optional>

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

/// Each assimp node's first Node (the identity a bone's aiBone::mNode refers to).
using NodeIndices = std::unordered_map<const aiNode*, uint32_t>;

struct NodeWalk {
    std::vector<Node> nodes; ///< depth first, in the order of the file
    std::vector<MeshInstance> instances;
    NodeIndices indexOf;
};

/// Every node, and every mesh reference of every node, depth first in the order of the
/// file. A node (or mesh) that several parents (nodes) reference appears once per path.
/// Fails on a hierarchy deeper than 1000 nodes or with more than a million node instances,
/// or a mesh index out of range (a malformed file). `rootFix` is applied before the root
/// node's own transform (in its Node::local too): the up-axis correction (up_axis.hpp).
Result<NodeWalk> walkNodes(const aiScene& scene, const aiMatrix4x4& rootFix = aiMatrix4x4());

/// The first node of each name, in the order of `nodes` (as aiNode::FindNode finds it).
using NodeNames = std::unordered_map<std::string, uint32_t>;
NodeNames nodeNames(const std::vector<Node>& nodes);

/// The node an animation channel of `name` drives. Names are not unique (a Blender export
/// calls a mesh and its bone both `Corpse`): among the nodes of that name, a joint of some
/// skinned part (`isJoint[node]`) wins, then a node that holds no mesh, then the first.
std::optional<uint32_t> channelNode(const std::string& name, const std::vector<Node>& nodes,
                                    const std::vector<bool>& isJoint,
                                    const std::vector<bool>& holdsMesh);

} // namespace hatch::assets
