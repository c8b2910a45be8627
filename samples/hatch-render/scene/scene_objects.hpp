// buildScene: the scene's objects as meshes, textures and model matrices, built on the CPU
// (procedural meshes made, model and texture files loaded) before any device work.
#pragma once

#include "draw_pose.hpp"
#include "render_failure.hpp"
#include "render_options.hpp"

#include "hatch/assets/model.hpp"
#include "hatch/mesh.hpp"

#include <array>
#include <optional>
#include <variant>
#include <vector>

namespace hatch::render_cli {

/// One mesh to draw.
struct SceneDraw {
    MeshData mesh;
    std::optional<size_t> texture; ///< into SceneContent::textures
    std::array<float, 16> model{}; ///< column-major
    std::array<float, 4> color{};  ///< the object's colour times the part's base colour
    float tiling = 1;              ///< DrawItem::tiling for this mesh
    /// Skinned meshes: how they are posed each frame (posedJoints), and the palette of
    /// frame 0 (DrawItem::joints). Empty for rigid meshes.
    std::optional<DrawPose> pose;
    std::vector<float> joints;
    uint32_t object = 0; ///< index into RenderOptions::objects: its material
};

struct SceneContent {
    std::vector<SceneDraw> draws;
    std::vector<assets::Texture> textures;
    size_t triangles = 0;
    size_t joints = 0; ///< joint matrices over every skinned draw: a frame's palette size
    /// A sphere around every draw at rest (world space): the camera's depth range covers it.
    std::array<float, 3> center{};
    float radius = 1.0f;
};

/// An object's transform as a column-major matrix: translate * rotate (X, then Y, then Z) *
/// scale. A model's draws add the centring of its box after it (SceneDraw::model).
std::array<float, 16> objectMatrix(const Transform& transform);

/// The objects of `options` (at least one). A model or texture file that cannot be loaded,
/// more than 16M triangles, or an animation clip the model does not have (resolveClip) are
/// bad input, named by the object's origin. A model object's skinned parts play its clip
/// (SceneObject::animation, or options.modelClip) from its start time (animationTime, or
/// options.modelClipTime); without one they stand in the rest pose.
std::variant<SceneContent, RenderFailure> buildScene(const RenderOptions& options);

} // namespace hatch::render_cli
