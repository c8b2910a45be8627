// The host's scene, in its own maths library (glm): a camera, two lights and one mesh that
// turns about two axes over the frames, converted to hatch's plain column-major floats.
#pragma once

#include "hatch/renderer.hpp"

#include <array>
#include <cstdint>

namespace host {

struct SceneFrame {
    hatch::Camera camera;
    std::array<hatch::Light, 2> lights;
    hatch::DrawItem item;
};

/// Frame `frame` of `frameCount` (a quarter turn over the run) at `aspect` = width / height.
SceneFrame sceneFrame(uint32_t frame, uint32_t frameCount, float aspect, hatch::MeshId mesh);

} // namespace host
