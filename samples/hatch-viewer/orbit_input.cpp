#include "orbit_input.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

namespace hatch::viewer {

namespace {

constexpr float kDegreesPerPixel = 0.4f;
constexpr float kZoomPerNotch = 0.9f;

} // namespace

void applyInput(ViewerControls& controls) {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(GLFW_KEY_F1, false))
        controls.showUi = !controls.showUi;
    if (io.WantCaptureMouse && controls.showUi)
        return;
    render_cli::OrbitCamera& camera = controls.camera;
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left, 0.0f)) {
        camera.azimuthDegrees -= io.MouseDelta.x * kDegreesPerPixel;
        camera.elevationDegrees =
            std::clamp(camera.elevationDegrees + io.MouseDelta.y * kDegreesPerPixel, -89.0f, 89.0f);
    }
    if (io.MouseWheel != 0.0f)
        camera.distance =
            std::clamp(camera.distance * std::pow(kZoomPerNotch, io.MouseWheel), 0.05f, 1000.0f);
}

} // namespace hatch::viewer
