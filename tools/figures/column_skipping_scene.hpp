// The scene of the column-skipping figure (docs/rendering.md, "Column skipping and the
// filtered mode"), shared by tools/figures/column_skipping.cpp, which renders the figure, and
// tests/column_skipping_test.cpp, which measures it. Header-only so that the test needs
// nothing built from tools/.
//
// A corrugated sheet seen from above, lit at a grazing angle: every ridge turns the lit flank
// to the light and the other one away, so the hatch lookup swings through all tones within a
// few pixels, again and again (thesis §6.5.1: "illumination varies rapidly around small
// projected area"). Per-fragment tone then changes by several TAM columns from one pixel to
// the next and skips the columns in between.
#pragma once

#include "hatch/bake/tam_spec.hpp"
#include "hatch/mesh.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"

#include <cmath>
#include <cstring>
#include <numbers>
#include <span>
#include <vector>

namespace hatch::figures {

/// 16 tones (the thesis's count), 90° cross-hatching, finest level 128, 4 levels.
inline bake::TamSpec columnSkippingTamSpec() {
    bake::TamSpec spec;
    spec.toneCount = 16;
    spec.finestSize = 128;
    spec.levelCount = 4;
    spec.candidates = spec.candidatesDark = 32;
    return spec;
}

inline constexpr float kRidgesPerUnit = 8.0f; ///< ridge frequency across x (2 units wide)
inline constexpr float kRidgeSlope = 0.7f;    ///< largest slope of a ridge flank

/// makePlane (2 × 2, facing +Y) with ridges along z: y = a sin(2π f x), a = slope / (2π f).
inline MeshData makeRidgedPlane() {
    MeshData mesh = makePlane(256, 2.0f);
    const float w = 2.0f * std::numbers::pi_v<float> * kRidgesPerUnit;
    for (Vertex& v : mesh.vertices)
        v.position[1] = kRidgeSlope / w * std::sin(w * v.position[0]);
    computeNormals(mesh);
    computeTangents(mesh);
    return mesh;
}

/// A white directional light from the −x side, 39° above the sheet.
inline std::vector<Light> columnSkippingLights() {
    Light light;
    const float length = std::sqrt(1.0f + 0.8f * 0.8f);
    light.direction[0] = 1.0f / length;
    light.direction[1] = -0.8f / length;
    light.direction[2] = 0.0f;
    light.intensity = 0.9f;
    return {light};
}

/// The default material with `mode`, TAM tiled twice across the sheet (about one finest texel
/// per pixel at 256 × 256).
inline Material columnSkippingMaterial(ToneEvaluation mode) {
    Material material;
    material.tone = mode;
    material.tiling = 2.0f;
    return material;
}

/// The camera straight above the sheet (−z up on screen), with `lights` and `materials`
/// (columnSkippingMaterial).
inline FrameParams columnSkippingFrame(std::span<const Material> materials,
                                       std::span<const Light> lights) {
    FrameParams frame;
    const std::array<float, 3> eye{0, 2.4f, 0};
    const Mat4 view = lookAt(eye, {0, 0, 0}, {0, 0, -1});
    const Mat4 projection = perspective(0.8f, 1.0f, 0.1f, 50.0f);
    std::memcpy(frame.camera.view, view.data(), sizeof frame.camera.view);
    std::memcpy(frame.camera.projection, projection.data(), sizeof frame.camera.projection);
    std::memcpy(frame.camera.position, eye.data(), sizeof frame.camera.position);
    frame.materials = materials;
    frame.lights = lights;
    return frame;
}

} // namespace hatch::figures
