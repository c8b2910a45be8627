// The --light syntax:
//   dir:X,Y,Z[:INTENSITY[:R,G,B]]                       X,Y,Z: the direction the light travels
//   point:X,Y,Z[:INTENSITY[:R,G,B][:START,RANGE]]       X,Y,Z: the position
// INTENSITY >= 0 (default 1), R,G,B in [0, 1] (default white); a point light is at full
// strength up to START and fades to nothing at RANGE (default 0,10).
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/result.hpp"

#include <string_view>

namespace hatch::render_cli {

/// The light described by `text`; directions are normalised.
Result<Light> parseLight(std::string_view text);

} // namespace hatch::render_cli
