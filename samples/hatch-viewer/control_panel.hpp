// The control panel and the frame-time overlay (Dear ImGui widgets, built between
// ImGuiLayer::newFrame and ImGuiLayer::record).
#pragma once

#include "viewer_controls.hpp"
#include "viewer_scene.hpp"

namespace hatch::viewer {

/// The control panel's width in pixels (at most 45 % of the window's).
inline constexpr float kPanelWidth = 300.0f;

/// The panel in the upper right corner, sized to its open sections: the selected object's material
/// fields, the first light and the ambient light.
void drawControlPanel(ViewerControls& controls, const ViewerScene& scene);

/// CPU, GPU and frame time in the top-left corner, with the device's name.
void drawFrameTimes(const FrameTimes& times, const std::string& device);

} // namespace hatch::viewer
