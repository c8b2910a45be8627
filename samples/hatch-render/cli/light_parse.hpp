// The --light syntax:
//   dir:X,Y,Z[:INTENSITY[:R,G,B]]                       X,Y,Z: the direction the light travels
//   point:X,Y,Z[:INTENSITY[:R,G,B][:START,RANGE]]       X,Y,Z: the position
//   spot:X,Y,Z:DX,DY,DZ:INNER,OUTER[:INTENSITY[:R,G,B][:START,RANGE]]
// INTENSITY >= 0 (default 1), R,G,B in [0, 1] (default white); a point or spot light is at
// full strength up to START and fades to nothing at RANGE (default 0,10). A spot light at
// X,Y,Z shines along DX,DY,DZ, at full strength within INNER degrees of that axis, fading to
// nothing at OUTER degrees (0 <= INNER < OUTER <= 90).
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/result.hpp"

#include <string_view>

namespace hatch::render_cli {

/// The light described by `text`; directions are normalised.
Result<Light> parseLight(std::string_view text);

/// Sets a spot light's cones from half-angles in degrees (0 <= inner < outer <= 90).
Result<void> setSpotCones(float innerDegrees, float outerDegrees, Light& light);

} // namespace hatch::render_cli
