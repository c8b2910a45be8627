// ViewerScene: the scene on the device. The TAMs (loaded, or baked on the fly with the GPU
// baker through hatch-render's bake cache), the renderer built for the viewer's render pass,
// the uploaded meshes and textures with their draw items, and each object's material.
#pragma once

#include "render_options.hpp"
#include "scene.hpp"
#include "scene_objects.hpp"
#include "tam_source.hpp"

#include "hatch/bake/tam.hpp"
#include "hatch/renderer.hpp"

#include <array>
#include <string>
#include <vector>

namespace hatch::viewer {

struct SceneTam {
    std::string name; ///< "scene", or the scene file's name for it
    TamId id = 0;
    std::string source; ///< the file, "cached bake FILE" or "baked in 1.2 s"
    bake::Tam tam;      ///< its texels and spec on the CPU (exports, the cell view, re-bakes)
};

struct ViewerScene {
    Renderer renderer;
    std::vector<DrawItem> items;     ///< one per SceneContent::draws
    std::vector<Material> materials; ///< one per object (DrawItem::material)
    std::vector<float> tiling;       ///< per object: DrawItem::tiling of its items
    std::vector<std::string> objectNames;
    std::vector<SceneTam> tams;
    render_cli::SceneBounds bounds;
    std::vector<std::array<float, 4>> itemColors; ///< per item: its objectColor as uploaded
    std::vector<bool> objectHasUvs; ///< per object: every mesh has UVs (TextureMapping::Uv)
};

/// `desc` says the formats and the render pass. `content` must outlive the scene (skinned
/// items point at its joint palettes). Throws ViewerError.
ViewerScene loadScene(const DeviceHandles& device, const RendererDesc& desc,
                      const render_cli::RenderOptions& options, render_cli::TamInput tam,
                      const render_cli::SceneContent& content);

} // namespace hatch::viewer
