// Camera input: the left mouse button orbits, the middle or right one pans, the wheel zooms, F1
// toggles the UI; ignored while the mouse or the keyboard is over the UI.
#pragma once

#include "viewer_controls.hpp"

namespace hatch::viewer {

/// Applies this UI frame's input (after ImGuiLayer::newFrame).
void applyInput(ViewerControls& controls);

} // namespace hatch::viewer
