// meshInstances: an explicit stack, so a deep (or malicious) hierarchy cannot overflow ours.
#include "node_walk.hpp"

namespace hatch::assets {

namespace {

constexpr size_t kMaxDepth = 1000;
/// Nodes shared by several parents are visited once per path: bound the total.
constexpr size_t kMaxVisits = 1'000'000;

struct Pending {
    const aiNode* node;
    aiMatrix4x4 parentWorld;
    size_t depth;
};

} // namespace

Result<std::vector<MeshInstance>> meshInstances(const aiScene& scene) {
    std::vector<MeshInstance> instances;
    if (!scene.mRootNode)
        return instances;
    std::vector<Pending> stack = {{scene.mRootNode, aiMatrix4x4(), 0}};
    size_t visits = 0;
    while (!stack.empty()) {
        const Pending pending = stack.back();
        stack.pop_back();
        if (++visits > kMaxVisits)
            return makeError("the node hierarchy has more than " + std::to_string(kMaxVisits) +
                             " node instances");
        if (pending.depth > kMaxDepth)
            return makeError("the node hierarchy is deeper than " + std::to_string(kMaxDepth));
        const aiNode& node = *pending.node;
        const aiMatrix4x4 world = pending.parentWorld * node.mTransformation;
        for (unsigned i = 0; i < node.mNumMeshes; ++i) {
            const unsigned mesh = node.mMeshes[i];
            if (mesh >= scene.mNumMeshes)
                return makeError(std::string("node '")
                                     .append(node.mName.C_Str())
                                     .append("' refers to a missing mesh"));
            std::string name = node.mName.C_Str();
            if (name.empty())
                name = scene.mMeshes[mesh]->mName.C_Str();
            instances.push_back({mesh, world, std::move(name)});
        }
        // Pushed in reverse so that children come out in file order.
        for (unsigned i = node.mNumChildren; i-- > 0;)
            if (node.mChildren[i])
                stack.push_back({node.mChildren[i], world, pending.depth + 1});
    }
    return instances;
}

} // namespace hatch::assets
