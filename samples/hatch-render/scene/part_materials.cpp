#include "part_materials.hpp"

#include <map>

namespace hatch::render_cli {

void applyPartSides(std::vector<Material>& materials, std::vector<DrawItem>& items,
                    const SceneContent& content) {
    std::map<uint32_t, uint32_t> doubleSidedCopy; // material -> its double-sided copy
    for (size_t i = 0; i < items.size() && i < content.draws.size(); ++i) {
        const uint32_t material = items[i].material;
        if (!content.draws[i].doubleSided || material >= materials.size() ||
            materials[material].doubleSided)
            continue;
        auto [copy, added] = doubleSidedCopy.emplace(material, uint32_t(materials.size()));
        if (added) {
            Material twoSided = materials[material];
            twoSided.doubleSided = true;
            materials.push_back(twoSided);
        }
        items[i].material = copy->second;
    }
}

} // namespace hatch::render_cli
