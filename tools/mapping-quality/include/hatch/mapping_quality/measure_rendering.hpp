// One measurement: render the scene at the measuring tone, rasterise its field with the same
// camera, and measure the cells.
#pragma once

#include "hatch/mapping_quality/quality_summary.hpp"
#include "hatch/mapping_quality/tone_render.hpp"

#include <array>
#include <span>
#include <vector>

namespace hatch::mapping_quality {

struct Measured {
    std::vector<uint8_t> rgba; ///< the rendering, request.width × request.height
    ImageQuality quality;
};

/// Renders `renderer`'s scene (ToneRenderer::setScene with `meshes`) with `request` and
/// measures it against `fields` (one direction list per mesh, or empty for no field) and
/// `curvature` (the raw principal directions, the same way; may be empty).
Result<Measured>
measureRendering(ToneRenderer& renderer, std::span<const SceneMesh> meshes,
                 std::span<const std::vector<std::array<float, 3>>> fields,
                 const ToneRequest& request, const CellOptions& cells,
                 std::span<const std::vector<std::array<float, 3>>> curvature = {});

} // namespace hatch::mapping_quality
