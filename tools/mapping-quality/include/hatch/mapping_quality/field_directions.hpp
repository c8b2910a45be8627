// The direction field the measures compare the strokes with: hatch::form's cross field of each
// mesh, from its positions alone (the rest pose of a posed model), and for the field mapping
// the stroke mapping itself.
#pragma once

#include "hatch/form/stroke_mapping.hpp"
#include "hatch/mapping_quality/tone_render.hpp"
#include "hatch/mesh.hpp"
#include "hatch/result.hpp"

#include <array>
#include <vector>

namespace hatch::mapping_quality {

/// One unit tangent direction per vertex of `mesh` (hatch::form::computeDirectionField with
/// its default options).
Result<std::vector<std::array<float, 3>>> fieldDirections(const MeshData& mesh);

/// The raw principal curvature directions, against which the strokes are also measured, so
/// that the field mapping is not only judged against the field it is built from: the same
/// computation with almost no smoothing (kRawSmoothness mean edge lengths), kept only where
/// the surface is clearly anisotropic (DirectionField::anisotropy, |k1 - k2| × bounding size,
/// at least kClearAnisotropy); NaN elsewhere, which leaves those triangles without a field.
inline constexpr float kRawSmoothness = 0.5f;
inline constexpr float kClearAnisotropy = 4.0f;
Result<std::vector<std::array<float, 3>>> rawCurvatureDirections(const MeshData& mesh);

struct PreparedField {
    std::vector<std::vector<std::array<float, 3>>> fields;    ///< per mesh, per vertex
    std::vector<std::vector<std::array<float, 3>>> curvature; ///< per mesh, per vertex (raw)
    double seconds = 0; ///< the preprocessing's wall time, all meshes (not the raw field's)
};

/// The field of every mesh. With `strokeMapping`, each mesh is replaced by
/// hatch::form::buildStrokeMapping's (patch coordinates for TextureMapping::Field; vertices
/// split where patches meet, so UV and triplanar draw it as before) and its field is carried
/// to the split vertices: the field mapping is then measured against the very field it
/// follows. `curvature` is rawCurvatureDirections of the input mesh, carried likewise.
Result<PreparedField> prepareField(std::vector<SceneMesh>& meshes, bool strokeMapping,
                                   const form::StrokeMappingOptions& mappingOptions = {});

} // namespace hatch::mapping_quality
