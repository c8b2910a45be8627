// The --light flag.
#include "light_parse.hpp"
#include "render_flags.hpp"

namespace hatch::render_cli {

namespace {

Result<void> addLight(std::string_view value, RenderOptions& options) {
    if (options.sources.lightsFromScene) { // the command line's lights replace the scene's
        options.lights.clear();
        options.sources.lightsFromScene = false;
    }
    if (options.lights.size() >= kMaxLights)
        return makeError("at most " + std::to_string(kMaxLights) + " lights");
    auto light = parseLight(value);
    if (!light)
        return light.error();
    options.lights.push_back(*light);
    return {};
}

} // namespace

std::vector<RenderFlag> lightFlags() {
    return {
        {"light", "dir:X,Y,Z[:INTENSITY[:R,G,B]]",
         "a directional light travelling along X,Y,Z; INTENSITY >= 0 (default: 1), colour "
         "R,G,B in 0..1 (default: white). Repeatable, up to " +
             std::to_string(kMaxLights) +
             " lights in all; without --light: one from the upper left front, dir:1,-1,-1",
         addLight},
        {"light", "point:X,Y,Z[:INTENSITY[:R,G,B][:START,RANGE]]",
         "a point light at X,Y,Z, at full strength up to distance START and fading to nothing "
         "at RANGE (default: 0,10)",
         addLight},
        {"light", "spot:X,Y,Z:DX,DY,DZ:INNER,OUTER[:INTENSITY[:R,G,B][:START,RANGE]]",
         "a spot light at X,Y,Z shining along DX,DY,DZ, at full strength within INNER degrees "
         "of that axis and fading to nothing at OUTER (0 <= INNER < OUTER <= 90)",
         addLight},
    };
}

} // namespace hatch::render_cli
