// What each frame shows: the mesh, and the camera and lights of frame i of the animation.
#pragma once

#include "render_options.hpp"

#include "hatch/mesh.hpp"
#include "hatch/renderer.hpp"

#include <cstdint>
#include <vector>

namespace hatch::render_cli {

MeshData makeMesh(MeshKind kind);

struct FrameView {
    Camera camera;
    std::vector<Light> lights;
};

/// The camera and lights of frame `frame` (0-based) of options.animation.frames: angles
/// advance by DEG * frame / frames, the zoom distance goes linearly from its first value at
/// frame 0 to its second at the last frame.
FrameView frameView(const RenderOptions& options, uint32_t frame);

} // namespace hatch::render_cli
