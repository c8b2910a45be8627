#include "mesh/skin.hpp"

#include <cmath>

namespace hatch::detail {

std::string validateSkin(const MeshData& mesh) {
    if (mesh.skin.empty()) {
        if (mesh.jointCount != 0)
            return "jointCount is " + std::to_string(mesh.jointCount) +
                   " but the mesh has no skin (0 for a rigid mesh)";
        return {};
    }
    if (mesh.skin.size() != mesh.vertices.size())
        return "skin has " + std::to_string(mesh.skin.size()) + " entries for " +
               std::to_string(mesh.vertices.size()) + " vertices";
    if (mesh.jointCount == 0 || mesh.jointCount > kMaxJointsPerMesh)
        return "jointCount " + std::to_string(mesh.jointCount) +
               " of a skinned mesh is not in 1.." + std::to_string(kMaxJointsPerMesh);
    for (size_t v = 0; v < mesh.skin.size(); ++v) {
        const VertexSkin& s = mesh.skin[v];
        const std::string where = "vertex " + std::to_string(v) + "'s skin ";
        double sum = 0;
        for (int i = 0; i < 4; ++i) {
            if (s.joints[i] >= mesh.jointCount)
                return where + "names joint " + std::to_string(s.joints[i]) + " of " +
                       std::to_string(mesh.jointCount);
            if (!std::isfinite(s.weights[i]) || s.weights[i] < 0)
                return where + "has a negative or non-finite weight";
            sum += s.weights[i];
        }
        if (std::abs(sum - 1.0) > 1e-3)
            return where + "weights sum to " + std::to_string(sum) + ", not 1";
    }
    return {};
}

} // namespace hatch::detail
