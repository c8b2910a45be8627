// The object section's remaining material fields: object colour, surface texture mode, ambient
// scale, the TAM-to-box-mip switch and its transition, mapping and double-sided.
#pragma once

#include "viewer_controls.hpp"

#include <array>
#include <cstdint>

namespace hatch::viewer {

/// Widgets for one object's material (`tamFinestSize` bounds the box-filter switch; UV mapping
/// is offered only when the object's meshes have UVs).
void drawMaterialExtras(Material& material, std::array<float, 3>& objectColor,
                        uint32_t tamFinestSize, bool hasUvs);

} // namespace hatch::viewer
