#include "scene_io.hpp"

#include "scene.hpp"
#include "scene_json.hpp"
#include "scene_write.hpp"

#include "hatch/bake/spec_text.hpp"
#include "hatch/samples/failure.hpp"

#include <algorithm>
#include <filesystem>

namespace hatch::viewer {

namespace {

/// A TAM re-baked live: its spec, not the file it was loaded from, says what is shown
/// (live_rebake.cpp's swap sets this source).
bool liveRebaked(const SceneTam& tam) {
    return tam.source.rfind("re-baked live", 0) == 0;
}

/// `scene` with the controls' edits, as it is written.
render_cli::RenderOptions edited(const render_cli::RenderOptions& scene,
                                 const ViewerControls& controls, const ViewerScene& shown,
                                 const ScenePoser* pose) {
    render_cli::RenderOptions out = scene;
    out.camera = controls.camera;
    out.lights = controls.lights;
    const AnimationControls& animation = controls.animation;
    out.animation.orbitDegreesPerSecond = animation.cameraOrbitDegreesPerSecond;
    out.animation.lightOrbitDegreesPerSecond = animation.lightOrbitDegreesPerSecond;
    out.animation.zoomPerSecond = animation.zoomPerSecond;
    out.animation.clipSpeed = animation.speed;
    out.animation.clipPlaying = animation.playing;
    if (pose) {
        // The clips at the time shown: their start time plus the timeline's (not folded into a
        // clip's length: posing wraps it).
        if (out.modelClipTime)
            *out.modelClipTime += float(animation.seconds);
        for (render_cli::SceneObject& object : out.objects)
            object.animationTime += float(animation.seconds);
        // The orbits so far as the frame applies them (viewer_app.cpp: frame 1 of 2 of
        // hatch-render's sweep by twice the angle), so the file's camera and lights draw the
        // same: the azimuth plus the angle, the lights turned by frameView itself.
        const float cameraOrbit = float(pose->cameraOrbitDegrees());
        out.camera.azimuthDegrees += 2.0f * cameraOrbit * 0.5f;
        render_cli::RenderOptions orbit = out;
        orbit.animation = render_cli::Animation{};
        orbit.animation.frames = 2;
        orbit.animation.lightOrbitDegrees = 2.0f * float(pose->lightOrbitDegrees());
        out.lights = render_cli::frameView(orbit, 1).lights;
    }
    std::copy(std::begin(controls.ambientColor), std::end(controls.ambientColor),
              out.shading.ambientColor);
    out.shading.ambientStrength = controls.ambientStrength;
    if (out.objects.empty())
        out.objects.push_back(render_cli::SceneObject{});
    for (size_t i = 0; i < out.objects.size() && i < controls.transforms.size(); ++i)
        out.objects[i].transform =
            pose ? pose->posedTransform(i, controls.transforms[i]) : controls.transforms[i];
    for (size_t i = 0; i < out.objects.size(); ++i)
        out.objects[i].spinDegreesPerSecond =
            i < animation.spinDegreesPerSecond.size() ? animation.spinDegreesPerSecond[i] : 0.0f;
    // The panel's object colour multiplies the scene's (viewer_actions' "object O color").
    for (size_t i = 0; i < out.objects.size() && i < controls.objectColors.size(); ++i) {
        std::array<float, 4> color = out.objectColor ? *out.objectColor : out.objects[i].color;
        for (size_t c = 0; c < 3; ++c)
            color[c] *= controls.objectColors[i][c];
        out.objects[i].color = color;
    }
    out.objectColor.reset();
    // The TAMs as shown: a TAM re-baked live is written with its spec now (also one the scene
    // loaded from a file); a TAM loaded at run time is added to "tams" (its file, or its spec).
    // shown.tams[0] is the scene's own, then the scene file's "tams" in order, then those loaded at
    // run time.
    std::vector<std::string> names(shown.tams.size());
    for (size_t t = 0; t < shown.tams.size(); ++t) {
        const bake::TamSpec& spec = shown.tams[t].tam.spec;
        if (t == 0) {
            if (liveRebaked(shown.tams[t]))
                out.tamPath.clear(); // its file no longer holds what is shown
            if (out.tamPath.empty() && bake::specToText(spec) != bake::specToText(out.spec))
                out.spec = spec;
            continue;
        }
        if (t <= scene.tams.size()) {
            render_cli::NamedTam& named = out.tams[t - 1];
            if (liveRebaked(shown.tams[t]))
                named.path.clear();
            if (named.path.empty() && bake::specToText(spec) != bake::specToText(named.spec))
                named.spec = spec;
            names[t] = named.name;
            continue;
        }
        std::string name = shown.tams[t].name;
        const auto taken = [&](const std::string& candidate) {
            return std::any_of(out.tams.begin(), out.tams.end(),
                               [&](const render_cli::NamedTam& n) { return n.name == candidate; });
        };
        if (name.empty() || name == "default" || taken(name))
            name = "tam" + std::to_string(t);
        const std::string& source = shown.tams[t].source;
        const bool file = std::filesystem::path(source).extension() == ".ktx2" &&
                          std::filesystem::is_regular_file(source);
        out.tams.push_back({name, file ? source : std::string(), spec, "tams." + name});
        names[t] = name;
    }
    for (size_t i = 0; i < out.objects.size() && i < controls.materials.size(); ++i) {
        // The object's TAM by name: the scene's own is tams[0].
        const TamId tam = controls.materials[i].tam;
        for (size_t t = 0; t < shown.tams.size(); ++t)
            if (shown.tams[t].id == tam)
                out.objects[i].tam = names[t];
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
    // What hatch-render's command line fills in for a scene file without them: the default
    // light (a scene without "lights" is lit as in hatch-render, not left dark) and the knot.
    if (scene.lights.empty())
        scene.lights.push_back(render_cli::defaultLight());
    if (scene.objects.empty()) {
        render_cli::SceneObject knot;
        knot.origin = "--mesh";
        scene.objects.push_back(knot);
    }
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
                      const ViewerScene& shown, const ScenePoser* pose, const std::string& folder) {
    const render_cli::RenderOptions out = edited(scene, controls, shown, pose);
    return render_cli::sceneFileText(
        {out, controls.materials, controls.tiling, controls.background}, folder);
}

Result<void> saveScene(const render_cli::RenderOptions& scene, const ViewerControls& controls,
                       const ViewerScene& shown, const ScenePoser* pose, const std::string& path) {
    const render_cli::RenderOptions out = edited(scene, controls, shown, pose);
    if (auto written = render_cli::writeSceneFile(
            {out, controls.materials, controls.tiling, controls.background}, path);
        !written)
        return makeError("save " + samples::quoted(path) + ": " + written.error().message);
    return {};
}

} // namespace hatch::viewer
