// The procedural meshes, and the camera and lights of frame i of the animation.
#pragma once

#include "render_options.hpp"

#include "hatch/mesh.hpp"
#include "hatch/renderer.hpp"

#include <array>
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

/// A sphere around the scene, which the camera's depth range covers.
struct SceneBounds {
    std::array<float, 3> center{};
    float radius = 2.0f;
};

/// Moves `camera` sideways and up by `pan` (world units along its right and up axes): the
/// view's translation, and the position the shading uses (OrbitCamera::pan).
void panCamera(Camera& camera, const std::array<float, 2>& pan);

/// The camera and lights of frame `frame` (0-based) of options.animation.frames: angles
/// advance by DEG * frame / frames, the zoom distance goes linearly from its first value at
/// frame 0 to its second at the last frame. The near and far planes hug `bounds` as seen from
/// the camera before its pan (depth reversed with options.reverseZ: 1 near, 0 far).
FrameView frameView(const RenderOptions& options, uint32_t frame, const SceneBounds& bounds = {});

} // namespace hatch::render_cli
