#include "light_panel.hpp"

#include "viewer_actions.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

namespace hatch::viewer {

namespace {

constexpr const char* kTypeNames[] = {"directional", "point", "spot"};
constexpr float kDegrees = 180.0f / 3.14159265358979f;

void directionField(Light& light) {
    float direction[3] = {light.direction[0], light.direction[1], light.direction[2]};
    if (ImGui::SliderFloat3("direction", direction, -1.0f, 1.0f, "%.2f")) {
        const float length = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
                                       direction[2] * direction[2]);
        if (length > 1e-3f)
            for (int i = 0; i < 3; ++i)
                light.direction[i] = direction[i] / length;
    }
}

void spotCones(Light& light) {
    float inner = std::acos(std::clamp(light.spotInnerCos, -1.0f, 1.0f)) * kDegrees;
    float outer = std::acos(std::clamp(light.spotOuterCos, -1.0f, 1.0f)) * kDegrees;
    bool changed = ImGui::SliderFloat("inner cone", &inner, 0.0f, 89.0f, "%.1f deg");
    changed |= ImGui::SliderFloat("outer cone", &outer, 0.5f, 90.0f, "%.1f deg");
    if (!changed)
        return;
    outer = std::max(outer, inner + 0.5f); // 0 <= inner < outer <= 90
    inner = std::min(inner, outer - 0.5f);
    light.spotInnerCos = std::cos(inner / kDegrees);
    light.spotOuterCos = std::cos(std::min(outer, 90.0f) / kDegrees);
}

void attenuation(Light& light) {
    ImGui::DragFloat("full to", &light.attenuationStart, 0.05f, 0.0f, 1000.0f, "%.2f");
    ImGui::DragFloat("range", &light.range, 0.05f, 0.01f, 1000.0f, "%.2f");
    light.attenuationStart = std::max(light.attenuationStart, 0.0f);
    light.range = std::max(light.range, light.attenuationStart + 0.01f);
}

/// One light's fields; true when "remove" was pressed.
bool lightFields(ViewerControls& controls, size_t index) {
    Light& light = controls.lights[index];
    int type = std::clamp(int(light.type), 0, 2);
    if (ImGui::Combo("type", &type, kTypeNames, 3))
        (void)setLightType(controls, index, LightType(type));
    if (light.type != LightType::Directional)
        ImGui::DragFloat3("position", light.position, 0.05f, -1000.0f, 1000.0f, "%.2f");
    if (light.type != LightType::Point)
        directionField(light);
    if (light.type == LightType::Spot)
        spotCones(light);
    ImGui::SliderFloat("intensity", &light.intensity, 0.0f, 4.0f, "%.2f");
    ImGui::ColorEdit3("colour", light.color);
    if (light.type != LightType::Directional)
        attenuation(light);
    return ImGui::SmallButton("remove");
}

} // namespace

void drawLightsSection(ViewerControls& controls) {
    if (!ImGui::CollapsingHeader("lights"))
        return;
    std::optional<size_t> remove;
    for (size_t i = 0; i < controls.lights.size(); ++i) {
        ImGui::PushID(int(i));
        char label[48];
        std::snprintf(label, sizeof label, "light %zu: %s###light", i,
                      kTypeNames[std::clamp(int(controls.lights[i].type), 0, 2)]);
        if (ImGui::TreeNodeEx(label, i == 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
            if (lightFields(controls, i))
                remove = i;
            ImGui::TreePop();
        }
        ImGui::PopID();
    }
    if (remove)
        (void)removeLight(controls, *remove);
    if (controls.lights.size() < kMaxLights) {
        static constexpr const char* kAdd[] = {"+ directional", "+ point", "+ spot"};
        for (int t = 0; t < 3; ++t) {
            if (t > 0)
                ImGui::SameLine();
            if (ImGui::SmallButton(kAdd[t]))
                (void)addLight(controls, LightType(t));
        }
    } else {
        ImGui::TextDisabled("%u lights: the most a frame takes", kMaxLights);
    }
}

} // namespace hatch::viewer
