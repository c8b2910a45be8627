// The direction field the measures compare the strokes with: hatch::form's cross field of each
// mesh, from its positions alone (the rest pose of a posed model), and for the field mapping
// the stroke mapping itself.
#pragma once

#include "hatch/mapping_quality/tone_render.hpp"
#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <array>
#include <vector>

namespace hatch::mapping_quality {

/// One unit tangent direction per vertex of `mesh` (hatch::form::computeDirectionField with
/// its default options).
Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData& mesh);

struct PreparedField {
    std::vector<std::vector<std::array<float, 3>>> fields; ///< per mesh, per vertex
    double seconds = 0; ///< the preprocessing's wall time, all meshes
};

/// The field of every mesh. With `strokeMapping`, each mesh is replaced by
/// hatch::form::buildStrokeMapping's (patch coordinates for TextureMapping::Field; vertices
/// split where patches meet, so UV and triplanar draw it as before) and its field is carried
/// to the split vertices: the field mapping is then measured against the very field it
/// follows.
Result<PreparedField> prepareField(std::vector<SceneMesh>& meshes, bool strokeMapping);

} // namespace hatch::mapping_quality
