// The benchmark's skinned mode: a copy of a scene mesh bound to a chain of joints along X, and
// a palette that bends the chain, so skinning is timed on the same triangles.
#pragma once

#include "hatch/mesh.hpp"

#include <cstdint>
#include <vector>

namespace hatch::bench {

/// `mesh` with `joints` joints spread evenly over its X extent: each vertex weighs on the
/// joints on either side of its X (linear blend), and on up to two more with weight 0.
MeshData withJointChain(const MeshData& mesh, uint32_t joints);

/// A palette for such a chain: joint j turns about +Y through the origin by
/// (j - (joints - 1) / 2) · degrees.
std::vector<float> chainPalette(uint32_t joints, float degrees);

} // namespace hatch::bench
