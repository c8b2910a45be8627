#include "control_panel.hpp"

#include "light_panel.hpp"
#include "material_panel.hpp"
#include "viewer_session.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace hatch::viewer {

namespace {

/// A combo over an enum whose values are 0 … N-1 in the order of `names`.
template <class Enum, size_t N>
bool enumCombo(const char* label, Enum& value, const char* const (&names)[N]) {
    int index = int(value);
    const bool changed = ImGui::Combo(label, &index, names, int(N));
    if (changed)
        value = Enum(index);
    return changed;
}

/// Praun's per-vertex tone blends at most this many tones (draw() refuses more).
constexpr uint32_t kMaxPerVertexTones = 16;

/// The tone count of the TAM `id` (0 when the scene has no such TAM).
uint32_t toneCountOf(const ViewerScene& scene, TamId id) {
    for (const SceneTam& tam : scene.tams)
        if (tam.id == id)
            return tam.tam.toneCount;
    return 0;
}

void materialFields(Material& material, float& tiling, const ViewerScene& scene) {
    static constexpr const char* kLookup[] = {"diffuse", "specular", "diffuse + specular"};
    static constexpr const char* kCombine[] = {"max", "sum"};
    static constexpr const char* kTone[] = {"per vertex (Praun)", "per fragment", "filtered",
                                            "interpolated lookup"};
    ImGui::Checkbox("hatching", &material.hatching);
    const ToneEvaluation toneBefore = material.tone;
    const TamId tamBefore = material.tam;
    if (scene.tams.size() > 1) {
        int current = 0;
        for (size_t i = 0; i < scene.tams.size(); ++i)
            if (scene.tams[i].id == material.tam)
                current = int(i);
        if (ImGui::BeginCombo("TAM", scene.tams[size_t(current)].name.c_str())) {
            for (size_t i = 0; i < scene.tams.size(); ++i)
                if (ImGui::Selectable(scene.tams[i].name.c_str(), int(i) == current))
                    material.tam = scene.tams[i].id;
            ImGui::EndCombo();
        }
    }
    enumCombo("lookup", material.lookup, kLookup);
    if (material.lookup == LookupSource::Specular)
        material.specularStrength = std::max(material.specularStrength, 0.01f);
    enumCombo("combine", material.combine, kCombine);
    enumCombo("tone", material.tone, kTone);
    // A choice the renderer would refuse (per-vertex tone on a TAM of more than 16 tones) is
    // not taken: the draw would fail and end the viewer.
    if (material.tone == ToneEvaluation::PerVertex &&
        toneCountOf(scene, material.tam) > kMaxPerVertexTones &&
        (material.tone != toneBefore || material.tam != tamBefore)) {
        material.tone = toneBefore;
        material.tam = tamBefore;
    }
    if (toneCountOf(scene, material.tam) > kMaxPerVertexTones)
        ImGui::TextDisabled("per vertex: TAMs of at most %u tones", kMaxPerVertexTones);
    ImGui::ColorEdit3("ink", material.hatchForeground);
    ImGui::ColorEdit3("paper", material.hatchBackground);
    ImGui::SliderFloat("tiling", &tiling, 0.125f, 32.0f, "%.2f", ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("outline", &material.outlineWidth, 0.0f, 8.0f, "%.1f px");
    ImGui::ColorEdit3("outline colour", material.outlineColor);
    ImGui::Checkbox("show object colour", &material.showObjectColor);
    ImGui::Checkbox("show light colours", &material.showLightColors);
    ImGui::Checkbox("object colour in lookup", &material.objectColorInLookup);
    ImGui::SliderFloat("spec index", &material.specularIndex, 1.0f, 256.0f, "%.0f",
                       ImGuiSliderFlags_Logarithmic);
    ImGui::SliderFloat("LOD bias", &material.lodBias, -2.0f, 2.0f, "%.2f");
}

/// The finest size of the TAM the object's material hatches with.
uint32_t finestSizeOf(const ViewerScene& scene, TamId id) {
    for (const SceneTam& tam : scene.tams)
        if (tam.id == id)
            return tam.tam.finestSize;
    return scene.tams.empty() ? 0 : scene.tams.front().tam.finestSize;
}

} // namespace

void drawControlPanel(ViewerControls& controls, const ViewerScene& scene) {
    // The UI's GPU cost is the area it covers (on a CPU device each of its pixels is shaded on
    // the CPU): a fixed-width panel in the upper right corner, as tall as its open sections
    // (all closed at the start), never taller than the window below the menu bar.
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    const float width = std::min(kPanelWidth, viewport->Size.x * 0.45f);
    const float top = menuBarHeight(); // below the menu bar (viewer_session.cpp)
    ImGui::SetNextWindowPos(ImVec2(viewport->Size.x, top), ImGuiCond_Always, ImVec2(1.0f, 0.0f));
    ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.0f),
                                        ImVec2(width, std::max(viewport->Size.y - top, 1.0f)));
    if (!ImGui::Begin("hatch", nullptr,
                      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove)) {
        ImGui::End();
        return;
    }
    ImGui::TextWrapped("F1 hides the UI; drag to orbit, scroll to zoom");
    if (ImGui::CollapsingHeader("object")) {
        int& selected = controls.selectedObject;
        selected = std::clamp(selected, 0, int(controls.materials.size()) - 1);
        if (ImGui::BeginCombo("object", scene.objectNames[size_t(selected)].c_str())) {
            for (size_t i = 0; i < scene.objectNames.size(); ++i)
                if (ImGui::Selectable(scene.objectNames[i].c_str(), int(i) == selected))
                    selected = int(i);
            ImGui::EndCombo();
        }
        materialFields(controls.materials[size_t(selected)], controls.tiling[size_t(selected)],
                       scene);
        drawMaterialExtras(controls.materials[size_t(selected)],
                           controls.objectColors[size_t(selected)],
                           finestSizeOf(scene, controls.materials[size_t(selected)].tam),
                           scene.objectHasUvs[size_t(selected)]);
    }
    drawLightsSection(controls);
    if (ImGui::CollapsingHeader("ambient and background")) {
        ImGui::SliderFloat("ambient", &controls.ambientStrength, 0.0f, 1.0f, "%.2f");
        ImGui::ColorEdit3("ambient colour", controls.ambientColor);
        ImGui::ColorEdit3("background", controls.background);
    }
    ImGui::End();
}

void drawFrameTimes(const FrameTimes& times, const std::string& device) {
    ImGui::SetNextWindowPos(ImVec2(4.0f, 4.0f + menuBarHeight()), ImGuiCond_Always);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoInputs |
                                   ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("frame times", nullptr, flags)) {
        ImGui::Text("%.1f fps  %.2f ms", times.frameMs > 0 ? 1000.0 / times.frameMs : 0.0,
                    times.frameMs);
        ImGui::Text("CPU %.2f ms", times.cpuMs);
        if (times.gpuKnown)
            ImGui::Text("GPU %.2f ms", times.gpuMs);
        else
            ImGui::TextUnformatted("GPU n/a");
        ImGui::TextUnformatted(device.c_str());
    }
    ImGui::End();
}

} // namespace hatch::viewer
