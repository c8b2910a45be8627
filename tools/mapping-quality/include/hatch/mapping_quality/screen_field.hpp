// The direction field as the camera sees it: a CPU rasteriser of the measured meshes with the
// renderer's matrices, which gives per pixel the coverage and the screen directions of the two
// arms of the cross field (d and n × d, each up to sign).
//
// Per triangle the three vertices' field directions are first brought to one representative
// (of d, -d, n × d, -n × d the one nearest the first vertex's d), then interpolated
// perspective-correctly with the position and the normal; the pixel's screen directions are
// those of the short segments from the interpolated point along d and along n × d, projected
// with the same view and projection. Depth-tested; back faces culled unless the mesh is drawn
// double-sided (Material::doubleSided), as the renderer does.
#pragma once

#include "hatch/mapping_quality/screen_image.hpp"
#include "hatch/mesh.hpp"
#include "hatch/renderer.hpp"

#include <array>
#include <span>
#include <vector>

namespace hatch::mapping_quality {

/// One mesh placed in the scene, with its per-vertex field directions (unit, tangent; empty:
/// the mesh only adds coverage and occlusion; a NaN direction: no field on that vertex's
/// triangles).
struct FieldMesh {
    const MeshData* mesh = nullptr;
    std::span<const std::array<float, 3>> directions;
    std::array<float, 16> model{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    bool doubleSided = false; ///< back faces drawn too
};

struct ScreenField {
    CoverageMask mask;
    /// Per pixel, radians in [0, π): the screen direction of d and of n × d; NaN where no
    /// field covers the pixel.
    std::vector<float> angleA, angleB;

    bool hasField(uint32_t x, uint32_t y) const;
};

/// Rasterises `meshes` as `camera` sees them into a width × height image (Vulkan clip space,
/// the viewport covering the whole image).
ScreenField rasteriseField(std::span<const FieldMesh> meshes, const Camera& camera, uint32_t width,
                           uint32_t height);

} // namespace hatch::mapping_quality
