#include "material_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cstdio>

namespace hatch::viewer {

namespace {

template <class Enum, size_t N>
void enumCombo(const char* label, Enum& value, const char* const (&names)[N]) {
    int index = std::clamp(int(value), 0, int(N) - 1);
    if (ImGui::Combo(label, &index, names, int(N)))
        value = Enum(index);
}

/// Off, or a power of two from 1 to the finest TAM size.
void boxFilterSwitch(Material& material, uint32_t finestSize) {
    char current[32];
    if (material.boxFilterCellSize == 0)
        std::snprintf(current, sizeof current, "off");
    else
        std::snprintf(current, sizeof current, "cells <= %u px", material.boxFilterCellSize);
    if (ImGui::BeginCombo("box-mip switch", current)) {
        if (ImGui::Selectable("off", material.boxFilterCellSize == 0))
            material.boxFilterCellSize = 0;
        for (uint32_t size = 1; size <= std::max(finestSize, 1u); size *= 2) {
            char label[32];
            std::snprintf(label, sizeof label, "cells <= %u px", size);
            if (ImGui::Selectable(label, material.boxFilterCellSize == size))
                material.boxFilterCellSize = size;
        }
        ImGui::EndCombo();
    }
    if (material.boxFilterCellSize != 0) {
        static constexpr const char* kTransitions[] = {"crossfade", "hard"};
        enumCombo("transition", material.boxFilterTransition, kTransitions);
    }
}

} // namespace

void drawMaterialExtras(Material& material, std::array<float, 3>& objectColor,
                        uint32_t tamFinestSize, bool hasUvs) {
    static constexpr const char* kSurface[] = {"none", "as is", "hatched"};
    // A `field` mapping (direction fields on the surface) is coming: it goes after triplanar.
    static constexpr const char* kMapping[] = {"auto", "UV", "triplanar"};
    ImGui::ColorEdit3("object colour", objectColor.data());
    if (ImGui::IsItemHovered())
        ImGui::SetTooltip("multiplies the object's colours from the scene (shown with 'show "
                          "object colour' or 'object colour in lookup')");
    enumCombo("surface texture", material.surface, kSurface);
    ImGui::SliderFloat("ambient scale", &material.ambientScale, 0.0f, 4.0f, "%.2f");
    boxFilterSwitch(material, tamFinestSize);
    const TextureMapping before = material.mapping;
    enumCombo("mapping", material.mapping, kMapping);
    if (material.mapping == TextureMapping::Uv && !hasUvs)
        material.mapping = before; // the renderer refuses UV mapping on meshes without UVs
    if (!hasUvs)
        ImGui::TextDisabled("(no UVs: auto means triplanar)");
    ImGui::Checkbox("double-sided", &material.doubleSided);
}

} // namespace hatch::viewer
