// The control panel and the frame-time overlay (Dear ImGui widgets, built between
// ImGuiLayer::newFrame and ImGuiLayer::record).
#pragma once

#include "viewer_controls.hpp"
#include "viewer_scene.hpp"

namespace hatch::viewer {

/// The selected object's material fields, the first light and the ambient light.
void drawControlPanel(ViewerControls& controls, const ViewerScene& scene);

/// CPU, GPU and frame time in the top-left corner, with the device's name.
void drawFrameTimes(const FrameTimes& times, const std::string& device);

} // namespace hatch::viewer
