#include "timeline_panel.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace hatch::viewer {

void drawTimeline(AnimationControls& animation, double clipSeconds) {
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    const float width = std::min(420.0f, viewport->Size.x * 0.5f);
    ImGui::SetNextWindowPos(ImVec2(viewport->Size.x * 0.5f - width * 0.5f, viewport->Size.y),
                            ImGuiCond_Once, ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowSize(ImVec2(width, 0.0f), ImGuiCond_Once);
    if (!ImGui::Begin("timeline", nullptr, ImGuiWindowFlags_NoSavedSettings)) {
        ImGui::End();
        return;
    }
    if (ImGui::Button(animation.playing ? "pause" : "play"))
        animation.playing = !animation.playing;
    ImGui::SameLine();
    ImGui::SetNextItemWidth(90.0f);
    ImGui::SliderFloat("speed", &animation.speed, 0.0f, 4.0f, "%.2fx");
    const double length = clipSeconds > 0 ? clipSeconds : 10.0;
    float time = float(std::fmod(animation.seconds, length));
    if (ImGui::SliderFloat("time", &time, 0.0f, float(length), "%.2f s"))
        animation.seconds = time;
    ImGui::End();
}

} // namespace hatch::viewer
