// What a model's parts ask of their object's material: double-sided parts get a double-sided
// copy of it.
#pragma once

#include "scene_objects.hpp"

#include "hatch/renderer.hpp"

#include <vector>

namespace hatch::render_cli {

/// Points each item of a double-sided part (SceneDraw::doubleSided) whose material is
/// single-sided at a copy of that material with Material::doubleSided set, appended to
/// `materials` once per material. `items` are one per content.draws.
void applyPartSides(std::vector<Material>& materials, std::vector<DrawItem>& items,
                    const SceneContent& content);

} // namespace hatch::render_cli
