#include "viewer_actions.hpp"

#include "light_parse.hpp"
#include "tam_library.hpp"
#include "value_parse.hpp"

#include "hatch/bake/spec_text.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace hatch::viewer {

namespace {

using render_cli::Choices;
using render_cli::NumberRange;
using render_cli::parseChoice;
using render_cli::parseColor;
using render_cli::parseNumber;
using render_cli::parseNumbers;

constexpr float kDegrees = 180.0f / 3.14159265358979f;
/// Per-vertex tone (Praun's blend) takes TAMs of at most this many tones (material.hpp).
constexpr uint32_t kMaxPerVertexTones = 16;

constexpr std::string_view kVerbs[] = {"add-light",     "remove-light", "light",
                                       "object",        "load-tam",     "rebake",
                                       "cancel-rebake", "export-tam",   "show-tam-cells"};
constexpr const char* kVerbList = "add-light, remove-light, light, object, load-tam, rebake, "
                                  "cancel-rebake, export-tam, show-tam-cells";

const Choices<LightType> kLightTypes = {{"directional", LightType::Directional},
                                        {"point", LightType::Point},
                                        {"spot", LightType::Spot}};
const Choices<bool> kBooleans = {{"true", true}, {"false", false}, {"on", true}, {"off", false}};
const Choices<SurfaceTexture> kSurfaces = {{"off", SurfaceTexture::Off},
                                           {"as-is", SurfaceTexture::AsIs},
                                           {"hatched", SurfaceTexture::Hatched}};
const Choices<BoxFilterTransition> kTransitions = {{"crossfade", BoxFilterTransition::Crossfade},
                                                   {"hard", BoxFilterTransition::Hard}};
// A `field` mapping (being added to the renderer) goes here, after triplanar.
const Choices<TextureMapping> kMappings = {{"auto", TextureMapping::Auto},
                                           {"uv", TextureMapping::Uv},
                                           {"triplanar", TextureMapping::Triplanar}};

/// "field: message", for the one line an action fails with.
Error named(std::string_view what, const Error& error) {
    return Error{error.code, std::string(what) + ": " + error.message, error.vkResult};
}

template <class T> Result<void> assign(std::string_view what, Result<T> parsed, T& target) {
    if (!parsed)
        return named(what, parsed.error());
    target = *parsed;
    return {};
}

Result<void> assign3(std::string_view what, std::string_view text, float (&target)[3],
                     const NumberRange& range = render_cli::kCoordinateRange) {
    auto values = parseNumbers(text, 3, range);
    if (!values)
        return named(what, values.error());
    std::copy(values->begin(), values->end(), target);
    return {};
}

Result<size_t> parseIndex(std::string_view what, std::string_view text, size_t count) {
    auto index = render_cli::parseCount(text, 0, UINT32_MAX);
    if (!index)
        return named(what, index.error());
    if (*index >= count)
        return makeError(std::string(what) + " " + std::string(text) + " does not exist (" +
                         std::to_string(count) + " in all)");
    return size_t(*index);
}

Result<void> checkLight(const ViewerControls& controls, size_t light) {
    if (light >= controls.lights.size())
        return makeError("light " + std::to_string(light) + " does not exist (" +
                         std::to_string(controls.lights.size()) + " lights)");
    return {};
}

Result<void> checkObject(const ViewerControls& controls, size_t object) {
    if (object >= controls.materials.size())
        return makeError("object " + std::to_string(object) + " does not exist (" +
                         std::to_string(controls.materials.size()) + " objects)");
    return {};
}

bool normalize(float (&v)[3]) {
    const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (!(length > 1e-6f))
        return false;
    for (float& c : v)
        c /= length;
    return true;
}

std::vector<std::string_view> words(std::string_view line) {
    std::vector<std::string_view> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t'))
            ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t')
            ++j;
        if (j > i)
            out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

Result<size_t> tamIndexOf(const ViewerScene& scene, std::string_view text) {
    for (size_t i = 0; i < scene.tams.size(); ++i)
        if (scene.tams[i].name == text)
            return i;
    return parseIndex("TAM", text, scene.tams.size());
}

Result<void> rebakeAction(ViewerState& state, std::span<const std::string_view> args) {
    size_t tam = 0;
    size_t first = 0;
    if (!args.empty() && args[0].find('=') == std::string_view::npos) {
        auto index = tamIndexOf(state.scene, args[0]);
        if (!index)
            return index.error();
        tam = *index;
        first = 1;
    }
    if (tam >= state.scene.tams.size())
        return makeError("rebake: the scene has no TAM " + std::to_string(tam));
    bake::TamSpec spec = state.scene.tams[tam].tam.spec;
    for (size_t i = first; i < args.size(); ++i) {
        const size_t eq = args[i].find('=');
        if (eq == std::string_view::npos)
            return makeError("rebake: expected KEY=VALUE, got '" + std::string(args[i]) + "'");
        if (auto set = bake::setSpecField(spec, args[i].substr(0, eq), args[i].substr(eq + 1));
            !set)
            return named("rebake", set.error());
    }
    return startRebake(state, spec, tam);
}

} // namespace

Result<void> addLight(ViewerControls& controls, LightType type) {
    if (controls.lights.size() >= kMaxLights)
        return makeError("at most " + std::to_string(kMaxLights) + " lights");
    Light light;
    light.type = type;
    // Above and in front of the scene, pointing at its centre.
    const float position[3] = {1.5f, 2.5f, 2.0f};
    std::copy(std::begin(position), std::end(position), light.position);
    for (int i = 0; i < 3; ++i)
        light.direction[i] = -position[i];
    normalize(light.direction);
    light.range = 8.0f;
    controls.lights.push_back(light);
    return {};
}

Result<void> removeLight(ViewerControls& controls, size_t light) {
    if (auto ok = checkLight(controls, light); !ok)
        return ok;
    controls.lights.erase(controls.lights.begin() + std::ptrdiff_t(light));
    return {};
}

Result<void> setLightType(ViewerControls& controls, size_t light, LightType type) {
    if (auto ok = checkLight(controls, light); !ok)
        return ok;
    Light& edited = controls.lights[light];
    const bool placed =
        edited.position[0] != 0 || edited.position[1] != 0 || edited.position[2] != 0;
    if (type != LightType::Directional && edited.type == LightType::Directional && !placed) {
        // Out where the directional light came from, so that it lights the same side.
        for (int i = 0; i < 3; ++i)
            edited.position[i] = -3.0f * edited.direction[i];
        edited.range = std::max(edited.range, 8.0f);
    }
    edited.type = type;
    return {};
}

Result<void> setLightField(ViewerControls& controls, size_t index, std::string_view field,
                           std::string_view value) {
    if (auto ok = checkLight(controls, index); !ok)
        return ok;
    Light light = controls.lights[index]; // edited on a copy: unchanged on error
    Result<void> set;
    if (field == "type") {
        set = assign(field, parseChoice(value, kLightTypes), light.type);
    } else if (field == "position") {
        set = assign3(field, value, light.position);
    } else if (field == "direction") {
        set = assign3(field, value, light.direction);
        if (set && !normalize(light.direction))
            set = makeError("direction: must not be zero");
    } else if (field == "color") {
        auto color = parseColor(value);
        if (!color)
            return named(field, color.error());
        std::copy(color->begin(), color->end(), light.color);
    } else if (field == "intensity") {
        set = assign(field, parseNumber(value, {0, 1000}), light.intensity);
    } else if (field == "start" || field == "range") {
        float& target = field == "start" ? light.attenuationStart : light.range;
        set = assign(field, parseNumber(value, {0, render_cli::kMaxCoordinate}), target);
        if (set && !(light.range > light.attenuationStart))
            set = makeError("attenuation: range must be greater than start");
    } else if (field == "inner" || field == "outer") {
        auto degrees = parseNumber(value, {0, 90});
        if (!degrees)
            return named(field, degrees.error());
        float inner = std::acos(std::clamp(light.spotInnerCos, -1.0f, 1.0f)) * kDegrees;
        float outer = std::acos(std::clamp(light.spotOuterCos, -1.0f, 1.0f)) * kDegrees;
        (field == "inner" ? inner : outer) = *degrees;
        if (auto cones = render_cli::setSpotCones(inner, outer, light); !cones)
            return named("spot cones", cones.error());
    } else {
        return makeError("light: unknown field '" + std::string(field) +
                         "' (type, position, direction, color, intensity, start, range, inner, "
                         "outer)");
    }
    if (!set)
        return set;
    controls.lights[index] = light;
    return {};
}

Result<void> setObjectField(ViewerState& state, size_t object, std::string_view field,
                            std::string_view value) {
    ViewerControls& controls = state.controls;
    if (auto ok = checkObject(controls, object); !ok)
        return ok;
    Material material = controls.materials[object];
    Result<void> set;
    if (field == "color") {
        auto color = parseColor(value);
        if (!color)
            return named(field, color.error());
        std::copy(color->begin(), color->end(), controls.objectColors[object].begin());
        return {};
    } else if (field == "surface") {
        set = assign(field, parseChoice(value, kSurfaces), material.surface);
    } else if (field == "ambient-scale") {
        set = assign(field, parseNumber(value, {0, 100}), material.ambientScale);
    } else if (field == "box-filter") {
        auto cell = render_cli::parseCount(value, 0, bake::kMaxFinestSize);
        if (!cell)
            return named(field, cell.error());
        if ((*cell & (*cell - 1)) != 0)
            return makeError("box-filter: expected 0 or a power of two");
        for (const SceneTam& tam : state.scene.tams)
            if (tam.id == material.tam && *cell > tam.tam.finestSize)
                return makeError("box-filter: at most the TAM's finest size, " +
                                 std::to_string(tam.tam.finestSize));
        material.boxFilterCellSize = *cell;
    } else if (field == "box-transition") {
        set = assign(field, parseChoice(value, kTransitions), material.boxFilterTransition);
    } else if (field == "mapping") {
        set = assign(field, parseChoice(value, kMappings), material.mapping);
        if (set && material.mapping == TextureMapping::Uv &&
            !(object < state.scene.objectHasUvs.size() && state.scene.objectHasUvs[object]))
            set = makeError("mapping: uv needs a mesh with UVs");
    } else if (field == "double-sided") {
        set = assign(field, parseChoice(value, kBooleans), material.doubleSided);
    } else if (field == "show-object-color") {
        set = assign(field, parseChoice(value, kBooleans), material.showObjectColor);
    } else if (field == "hatching") {
        set = assign(field, parseChoice(value, kBooleans), material.hatching);
    } else if (field == "tam") {
        auto tam = tamIndexOf(state.scene, value);
        if (!tam)
            return tam.error();
        return setObjectTam(state, object, *tam);
    } else {
        return makeError("object: unknown field '" + std::string(field) +
                         "' (color, surface, ambient-scale, box-filter, box-transition, mapping, "
                         "double-sided, show-object-color, hatching, tam)");
    }
    if (!set)
        return set;
    controls.materials[object] = material;
    return {};
}

Result<size_t> loadTam(ViewerState& state, const std::string& path) {
    return loadTamFile(state.scene, path);
}

Result<void> setObjectTam(ViewerState& state, size_t object, size_t tam) {
    if (auto ok = checkObject(state.controls, object); !ok)
        return ok;
    if (tam >= state.scene.tams.size())
        return makeError("TAM " + std::to_string(tam) + " does not exist (" +
                         std::to_string(state.scene.tams.size()) + " TAMs)");
    if (state.controls.materials[object].tone == ToneEvaluation::PerVertex &&
        state.scene.tams[tam].tam.toneCount > kMaxPerVertexTones)
        return makeError("per-vertex tone takes TAMs of at most 16 tones; TAM " +
                         std::to_string(tam) + " has " +
                         std::to_string(state.scene.tams[tam].tam.toneCount));
    Material& material = state.controls.materials[object];
    material.tam = state.scene.tams[tam].id;
    // The box-mip switch names a cell size of the old TAM: at most the new one's finest.
    material.boxFilterCellSize =
        std::min(material.boxFilterCellSize, state.scene.tams[tam].tam.finestSize);
    return {};
}

Result<void> startRebake(ViewerState& state, const bake::TamSpec& spec, size_t tam) {
    if (tam >= state.scene.tams.size())
        return makeError("TAM " + std::to_string(tam) + " does not exist");
    if (spec.toneCount > kMaxPerVertexTones)
        for (const Material& material : state.controls.materials)
            if (material.hatching && material.tam == state.scene.tams[tam].id &&
                material.tone == ToneEvaluation::PerVertex)
                return makeError("an object hatches with this TAM in per-vertex tone, which "
                                 "takes at most 16 tones");
    return state.rebake.requestStart(spec, tam);
}

void cancelRebake(ViewerState& state) {
    state.rebake.requestCancel();
}

Result<void> exportTam(const ViewerState& state, size_t tam, TamExport kind,
                       const std::string& path) {
    if (tam >= state.scene.tams.size())
        return makeError("TAM " + std::to_string(tam) + " does not exist");
    const SceneTam& which = state.scene.tams[tam];
    return kind == TamExport::Ktx2 ? exportTamKtx2(which, path) : exportTamSheet(which, path);
}

Result<void> runAction(ViewerState& state, std::string_view line) {
    const std::vector<std::string_view> w = words(line);
    if (w.empty())
        return makeError("empty action");
    const std::string_view verb = w[0];
    const size_t n = w.size();
    auto usage = [&](const char* form) { return makeError("usage: " + std::string(form)); };
    if (verb == "add-light") {
        if (n != 2)
            return usage("add-light directional|point|spot");
        auto type = parseChoice(w[1], kLightTypes);
        if (!type)
            return named("add-light", type.error());
        return addLight(state.controls, *type);
    }
    if (verb == "remove-light") {
        if (n != 2)
            return usage("remove-light L");
        auto light = parseIndex("light", w[1], state.controls.lights.size());
        if (!light)
            return light.error();
        return removeLight(state.controls, *light);
    }
    if (verb == "light") {
        if (n != 4)
            return usage("light L FIELD VALUE");
        auto light = parseIndex("light", w[1], state.controls.lights.size());
        if (!light)
            return light.error();
        return setLightField(state.controls, *light, w[2], w[3]);
    }
    if (verb == "object") {
        if (n != 4)
            return usage("object O FIELD VALUE");
        auto object = parseIndex("object", w[1], state.controls.materials.size());
        if (!object)
            return object.error();
        return setObjectField(state, *object, w[2], w[3]);
    }
    if (verb == "load-tam") {
        if (n != 2)
            return usage("load-tam PATH.ktx2");
        auto loaded = loadTam(state, std::string(w[1]));
        if (!loaded)
            return loaded.error();
        return {};
    }
    if (verb == "rebake")
        return rebakeAction(state, std::span(w).subspan(1));
    if (verb == "show-tam-cells") {
        if (n != 2)
            return usage("show-tam-cells T");
        auto tam = tamIndexOf(state.scene, w[1]);
        if (!tam)
            return tam.error();
        state.controls.openTamCells = true;
        state.controls.tamCellsOf = *tam;
        return {};
    }
    if (verb == "cancel-rebake") {
        cancelRebake(state);
        return {};
    }
    if (verb == "export-tam") {
        if (n != 4 || (w[2] != "ktx2" && w[2] != "sheet"))
            return usage("export-tam T ktx2|sheet PATH");
        auto tam = tamIndexOf(state.scene, w[1]);
        if (!tam)
            return tam.error();
        return exportTam(state, *tam, w[2] == "ktx2" ? TamExport::Ktx2 : TamExport::ContactSheet,
                         std::string(w[3]));
    }
    return makeError("unknown action '" + std::string(verb) + "' (" + kVerbList + ")");
}

Result<ScheduledAction> parseScheduledAction(std::string_view text) {
    ScheduledAction action;
    std::vector<std::string_view> w = words(text);
    if (!w.empty() && w[0].size() > 1 && w[0][0] == '@') {
        auto frame = render_cli::parseCount(w[0].substr(1), 0, UINT32_MAX);
        if (!frame)
            return named("@FRAME", frame.error());
        action.frame = *frame;
        text.remove_prefix(text.find(w[0]) + w[0].size());
        w.erase(w.begin());
    }
    if (w.empty())
        return makeError("empty action");
    if (std::find(std::begin(kVerbs), std::end(kVerbs), w[0]) == std::end(kVerbs))
        return makeError("unknown action '" + std::string(w[0]) + "' (" + kVerbList + ")");
    action.text = std::string(text);
    return action;
}

} // namespace hatch::viewer
