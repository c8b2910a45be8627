// The timeline in the control panel: play and pause, speed, a scrub slider over the clips'
// length, and the rigid animation (the selected object's spin, the light orbit, the zoom). A
// section of its own in the "hatch" window (Dear ImGui appends to a window of the same name).
#pragma once

#include "viewer_controls.hpp"

namespace hatch::viewer {

/// `clipSeconds`: the longest clip (0: none; the slider then spans 10 s for the rigid
/// animation). The section starts open when the scene has clips.
void drawTimeline(ViewerControls& controls, double clipSeconds);

} // namespace hatch::viewer
