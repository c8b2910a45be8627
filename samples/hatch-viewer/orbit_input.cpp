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
    // Middle or right drag pans: the picture follows the mouse at the origin's depth.
    for (const ImGuiMouseButton button : {ImGuiMouseButton_Middle, ImGuiMouseButton_Right})
        if (ImGui::IsMouseDragging(button, 0.0f)) {
            const float perPixel = camera.distance / std::max(io.DisplaySize.y, 1.0f);
            controls.camera.pan[0] += io.MouseDelta.x * perPixel;
            controls.camera.pan[1] -= io.MouseDelta.y * perPixel;
        }
    if (io.MouseWheel != 0.0f)
        camera.distance = std::clamp(camera.distance * std::pow(kZoomPerNotch, io.MouseWheel),
                                     render_cli::OrbitCamera::kMinDistance,
                                     render_cli::OrbitCamera::kMaxDistance);
}

} // namespace hatch::viewer
