#include "part_materials.hpp"

#include <map>
#include <tuple>

namespace hatch::render_cli {

void applyPartMaterials(std::vector<Material>& materials, std::vector<DrawItem>& items,
                        const SceneContent& content) {
    // (material, double-sided, cutoff) -> the copy
    std::map<std::tuple<uint32_t, bool, float>, uint32_t> copies;
    for (size_t i = 0; i < items.size() && i < content.draws.size(); ++i) {
        const SceneDraw& draw = content.draws[i];
        const uint32_t material = items[i].material;
        if (material >= materials.size())
            continue;
        const Material& base = materials[material];
        const bool doubleSided = base.doubleSided || draw.doubleSided;
        const float cutoff =
            draw.alpha != assets::AlphaMode::Opaque ? draw.alphaCutoff : base.alphaCutoff;
        if (doubleSided == base.doubleSided && cutoff == base.alphaCutoff)
            continue;
        auto [copy, added] =
            copies.emplace(std::tuple(material, doubleSided, cutoff), uint32_t(materials.size()));
        if (added) {
            Material variant = base;
            variant.doubleSided = doubleSided;
            variant.alphaCutoff = cutoff;
            materials.push_back(variant);
        }
        items[i].material = copy->second;
    }
}

void drawWithPartMaterials(std::span<const Material> materials, std::span<const DrawItem> items,
                           const SceneContent& content, PartMaterialDraw& into) {
    into.materials.assign(materials.begin(), materials.end());
    into.items.assign(items.begin(), items.end());
    applyPartMaterials(into.materials, into.items, content);
}

} // namespace hatch::render_cli
