// The procedural meshes, and the camera and lights of frame i of the animation.
#pragma once

#include "render_options.hpp"

#include "hatch/mesh.hpp"
#include "hatch/renderer.hpp"

#include <cstdint>
#include <vector>

namespace hatch::render_cli {

/// A procedural mesh (not MeshKind::Model) at `segments` (0: its default tessellation) and,
/// for the knot and the torus, `tubeSegments` around the tube (0: default).
MeshData makeMesh(MeshKind kind, uint32_t segments = 0, uint32_t tubeSegments = 0);

struct FrameView {
    Camera camera;
    std::vector<Light> lights;
};

/// The camera and lights of frame `frame` (0-based) of options.animation.frames: angles
/// advance by DEG * frame / frames, the zoom distance goes linearly from its first value at
/// frame 0 to its second at the last frame.
FrameView frameView(const RenderOptions& options, uint32_t frame);

} // namespace hatch::render_cli
