// The selected object's transform (translate, rotate, scale) in the control panel: a section
// of its own in the "hatch" window (Dear ImGui appends to a window of the same name).
#pragma once

#include "viewer_controls.hpp"

namespace hatch::viewer {

/// Move, turn and scale ViewerControls::selectedObject.
void drawTransformFields(ViewerControls& controls);

} // namespace hatch::viewer
