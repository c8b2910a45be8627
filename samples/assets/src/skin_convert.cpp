// convertSkin: the bones' weight lists regrouped per vertex (counted, then filled), then the
// four largest influences of each vertex.
#include "skin_convert.hpp"

#include "ai_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace hatch::assets {

namespace {

struct Influence {
    uint16_t joint;
    double weight; ///< double: the weights of one bone on a vertex add up without overflow
};

/// "bone 'NAME'", or "bone INDEX" for a bone without a name.
std::string boneLabel(const aiBone& bone, unsigned index) {
    const std::string name = bone.mName.C_Str();
    if (name.empty())
        return std::string("bone ").append(std::to_string(index));
    return std::string("bone '").append(name).append("'");
}

/// The joint a vertex without influence follows: the joint of the nearest ancestor of
/// `meshNode` (itself included), else the joint with the fewest ancestors.
uint16_t fallbackJoint(const std::vector<Joint>& joints, const std::vector<Node>& nodes,
                       uint32_t meshNode) {
    std::vector<std::optional<uint16_t>> jointOfNode(nodes.size());
    for (size_t j = joints.size(); j-- > 0;) // the lowest joint of a node wins
        jointOfNode[joints[j].node] = static_cast<uint16_t>(j);
    for (std::optional<uint32_t> n = meshNode; n && *n < nodes.size(); n = nodes[*n].parent)
        if (jointOfNode[*n])
            return *jointOfNode[*n];
    auto depth = [&](uint32_t node) {
        size_t d = 0;
        for (std::optional<uint32_t> p = nodes[node].parent; p; p = nodes[*p].parent)
            ++d;
        return d;
    };
    uint16_t best = 0;
    size_t bestDepth = std::numeric_limits<size_t>::max();
    for (size_t j = 0; j < joints.size(); ++j)
        if (const size_t d = depth(joints[j].node); d < bestDepth) {
            best = static_cast<uint16_t>(j);
            bestDepth = d;
        }
    return best;
}

Result<void> checkWeights(const aiBone& bone, unsigned index, unsigned vertexCount) {
    if (bone.mNumWeights > 0 && !bone.mWeights)
        return makeError(boneLabel(bone, index) + " has no weight array");
    for (unsigned w = 0; w < bone.mNumWeights; ++w) {
        const aiVertexWeight& weight = bone.mWeights[w];
        if (weight.mVertexId >= vertexCount)
            return makeError(boneLabel(bone, index) + " weights vertex " +
                             std::to_string(weight.mVertexId) + " of a mesh of " +
                             std::to_string(vertexCount) + " vertices");
        if (!std::isfinite(weight.mWeight))
            return makeError(boneLabel(bone, index) + " has a weight that is not finite");
        if (weight.mWeight < 0)
            return makeError(boneLabel(bone, index) + " has a negative weight");
    }
    return {};
}

/// The bone's node: the node assimp bound it to (aiBone::mNode, filled by
/// aiProcess_PopulateArmatureData, which never binds a bone to a node holding meshes), else
/// the first node of its name.
std::optional<uint32_t> boneNode(const aiBone& bone, const NodeNames& names,
                                 const NodeIndices* indexOf) {
    if (bone.mNode && indexOf)
        if (const auto found = indexOf->find(bone.mNode); found != indexOf->end())
            return found->second;
    if (const auto found = names.find(bone.mName.C_Str()); found != names.end())
        return found->second;
    return std::nullopt;
}

Result<std::vector<Joint>> readJoints(const aiMesh& mesh, const NodeNames& names,
                                      const NodeIndices* indexOf) {
    std::vector<Joint> joints;
    for (unsigned b = 0; b < mesh.mNumBones; ++b) {
        if (!mesh.mBones[b])
            return makeError("bone " + std::to_string(b) + " is missing");
        const aiBone& bone = *mesh.mBones[b];
        const std::optional<uint32_t> node = boneNode(bone, names, indexOf);
        if (!node)
            return makeError(boneLabel(bone, b) + " has no node of its name");
        const Matrix4 offset = toMatrix4(bone.mOffsetMatrix);
        if (!std::all_of(offset.begin(), offset.end(), [](float v) { return std::isfinite(v); }))
            return makeError(boneLabel(bone, b) + " has an offset matrix that is not finite");
        if (auto checked = checkWeights(bone, b, mesh.mNumVertices); !checked)
            return checked.error();
        joints.push_back({*node, offset});
    }
    return joints;
}

/// The four largest of `influences` (one per joint, none of weight 0), normalised; full
/// weight on `fallback` when there are none.
VertexSkin strongest(std::span<Influence> influences, uint16_t fallback) {
    std::sort(influences.begin(), influences.end(), [](const Influence& a, const Influence& b) {
        return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
    });
    const size_t kept = std::min<size_t>(influences.size(), 4);
    double sum = 0;
    for (size_t k = 0; k < kept; ++k)
        sum += influences[k].weight;
    VertexSkin skin;
    if (!(sum > 0)) {
        skin.joints[0] = fallback;
        return skin; // weights {1, 0, 0, 0}
    }
    for (size_t k = 0; k < 4; ++k) {
        skin.joints[k] = k < kept ? influences[k].joint : skin.joints[0];
        skin.weights[k] = k < kept ? static_cast<float>(influences[k].weight / sum) : 0.0f;
    }
    return skin;
}

} // namespace

