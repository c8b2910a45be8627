// walkNodes: an explicit stack, so a deep (or malicious) hierarchy cannot overflow ours.
#include "node_walk.hpp"

#include "ai_matrix.hpp"

#include <optional>

namespace hatch::assets {

namespace {

constexpr size_t kMaxDepth = 1000;
/// Nodes shared by several parents are visited once per path: bound the total.
constexpr size_t kMaxVisits = 1'000'000;

struct Pending {
    const aiNode* node;
    aiMatrix4x4 parentWorld;
    size_t depth;
    std::optional<uint32_t> parent; ///< index into NodeWalk::nodes
};

} // namespace

Result<NodeWalk> walkNodes(const aiScene& scene, const aiMatrix4x4& rootFix) {
    NodeWalk walk;
    if (!scene.mRootNode)
        return walk;
    std::vector<Pending> stack = {{scene.mRootNode, aiMatrix4x4(), 0, std::nullopt}};
    while (!stack.empty()) {
        const Pending pending = stack.back();
        stack.pop_back();
        if (walk.nodes.size() >= kMaxVisits)
            return makeError("the node hierarchy has more than " + std::to_string(kMaxVisits) +
                             " node instances");
        if (pending.depth > kMaxDepth)
            return makeError("the node hierarchy is deeper than " + std::to_string(kMaxDepth));
        const aiNode& node = *pending.node;
        const auto index = static_cast<uint32_t>(walk.nodes.size());
        const aiMatrix4x4 local =
            pending.parent ? node.mTransformation : rootFix * node.mTransformation;
        walk.nodes.push_back({node.mName.C_Str(), pending.parent, toMatrix4(local)});
        walk.indexOf.emplace(&node, index); // keeps the first
        const aiMatrix4x4 world = pending.parentWorld * local;
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            const unsigned mesh = node.mMeshes[i];
            if (mesh >= scene.mNumMeshes)
                return makeError(std::string("node '")
                                     .append(node.mName.C_Str())
                                     .append("' refers to a missing mesh"));
            std::string name = node.mName.C_Str();
            if (name.empty())
                name = scene.mMeshes[mesh]->mName.C_Str();
            walk.instances.push_back({mesh, index, world, std::move(name)});
        }
        // Pushed in reverse so that children come out in file order.
        for (unsigned i = node.mNumChildren; i-- > 0;)
            if (node.mChildren[i])
                stack.push_back({node.mChildren[i], world, pending.depth + 1, index});
    }
    return walk;
}

NodeNames nodeNames(const std::vector<Node>& nodes) {
    NodeNames names;
    for (size_t i = 0; i < nodes.size(); ++i)
        names.emplace(nodes[i].name, static_cast<uint32_t>(i)); // keeps the first
    return names;
}

} // namespace hatch::assets

namespace hatch::assets {

std::optional<uint32_t> channelNode(const std::string& name, const std::vector<Node>& nodes,
                                    const std::vector<bool>& isJoint,
                                    const std::vector<bool>& holdsMesh) {
    std::optional<uint32_t> first, meshless;
    for (size_t i = 0; i < nodes.size(); ++i) {
        if (nodes[i].name != name)
            continue;
        const auto index = static_cast<uint32_t>(i);
        if (i < isJoint.size() && isJoint[i])
            return index;
        if (!meshless && !(i < holdsMesh.size() && holdsMesh[i]))
            meshless = index;
        if (!first)
            first = index;
    }
    return meshless ? meshless : first;
}

} // namespace hatch::assets
