#include "viewer_scene.hpp"

#include "object_materials.hpp"
#include "render_session.hpp"
#include "tam_cache.hpp"
#include "viewer_error.hpp"

#include "hatch/bake/tam.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>

namespace hatch::viewer {

namespace {

using render_cli::MeshKind;
using render_cli::RenderOptions;
using render_cli::SceneObject;

const char* meshName(MeshKind kind) {
    switch (kind) {
    case MeshKind::Sphere:
        return "sphere";
    case MeshKind::Torus:
        return "torus";
    case MeshKind::Plane:
        return "plane";
    case MeshKind::Knot:
        return "knot";
    case MeshKind::Model:
        break;
    }
    return "model";
}

std::string objectName(const SceneObject& object, size_t index) {
    const std::string what = object.mesh == MeshKind::Model
                                 ? std::filesystem::path(object.modelPath).filename().string()
                                 : meshName(object.mesh);
    return std::to_string(index) + ": " + what;
}

/// The loaded TAM, or a bake of `spec` (found in the bake cache when it was baked before).
bake::Tam tamOf(const DeviceHandles& device, render_cli::TamInput& input, const bake::TamSpec& spec,
                std::string& source) {
    if (input.loaded)
        return std::move(*input.loaded);
    const auto start = std::chrono::steady_clock::now();
    std::string cached;
    bake::Tam tam = take(render_cli::bakeOrReuse(device, spec, *input.profile, cached));
    char text[64];
    std::snprintf(text, sizeof text, "baked in %.2f s",
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    source = cached.empty() ? text : "cached bake " + cached;
    return tam;
}

} // namespace

ViewerScene loadScene(const DeviceHandles& device, const RendererDesc& desc,
                      const RenderOptions& options, render_cli::TamInput tam,
                      const render_cli::SceneContent& content) {
    std::vector<bake::Tam> tams;
    std::vector<SceneTam> described;
    described.push_back({"scene", 0, options.tamPath});
    tams.push_back(tamOf(device, tam, options.spec, described.back().source));
    for (size_t i = 0; i < tam.named.size(); ++i) {
        described.push_back({options.tams[i].name, 0, options.tams[i].path});
        tams.push_back(tamOf(device, tam.named[i], options.tams[i].spec, described.back().source));
    }

    ViewerScene scene{unwrap(Renderer::create(device, desc), "hatch::Renderer::create"),
                      {},
                      {},
                      {},
                      {},
                      {},
                      {content.center, content.radius}};
    std::vector<TamId> namedIds;
    for (size_t i = 0; i < tams.size(); ++i) {
        described[i].id = unwrap(scene.renderer.createTam(bake::toTamTexture(tams[i])),
                                 "hatch::Renderer::createTam");
        if (i > 0)
            namedIds.push_back(described[i].id);
        described[i].tam = std::move(tams[i]);
    }
    scene.tams = std::move(described);
    scene.materials = take(render_cli::objectMaterials(options, scene.tams[0].id, namedIds));
    scene.items = take(render_cli::uploadScene(scene.renderer, content));

    scene.objectHasUvs.assign(scene.materials.size(), true);
    for (size_t i = 0; i < scene.items.size(); ++i) {
        std::array<float, 4> color;
        std::copy(std::begin(scene.items[i].objectColor), std::end(scene.items[i].objectColor),
                  color.begin());
        scene.itemColors.push_back(color);
        if (!content.draws[i].mesh.hasUvs && scene.items[i].material < scene.objectHasUvs.size())
            scene.objectHasUvs[scene.items[i].material] = false;
    }
    scene.tiling.assign(scene.materials.size(), 0.0f);
    for (const DrawItem& item : scene.items)
        scene.tiling[item.material] = item.tiling;
    for (size_t i = 0; i < scene.materials.size(); ++i)
        scene.objectNames.push_back(i < options.objects.size() ? objectName(options.objects[i], i)
                                                               : std::to_string(i) + ": knot");
    return scene;
}

} // namespace hatch::viewer
