// convertSkin: an assimp mesh's bones as joints and per-vertex influences (hatch::VertexSkin).
#pragma once

#include "node_walk.hpp"

#include "hatch/assets/skeleton.hpp"
#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <assimp/mesh.h>

#include <vector>

namespace hatch::assets {

struct SkinConversion {
    std::vector<VertexSkin> skin; ///< one per vertex of the mesh
    std::vector<Joint> joints;    ///< one per bone, in aiMesh::mBones order
};

/// The skin of `mesh`, which has bones, instanced by node `meshNode` of `nodes`. Each bone's
/// node is the first of its name (`names`). Per vertex: the influences of one bone on it are
/// added up, the four largest kept (ties: the lower joint first) and normalised to sum to 1;
/// a vertex without influence gets full weight on the joint of its nearest ancestor (see
/// Part in model.hpp). Fails, with a message that names the bone, on more than
/// kMaxJointsPerMesh bones, a missing bone or weight array, a bone without a node, an offset
/// matrix that is not finite, or a weight that is negative, not finite or on a vertex out
/// of range.
Result<SkinConversion> convertSkin(const aiMesh& mesh, const std::vector<Node>& nodes,
                                   const NodeNames& names, uint32_t meshNode,
                                   const NodeIndices* indexOf = nullptr);

} // namespace hatch::assets
