#include "timeline_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace hatch::viewer {

void drawTimeline(ViewerControls& controls, double clipSeconds) {
    AnimationControls& animation = controls.animation;
    const ImGuiTreeNodeFlags open = clipSeconds > 0 ? ImGuiTreeNodeFlags_DefaultOpen : 0;
    if (ImGui::Begin("hatch") && ImGui::CollapsingHeader("timeline and animation", open)) {
        if (ImGui::Button(animation.playing ? "pause" : "play"))
            animation.playing = !animation.playing;
        ImGui::SameLine();
        ImGui::SliderFloat("speed", &animation.speed, 0.0f, 4.0f, "%.2fx");
        const double length = clipSeconds > 0 ? clipSeconds : 10.0;
        float time = float(std::fmod(animation.seconds, length));
        if (ImGui::SliderFloat("time", &time, 0.0f, float(length), "%.2f s"))
            animation.seconds = time;
        if (!controls.materials.empty()) {
            const size_t selected =
                size_t(std::clamp(controls.selectedObject, 0, int(controls.materials.size()) - 1));
            animation.spinDegreesPerSecond.resize(controls.materials.size(), 0.0f);
            ImGui::SliderFloat("object spin", &animation.spinDegreesPerSecond[selected], -180.0f,
                               180.0f, "%.0f deg/s");
        }
        ImGui::SliderFloat("light orbit", &animation.lightOrbitDegreesPerSecond, -180.0f, 180.0f,
                           "%.0f deg/s");
        ImGui::SliderFloat("camera orbit", &animation.cameraOrbitDegreesPerSecond, -180.0f, 180.0f,
                           "%.0f deg/s");
        ImGui::SliderFloat("zoom", &animation.zoomPerSecond, -2.0f, 2.0f, "%.2f /s");
    }
    ImGui::End();
}

} // namespace hatch::viewer
