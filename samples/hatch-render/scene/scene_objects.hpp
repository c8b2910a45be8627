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
    // What the import said of a model's part (defaults for procedural meshes).
    std::string part;         ///< the part's name
    bool doubleSided = false; ///< drawn with its object's material made double-sided
    assets::AlphaMode alpha = assets::AlphaMode::Opaque;
    float alphaCutoff = 0.5f;
    size_t vertexColors = 0; ///< the mesh's per-vertex colours (MeshData::colors)
};

/// What the import made of one model object (for --info).
struct ImportedModel {
    uint32_t object = 0; ///< index into RenderOptions::objects
    assets::UpAxis up;
    std::string upSource;
    std::optional<size_t> clip;      ///< the clip it plays, framed over its whole length
    size_t firstDraw = 0, draws = 0; ///< its parts in SceneContent::draws
};

struct SceneContent {
    std::vector<SceneDraw> draws;
    std::vector<assets::Texture> textures;
    size_t triangles = 0;
    size_t joints = 0; ///< joint matrices over every skinned draw: a frame's palette size
    /// A sphere around every draw at rest (world space): the camera's depth range covers it.
    std::array<float, 3> center{};
    float radius = 1.0f;
    std::vector<ImportedModel> models;
    /// What the imports let pass, each "ORIGIN: MODEL: WHAT" (not escaped): printed as
    /// warnings before the render.
    std::vector<std::string> warnings;
};

/// An object's transform as a column-major matrix: translate * spin (about Y) * rotate (X,
/// then Y, then Z) * scale. A model's draws add the centring of its box after it
/// (SceneDraw::model).
std::array<float, 16> objectMatrix(const Transform& transform);

/// The objects of `options` (at least one). A model or texture file that cannot be loaded,
/// more than 16M triangles, or an animation clip the model does not have (resolveClip) are
/// bad input, named by the object's origin. A model object's skinned parts play its clip
/// (SceneObject::animation, or options.modelClip) from its start time (animationTime, or
/// options.modelClipTime); without one they stand in the rest pose, and a model is framed
/// (normalised, and the depth range) by its box over the whole clip. A hatching material that
/// maps by UVs (--mapping uv) on a mesh without UVs is bad input too.
std::variant<SceneContent, RenderFailure> buildScene(const RenderOptions& options);

} // namespace hatch::render_cli
