#include "scene_io.hpp"

#include "scene_json.hpp"
#include "scene_write.hpp"

#include "hatch/samples/failure.hpp"

#include <filesystem>

namespace hatch::viewer {

namespace {

/// `scene` with the controls' edits, as it is written.
render_cli::RenderOptions edited(const render_cli::RenderOptions& scene,
                                 const ViewerControls& controls, const ViewerScene& shown) {
    render_cli::RenderOptions out = scene;
    out.camera = controls.camera;
    out.lights = controls.lights;
    std::copy(std::begin(controls.ambientColor), std::end(controls.ambientColor),
              out.shading.ambientColor);
    out.shading.ambientStrength = controls.ambientStrength;
    if (out.objects.empty())
        out.objects.push_back(render_cli::SceneObject{});
    for (size_t i = 0; i < out.objects.size() && i < controls.transforms.size(); ++i)
        out.objects[i].transform = controls.transforms[i];
    for (size_t i = 0; i < out.objects.size() && i < controls.materials.size(); ++i) {
        // The object's TAM by name: the scene's own is tams[0].
        const TamId tam = controls.materials[i].tam;
        for (size_t t = 0; t < shown.tams.size(); ++t)
            if (shown.tams[t].id == tam)
                out.objects[i].tam = t == 0 ? "" : shown.tams[t].name;
    }
    return out;
}

} // namespace

Result<render_cli::RenderOptions> sceneFromFile(const render_cli::RenderOptions& run,
                                                const std::string& path) {
    render_cli::RenderOptions scene;
    scene.device = run.device;
    scene.validation = run.validation;
    scene.baseDir = run.baseDir;
    scene.tamPath = run.tamPath;
    scene.spec = run.spec;
    const uint32_t width = run.width, height = run.height;
    if (auto applied = render_cli::applySceneFile(path, scene); !applied)
        return makeError(samples::quoted(path) + ": " + applied.error().message);
    scene.width = width; // the window keeps its size
    scene.height = height;
    return scene;
}

render_cli::RenderOptions sceneOfModel(const render_cli::RenderOptions& current,
                                       const std::string& path) {
    render_cli::RenderOptions scene = current;
    render_cli::SceneObject model;
    model.mesh = render_cli::MeshKind::Model;
    model.modelPath = path;
    model.origin = "model " + samples::quoted(path);
    scene.objects = {model};
    scene.objectColor.reset();
    scene.tilingGiven = false;
    scene.modelClip.reset(); // a --animation of the run names a clip of its own model
    scene.modelClipTime.reset();
    return scene;
}

std::string sceneText(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                      const ViewerScene& shown, const std::string& folder) {
    const render_cli::RenderOptions out = edited(scene, controls, shown);
    return render_cli::sceneFileText(
        {out, controls.materials, controls.tiling, controls.background}, folder);
}

Result<void> saveScene(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                       const ViewerScene& shown, const std::string& path) {
    const render_cli::RenderOptions out = edited(scene, controls, shown);
    if (auto written = render_cli::writeSceneFile(
            {out, controls.materials, controls.tiling, controls.background}, path);
        !written)
        return makeError("save " + samples::quoted(path) + ": " + written.error().message);
    return {};
}

} // namespace hatch::viewer
