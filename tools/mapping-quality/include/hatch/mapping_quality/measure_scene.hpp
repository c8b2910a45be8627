// The scene a measure looks at: a model file (or a procedural mesh) placed like hatch-render
// places it (its bounding box centred at the origin, its largest side 2), and the camera
// framed like hatch-render's default (on an orbit of radius 3 at 20° elevation, looking at the
// origin, 0.8 rad vertical field of view).
#pragma once

#include "hatch/mapping_quality/tone_render.hpp"
#include "hatch/renderer.hpp"
#include "hatch/result.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace hatch::mapping_quality {

struct MeasureScene {
    std::string name;              ///< the file name, or "builtin:NAME"
    std::vector<SceneMesh> meshes; ///< rigid, in the rest pose
    size_t triangles = 0;
    bool hasUvs = false;    ///< every part has UVs
    size_t uvTriangles = 0; ///< the triangles of the parts that have UVs
};

/// "builtin:sphere", "builtin:torus", "builtin:knot", "builtin:sample-knot" (the 65,536
/// triangles of scenes/sample.json), "builtin:plane" or a model file
/// (hatch::assets::loadModel). Skinned parts are posed in the rest pose on the CPU (linear
/// blend skinning with the rest palette) and become rigid. Errors name the file.
Result<MeasureScene> loadMeasureScene(const std::string& source);

/// The camera on the orbit of hatch-render: `distance` from the origin, `azimuthDegrees` from
/// +Z towards +X, `elevationDegrees` above the XZ plane, 0.8 rad vertical field of view, depth
/// range around the sphere of radius √3 (the -1..1 box).
struct OrbitView {
    float distance = 3.0f;
    float azimuthDegrees = 0.0f;
    float elevationDegrees = 20.0f;
};
Camera orbitCamera(const OrbitView& view, uint32_t width, uint32_t height);

} // namespace hatch::mapping_quality
