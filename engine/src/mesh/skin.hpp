// Validation of a mesh's skinning data (part of validateMesh).
#pragma once

#include "hatch/mesh.hpp"

#include <string>

namespace hatch::detail {

/// An empty string when `mesh.skin` and `mesh.jointCount` are valid (see validateMesh),
/// otherwise the first problem.
std::string validateSkin(const MeshData& mesh);

} // namespace hatch::detail
