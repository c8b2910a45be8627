// The control panel's lights section: every light, added, removed and edited (type, position or
// direction, spot cones, colour, intensity, attenuation).
#pragma once

#include "viewer_controls.hpp"

namespace hatch::viewer {

/// Widgets for controls.lights, between ImGui::Begin and End of the panel.
void drawLightsSection(ViewerControls& controls);

} // namespace hatch::viewer