Result<SkinConversion> convertSkin(const aiMesh& mesh, const std::vector<Node>& nodes,
                                   const NodeNames& names, uint32_t meshNode,
                                   const NodeIndices* indexOf) {
    if (mesh.mNumBones > kMaxJointsPerMesh)
        return makeError(std::to_string(mesh.mNumBones) + " bones is more than the limit of " +
                         std::to_string(kMaxJointsPerMesh));
    if (!mesh.mBones)
        return makeError("the bone array is missing");
    auto joints = readJoints(mesh, names, indexOf);
    if (!joints)
        return joints.error();

    // The influences regrouped by vertex: counted, then placed (in joint order per vertex).
    const size_t vertexCount = mesh.mNumVertices;
    std::vector<size_t> start(vertexCount + 1, 0);
    for (unsigned b = 0; b < mesh.mNumBones; ++b)
        for (unsigned w = 0; w < mesh.mBones[b]->mNumWeights; ++w)
            ++start[mesh.mBones[b]->mWeights[w].mVertexId + 1];
    for (size_t v = 0; v < vertexCount; ++v)
        start[v + 1] += start[v];
    std::vector<Influence> influences(start[vertexCount]);
    std::vector<size_t> filled(start.begin(), start.end() - 1);
    for (unsigned b = 0; b < mesh.mNumBones; ++b)
        for (unsigned w = 0; w < mesh.mBones[b]->mNumWeights; ++w) {
            const aiVertexWeight& weight = mesh.mBones[b]->mWeights[w];
            influences[filled[weight.mVertexId]++] = {static_cast<uint16_t>(b), weight.mWeight};
        }

    SkinConversion out;
    const uint16_t fallback = fallbackJoint(*joints, nodes, meshNode);
    out.skin.reserve(vertexCount);
    for (size_t v = 0; v < vertexCount; ++v) {
        std::span<Influence> mine(influences.data() + start[v], start[v + 1] - start[v]);
        // Several weights of one bone on a vertex add up (they are in joint order here).
        size_t merged = 0;
        for (size_t i = 0; i < mine.size(); ++i) {
            if (mine[i].weight == 0)
                continue;
            if (merged > 0 && mine[merged - 1].joint == mine[i].joint)
                mine[merged - 1].weight += mine[i].weight;
            else
                mine[merged++] = mine[i];
        }
        out.skin.push_back(strongest(mine.first(merged), fallback));
    }
    out.joints = std::move(*joints);
    return out;
}

} // namespace hatch::assets
