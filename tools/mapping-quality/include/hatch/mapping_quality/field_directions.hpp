// The direction field the measures compare the strokes with: hatch::form's cross field of each
// mesh, from its positions alone (the rest pose of a posed model).
#pragma once

#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <array>
#include <vector>

namespace hatch::mapping_quality {

/// One unit tangent direction per vertex of `mesh` (hatch::form::computeDirectionField with
/// its default options).
Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData& mesh);

} // namespace hatch::mapping_quality
