// The timeline: play and pause, speed, and a scrub slider over the clips' length (Dear ImGui,
// built between ImGuiLayer::newFrame and ImGuiLayer::record).
#pragma once

#include "viewer_animation.hpp"

namespace hatch::viewer {

/// A strip at the bottom of the window. `clipSeconds`: the longest clip (0: none; the slider
/// then spans 10 s for the rigid animation).
void drawTimeline(AnimationControls& animation, double clipSeconds);

} // namespace hatch::viewer
