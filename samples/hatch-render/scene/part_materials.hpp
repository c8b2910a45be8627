// What a model's parts ask of their object's material: double-sided parts a double-sided copy
// of it, alpha-masked parts (and blended ones, as cutouts) a copy with their alpha cutoff.
// hatch-render, hatch-viewer and hatch-bench-render all draw through it (hatch_render_scene).
#pragma once

#include "scene_objects.hpp"

#include "hatch/renderer.hpp"

#include <span>
#include <vector>

namespace hatch::render_cli {

/// Points each item whose part asks for more than its material gives (SceneDraw::doubleSided
/// on a single-sided material; SceneDraw::alpha not opaque: Material::alphaCutoff =
/// SceneDraw::alphaCutoff) at a copy of that material with those set, appended to
/// `materials` once per material and combination. `items` are one per content.draws.
void applyPartMaterials(std::vector<Material>& materials, std::vector<DrawItem>& items,
                        const SceneContent& content);

/// What a draw with per-object `materials` and `items` (one per content.draws) passes to the
/// renderer once applyPartMaterials has run on copies of them: for samples that keep their
/// per-object lists as they are (the viewer edits them live; the benchmark switches modes).
/// `into` keeps its storage from draw to draw.
struct PartMaterialDraw {
    std::vector<Material> materials;
    std::vector<DrawItem> items;
};
void drawWithPartMaterials(std::span<const Material> materials, std::span<const DrawItem> items,
                           const SceneContent& content, PartMaterialDraw& into);

} // namespace hatch::render_cli
