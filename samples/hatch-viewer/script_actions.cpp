// runAction: "set" through hatch-render's own flag parsers (so a value means what it means on
// the command line and in a scene file), the timeline and spin edits, and the requests.
#include "script_actions.hpp"

#include "light_parse.hpp"
#include "render_flags.hpp"
#include "scene_json_parts.hpp"
#include "value_parse.hpp"
#include "viewer_actions.hpp"
#include "viewer_presets.hpp"

#include "hatch/samples/failure.hpp"

#include <algorithm>
#include <cmath>

namespace hatch::viewer {

namespace {

using render_cli::NumberRange;
using samples::quoted;

Error wrong(const std::string& message) {
    return makeError(message);
}

Result<uint32_t> indexOf(const std::string& word, size_t count, const std::string& what) {
    auto index = render_cli::parseCount(word, 0, 1u << 20);
    if (!index)
        return wrong(what + " " + quoted(word) + ": " + index.error().message);
    if (*index >= count)
        return wrong(what + " " + quoted(word) + ": the scene has " + std::to_string(count) +
                     " (0-" + std::to_string(count == 0 ? 0 : count - 1) + ")");
    return *index;
}

Result<std::array<float, 3>> numbers3(const std::string& text, const NumberRange& range) {
    auto list = render_cli::parseNumbers(text, 3, range);
    if (!list)
        return list.error();
    return std::array<float, 3>{(*list)[0], (*list)[1], (*list)[2]};
}

/// set object N KEY VALUE: a per-object shading key of the scene format, or "tiling".
Result<void> setObject(const std::vector<std::string>& words, ViewerControls& controls) {
    if (words.size() != 5)
        return wrong("set object: expected 'set object N KEY VALUE'");
    auto index = indexOf(words[2], controls.materials.size(), "set object");
    if (!index)
        return index.error();
    const std::string& key = words[3];
    const std::string& value = words[4];
    const std::string what = "set object " + words[2] + " " + key + " " + quoted(value) + ": ";
    if (key == "translate" || key == "rotate" || key == "scale") {
        render_cli::Transform& transform = controls.transforms[*index];
        if (key == "scale") {
            const render_cli::NumberRange positive{0.0f, render_cli::kMaxCoordinate, true};
            auto uniform = render_cli::parseNumber(value, positive);
            auto xyz = uniform ? Result<std::array<float, 3>>(
                                     std::array<float, 3>{*uniform, *uniform, *uniform})
                               : numbers3(value, positive);
            if (!xyz)
                return wrong(what + "expected F or X,Y,Z, each a number > 0");
            transform.scale = *xyz;
            return {};
        }
        auto xyz = numbers3(value, render_cli::kCoordinateRange);
        if (!xyz)
            return wrong(what + xyz.error().message);
        (key == "translate" ? transform.translate : transform.rotateDegrees) = *xyz;
        return {};
    }
    if (key == "tiling") {
        auto tiling = render_cli::parseNumber(value, {0.0f, render_cli::kUnbounded, true});
        if (!tiling)
            return wrong(what + tiling.error().message);
        controls.tiling[*index] = *tiling;
        return {};
    }
    Material& material = controls.materials[*index];
    for (const render_cli::ShadingSwitch& shadingSwitch : render_cli::shadingSwitches())
        if (shadingSwitch.name == key) {
            if (value != "true" && value != "false")
                return wrong(what + "expected true or false");
            const bool on = value == "true";
            material.*shadingSwitch.field = shadingSwitch.inverted ? !on : on;
            return {};
        }
    const render_cli::RenderFlag* flag = render_cli::findFlag(key);
    const std::vector<render_cli::RenderFlag> shading = render_cli::shadingFlags();
    const bool materialKey =
        flag && key != "ambient" && key != "ambient-color" && key != "object-color" &&
        std::any_of(shading.begin(), shading.end(),
                    [&](const render_cli::RenderFlag& f) { return f.name == key; });
    if (!materialKey)
        return wrong("set object: unknown key " + quoted(key) +
                     " (a shading key of the scene format, tiling, translate, rotate or scale)");
    render_cli::RenderOptions scratch;
    scratch.shading.material = material;
    if (auto applied = flag->apply(value, scratch); !applied)
        return wrong(what + applied.error().message);
    const TamId tam = material.tam;
    material = scratch.shading.material;
    material.tam = tam;
    return {};
}

/// set light N KEY VALUE: direction, position, color, intensity, start, range.
Result<void> setLight(const std::vector<std::string>& words, ViewerControls& controls) {
    if (words.size() != 5)
        return wrong("set light: expected 'set light N KEY VALUE'");
    auto index = indexOf(words[2], controls.lights.size(), "set light");
    if (!index)
        return index.error();
    const std::string& key = words[3];
    const std::string& value = words[4];
    const std::string what = "set light " + words[2] + " " + key + " " + quoted(value) + ": ";
    Light light = controls.lights[*index];
    if (key == "direction" || key == "position") {
        auto xyz = numbers3(value, render_cli::kCoordinateRange);
        if (!xyz)
            return wrong(what + xyz.error().message);
        if (key == "position") {
            std::copy(xyz->begin(), xyz->end(), light.position);
        } else {
            const double length =
                std::hypot(double((*xyz)[0]), double((*xyz)[1]), double((*xyz)[2]));
            if (!(length > 1e-6))
                return wrong(what + "must not be zero");
            for (size_t i = 0; i < 3; ++i)
                light.direction[i] = float(double((*xyz)[i]) / length);
        }
    } else if (key == "color") {
        auto rgb = render_cli::parseColor(value);
        if (!rgb)
            return wrong(what + rgb.error().message);
        std::copy(rgb->begin(), rgb->end(), light.color);
    } else if (key == "intensity" || key == "start" || key == "range") {
        auto number = render_cli::parseNumber(value, {0.0f, render_cli::kMaxCoordinate});
        if (!number)
            return wrong(what + number.error().message);
        (key == "intensity" ? light.intensity
         : key == "start"   ? light.attenuationStart
                            : light.range) = *number;
        if (!(light.range > light.attenuationStart))
            return wrong(what + "range must be greater than start");
    } else {
        return wrong("set light: unknown key " + quoted(key) +
                     " (direction, position, color, intensity, start, range)");
    }
    controls.lights[*index] = light;
    return {};
}

/// set camera KEY VALUE: distance, azimuth, elevation, fov, through hatch-render's flags.
Result<void> setCamera(const std::vector<std::string>& words, ViewerControls& controls) {
    if (words.size() != 4)
        return wrong("set camera: expected 'set camera KEY VALUE'");
    const std::string& key = words[2];
    if (key == "pan") {
        auto xy = render_cli::parseNumbers(words[3], 2, render_cli::kCoordinateRange);
        if (!xy)
            return wrong("set camera pan " + quoted(words[3]) + ": " + xy.error().message);
        controls.camera.pan[0] = (*xy)[0];
        controls.camera.pan[1] = (*xy)[1];
        return {};
    }
    if (key != "distance" && key != "azimuth" && key != "elevation" && key != "fov")
        return wrong("set camera: unknown key " + quoted(key) +
                     " (distance, azimuth, elevation, fov, pan)");
    render_cli::RenderOptions scratch;
    scratch.camera = controls.camera;
    if (auto applied = render_cli::findFlag("camera-" + key)->apply(words[3], scratch); !applied)
        return wrong("set camera " + key + " " + quoted(words[3]) + ": " + applied.error().message);
    controls.camera = scratch.camera;
    return {};
}

Result<void> setScene(const std::vector<std::string>& words, ViewerControls& controls) {
    const std::string& key = words[1];
    if (words.size() != 3)
        return wrong("set " + key + ": expected 'set " + key + " VALUE'");
    const std::string what = "set " + key + " " + quoted(words[2]) + ": ";
    if (key == "ambient") {
        auto strength = render_cli::parseNumber(words[2], {0.0f, render_cli::kUnbounded});
        if (!strength)
            return wrong(what + strength.error().message);
        controls.ambientStrength = *strength;
        return {};
    }
    auto rgb = render_cli::parseColor(words[2]);
    if (!rgb)
        return wrong(what + rgb.error().message);
    std::copy(rgb->begin(), rgb->end(),
              key == "ambient-color" ? controls.ambientColor : controls.background);
    return {};
}

Result<void> set(const std::vector<std::string>& words, ViewerControls& controls) {
    if (words.size() < 2)
        return wrong("set: expected what to set (object, light, camera, ambient, ambient-color, "
                     "background)");
    const std::string& what = words[1];
    if (what == "object")
        return setObject(words, controls);
    if (what == "light")
        return setLight(words, controls);
    if (what == "camera")
        return setCamera(words, controls);
    if (what == "ambient" || what == "ambient-color" || what == "background")
        return setScene(words, controls);
    return wrong("set: unknown " + quoted(what) +
                 " (object, light, camera, ambient, ambient-color, background)");
}

/// clip play | clip pause | clip speed F | clip time SECONDS
Result<void> clip(const std::vector<std::string>& words, AnimationControls& animation) {
    if (words.size() == 2 && (words[1] == "play" || words[1] == "pause")) {
        animation.playing = words[1] == "play";
        return {};
    }
    if (words.size() == 3 && (words[1] == "speed" || words[1] == "time")) {
        auto number = render_cli::parseNumber(words[2], {0.0f, 1e6f});
        if (!number)
            return wrong("clip " + words[1] + " " + quoted(words[2]) + ": " +
                         number.error().message);
        if (words[1] == "speed")
            animation.speed = *number;
        else
            animation.seconds = *number;
        return {};
    }
    return wrong("clip: expected 'clip play', 'clip pause', 'clip speed F' or 'clip time SECONDS'");
}

/// spin object N DEG | orbit light DEG | orbit camera DEG | zoom camera UNITS (each per second)
Result<void> motion(const std::vector<std::string>& words, ViewerControls& controls) {
    const std::string& action = words[0];
    const bool spin = action == "spin";
    const bool known = spin ? words.size() == 4 && words[1] == "object"
                            : words.size() == 3 && (words[1] == "camera" ||
                                                    (action == "orbit" && words[1] == "light"));
    if (!known)
        return wrong(action + ": expected " +
                     (spin                ? "'spin object N DEGREES_PER_SECOND'"
                      : action == "orbit" ? "'orbit light DEGREES_PER_SECOND' or 'orbit camera "
                                            "DEGREES_PER_SECOND'"
                                          : "'zoom camera UNITS_PER_SECOND'"));
    const std::string& value = words.back();
    auto number = render_cli::parseNumber(value, {-1e6f, 1e6f});
    if (!number)
        return wrong(action + " " + quoted(value) + ": " + number.error().message);
    AnimationControls& animation = controls.animation;
    if (spin) {
        auto index = indexOf(words[2], controls.materials.size(), "spin object");
        if (!index)
            return index.error();
        animation.spinDegreesPerSecond.resize(controls.materials.size(), 0.0f);
        animation.spinDegreesPerSecond[*index] = *number;
    } else if (action == "orbit") {
        (words[1] == "light" ? animation.lightOrbitDegreesPerSecond
                             : animation.cameraOrbitDegreesPerSecond) = *number;
    } else {
        animation.zoomPerSecond = *number;
    }
    return {};
}

Result<std::optional<ViewerRequest>> request(const std::vector<std::string>& words) {
    const std::string& action = words[0];
    if (action == "load") {
        if (words.size() != 3 ||
            (words[1] != "scene" && words[1] != "model" && words[1] != "preset"))
            return wrong(
                "load: expected 'load scene FILE', 'load model FILE' or 'load preset NAME'");
        if (words[1] == "preset" && !findPreset(words[2]))
            return wrong("load preset: no preset " + quoted(words[2]) + " (" + presetNames() + ")");
        const RequestKind kind = words[1] == "scene"   ? RequestKind::OpenScene
                                 : words[1] == "model" ? RequestKind::OpenModel
                                                       : RequestKind::LoadPreset;
        return std::optional<ViewerRequest>(ViewerRequest{kind, words[2], {}});
    }
    if (action == "save") {
        if (words.size() != 3 || words[1] != "scene")
            return wrong("save: expected 'save scene FILE.json'");
        return std::optional<ViewerRequest>(ViewerRequest{RequestKind::SaveScene, words[2], {}});
    }
    if (action == "screenshot") {
        if (words.size() > 2)
            return wrong("screenshot: expected 'screenshot [FILE.png]'");
        return std::optional<ViewerRequest>(
            ViewerRequest{RequestKind::Screenshot, words.size() == 2 ? words[1] : "", {}});
    }
    if (action == "record") {
        if (words.size() == 3 && words[1] == "start")
            return std::optional<ViewerRequest>(
                ViewerRequest{RequestKind::RecordStart, words[2], {}});
        if (words.size() == 2 && words[1] == "stop")
            return std::optional<ViewerRequest>(ViewerRequest{RequestKind::RecordStop, {}, {}});
        return wrong("record: expected 'record start FOLDER' or 'record stop'");
    }
    if (words.size() != 1)
        return wrong(action + ": takes no arguments");
    return std::optional<ViewerRequest>(ViewerRequest{RequestKind::Discard, {}, {}});
}

} // namespace

Result<std::optional<ViewerRequest>> runAction(const std::vector<std::string>& words,
                                               ViewerControls& controls) {
    if (words.empty())
        return wrong("expected an action");
    const std::string& action = words[0];
    ViewerControls edited = controls; // unchanged on error
    Result<void> applied;
    if (action == "set")
        applied = set(words, edited);
    else if (action == "clip")
        applied = clip(words, edited.animation);
    else if (action == "spin" || action == "orbit" || action == "zoom")
        applied = motion(words, edited);
    else if (action == "load" || action == "save" || action == "screenshot" ||
             action == "discard" || action == "record")
        return request(words);
    else {
        // The control panel's actions (viewer_actions.hpp: lights, materials, TAMs, re-bakes),
        // checked when they run against the scene shown then.
        std::string text;
        for (const std::string& word : words)
            text.append(text.empty() ? "" : " ").append(word);
        if (parseScheduledAction(text))
            return std::optional<ViewerRequest>(ViewerRequest{RequestKind::ViewerAction, text, {}});
        return wrong("unknown action " + quoted(action) +
                     " (set, load, save, screenshot, record, discard, clip, spin, orbit, zoom, or "
                     "a viewer action: add-light, remove-light, light, object, load-tam, rebake, "
                     "cancel-rebake, export-tam, show-tam-cells)");
    }
    if (!applied)
        return applied.error();
    controls = std::move(edited);
    return std::optional<ViewerRequest>();
}

ViewerControls scratchControls() {
    ViewerControls controls;
    controls.materials.assign(render_cli::kMaxSceneObjects, Material{});
    controls.tiling.assign(render_cli::kMaxSceneObjects, 1.0f);
    controls.transforms.assign(render_cli::kMaxSceneObjects, render_cli::Transform{});
    controls.lights.assign(kMaxLights, Light{});
    return controls;
}

} // namespace hatch::viewer
