// What a model's parts ask of their object's material: double-sided parts a double-sided copy
// of it, alpha-masked parts (and blended ones, as cutouts) a copy with their alpha cutoff.
#pragma once

#include "scene_objects.hpp"

#include "hatch/renderer.hpp"

#include <vector>

namespace hatch::render_cli {

/// Points each item whose part asks for more than its material gives (SceneDraw::doubleSided
/// on a single-sided material; SceneDraw::alpha not opaque: Material::alphaCutoff =
/// SceneDraw::alphaCutoff) at a copy of that material with those set, appended to
/// `materials` once per material and combination. `items` are one per content.draws.
void applyPartMaterials(std::vector<Material>& materials, std::vector<DrawItem>& items,
                        const SceneContent& content);

} // namespace hatch::render_cli
