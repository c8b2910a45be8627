// ViewerControls: everything the UI edits, read by each frame: the objects' materials and
// tiling, the lights, the ambient light, the camera, the background, and what is shown.
#pragma once

#include "render_options.hpp"
#include "viewer_animation.hpp"

#include "hatch/renderer.hpp"

#include <array>
#include <string>
#include <vector>

namespace hatch::viewer {

struct ViewerControls {
    std::vector<Material> materials; ///< one per object
    std::vector<float> tiling;       ///< per object: its items' DrawItem::tiling
    /// Per object: multiplies its items' DrawItem::objectColor (as the scene made them).
    std::vector<std::array<float, 3>> objectColors;
    std::vector<Light> lights;
    float ambientColor[3] = {1, 1, 1};
    float ambientStrength = 0.0f;
    float background[3] = {1, 1, 1};
    render_cli::OrbitCamera camera; ///< with its pan (sideways and up, in world units)
    int selectedObject = 0;
    bool showUi = true;
    AnimationControls animation;                   ///< the timeline, spin, light orbit and zoom
    std::vector<render_cli::Transform> transforms; ///< per object: moved and turned in the UI
    /// Open the TAM section and its cell view on the next UI frame (then cleared).
    bool openTamCells = false;
    size_t tamCellsOf = 0; ///< with openTamCells: the TAM to show
};

/// Frame times for the overlay: the last frame's, and averages over the run.
struct FrameTimes {
    double frameMs = 0; ///< between the starts of the last two frames
    double cpuMs = 0;   ///< recording and submitting the last frame (no waits)
    double gpuMs = 0;   ///< the GPU's time for the last frame it finished (timestamps)
    bool gpuKnown = false;
};

} // namespace hatch::viewer
