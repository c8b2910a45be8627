#include "transform_panel.hpp"

#include <imgui.h>

#include <algorithm>

namespace hatch::viewer {

void drawTransformFields(ViewerControls& controls) {
    if (controls.transforms.empty())
        return;
    const size_t selected =
        size_t(std::clamp(controls.selectedObject, 0, int(controls.transforms.size()) - 1));
    if (ImGui::Begin("hatch") && ImGui::CollapsingHeader("move and turn the object")) {
        render_cli::Transform& transform = controls.transforms[selected];
        ImGui::DragFloat3("translate", transform.translate.data(), 0.02f, -100.0f, 100.0f, "%.2f");
        ImGui::DragFloat3("rotate", transform.rotateDegrees.data(), 0.5f, -360.0f, 360.0f,
                          "%.1f deg");
        ImGui::DragFloat3("scale", transform.scale.data(), 0.01f, 0.01f, 100.0f, "%.2f");
        for (float& scale : transform.scale)
            scale = std::max(scale, 0.01f);
        if (ImGui::Button("reset transform"))
            transform = render_cli::Transform{};
    }
    ImGui::End();
}

} // namespace hatch::viewer
