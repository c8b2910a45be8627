// The writer of the JSON scene format that scene_json.hpp reads (docs/scenes.md): a scene as
// it is drawn (the objects, each with its whole material, the TAMs, the camera, the lights,
// the ambient light and the image size), so that hatch-viewer's scene renders in hatch-render
// unchanged and back.
#pragma once

#include "render_options.hpp"

#include "hatch/material.hpp"
#include "hatch/result.hpp"

#include <span>
#include <string>

namespace hatch::render_cli {

/// What a scene file is written from: `options` gives the objects (shape, transform, colour,
/// texture, clip, TAM name), the TAMs, the camera, the lights, the ambient light, the image size
/// and the animation; `materials` and `tiling` give each object's material as it is drawn (one
/// per object, or one for the default knot when `options.objects` is empty; Material::tam is
/// ignored, SceneObject::tam names the TAM). `background` is the paper behind the objects.
struct SceneSnapshot {
    const RenderOptions& options;
    std::span<const Material> materials;
    std::span<const float> tiling;
    const float* background = nullptr; ///< RGB; null: options.shading.material's paper
};

/// The scene as the text of a scene file. Paths (models, textures, TAM files) are written
/// relative to `folder` where they lie under it, else absolute. Numbers are written with the
/// fewest digits that read back as the same float.
std::string sceneFileText(const SceneSnapshot& scene, const std::string& folder);

/// Writes sceneFileText() to `path` atomically (a temporary file renamed over the target), so
/// a failed write leaves any previous file as it was.
Result<void> writeSceneFile(const SceneSnapshot& scene, const std::string& path);

} // namespace hatch::render_cli
