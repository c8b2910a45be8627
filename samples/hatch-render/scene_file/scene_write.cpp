// sceneFileText: each section of the scene format from the options and materials it was drawn
// with, in the keys scene_json.cpp reads.
#include "scene_write.hpp"

#include "render_flags.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/spec_text.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

using Json = nlohmann::ordered_json;

/// The shortest decimal that reads back as `value` (as a float).
Json number(float value) {
    char text[32];
    for (int digits = 6; digits <= 9; ++digits) {
        std::snprintf(text, sizeof text, "%.*g", digits, double(value));
        if (std::strtof(text, nullptr) == value)
            break;
    }
    return std::strtod(text, nullptr);
}

template <size_t N> Json numbers(const float (&values)[N]) {
    Json array = Json::array();
    for (float value : values)
        array.push_back(number(value));
    return array;
}

template <size_t N> Json numbers(const std::array<float, N>& values) {
    Json array = Json::array();
    for (float value : values)
        array.push_back(number(value));
    return array;
}

/// `file` relative to `folder` where it lies under it, else absolute.
std::string pathFrom(const fs::path& folder, const std::string& file) {
    std::error_code ec;
    const fs::path absolute = fs::absolute(file, ec).lexically_normal();
    if (ec)
        return file;
    const fs::path base =
        fs::absolute(folder.empty() ? fs::path(".") : folder, ec).lexically_normal();
    if (ec)
        return absolute.string();
    const fs::path relative = absolute.lexically_relative(base);
    if (relative.empty() || *relative.begin() == "..")
        return absolute.string();
    return relative.string();
}

template <class T>
const char* nameOf(T value, std::initializer_list<std::pair<T, const char*>> names) {
    for (const auto& [candidate, name] : names)
        if (candidate == value)
            return name;
    return names.begin()->second;
}

/// Every key of an object's "shading": the whole material, so the object draws the same
/// whatever the scene's shading is.
Json materialKeys(const Material& material) {
    Json shading = Json::object();
    for (const ShadingSwitch& shadingSwitch : shadingSwitches()) {
        const bool field = material.*shadingSwitch.field;
        shading[shadingSwitch.name] = shadingSwitch.inverted ? !field : field;
    }
    shading["ambient-scale"] = number(material.ambientScale);
    shading["diffuse"] = number(material.diffuseStrength);
    shading["specular"] = number(material.specularStrength);
    shading["spec-index"] = number(material.specularIndex);
    shading["lookup"] = nameOf(material.lookup, {{LookupSource::Diffuse, "diffuse"},
                                                 {LookupSource::Specular, "specular"},
                                                 {LookupSource::DiffuseAndSpecular, "both"}});
    shading["combine"] =
        nameOf(material.combine, {{LightCombine::Max, "max"}, {LightCombine::Sum, "sum"}});
    shading["tone"] = nameOf(material.tone, {{ToneEvaluation::PerFragment, "fragment"},
                                             {ToneEvaluation::PerVertex, "vertex"},
                                             {ToneEvaluation::Filtered, "filtered"},
                                             {ToneEvaluation::InterpolatedLookup, "interpolated"}});
    shading["ink"] = numbers(material.hatchForeground);
    shading["paper"] = numbers(material.hatchBackground);
    shading["lod-bias"] = number(material.lodBias);
    shading["box-cell"] = material.boxFilterCellSize;
    shading["box-switch"] =
        nameOf(material.boxFilterTransition, {{BoxFilterTransition::Crossfade, "crossfade"},
                                              {BoxFilterTransition::Hard, "hard"}});
    shading["surface"] = nameOf(material.surface, {{SurfaceTexture::AsIs, "as-is"},
                                                   {SurfaceTexture::Off, "off"},
                                                   {SurfaceTexture::Hatched, "hatched"}});
    shading["mapping"] = nameOf(material.mapping, {{TextureMapping::Auto, "auto"},
                                                   {TextureMapping::Uv, "uv"},
                                                   {TextureMapping::Triplanar, "triplanar"},
                                                   {TextureMapping::Field, "field"}});
    shading["tiling-unit"] = nameOf(
        material.tilingUnit, {{TilingUnit::ObjectSize, "size"}, {TilingUnit::ObjectUnit, "unit"}});
    shading["outline-width"] = number(material.outlineWidth);
    shading["outline-color"] = numbers(material.outlineColor);
    return shading;
}

const char* meshName(MeshKind mesh) {
    return nameOf(mesh, {{MeshKind::Knot, "knot"},
                         {MeshKind::Sphere, "sphere"},
                         {MeshKind::Torus, "torus"},
                         {MeshKind::Plane, "plane"}});
}

Json clipOf(const ClipChoice& choice) {
    if (const auto* index = std::get_if<uint32_t>(&choice.clip))
        return *index;
    return std::get<std::string>(choice.clip);
}

Json objectOf(const SceneObject& object, const RenderOptions& options, const Material& material,
              float tiling, const fs::path& folder) {
    Json json = Json::object();
    if (object.mesh == MeshKind::Model) {
        json["model"] = pathFrom(folder, object.modelPath);
        if (!object.normalize)
            json["normalize"] = false;
    } else {
        json["mesh"] = meshName(object.mesh);
        if (object.segments != 0)
            json["segments"] = object.segments;
        if (object.tubeSegments != 0)
            json["tube-segments"] = object.tubeSegments;
    }
    json["transform"] = {{"translate", numbers(object.transform.translate)},
                         {"rotate", numbers(object.transform.rotateDegrees)},
                         {"scale", numbers(object.transform.scale)}};
    if (object.transform.spinDegrees != 0)
        json["transform"]["spin"] = number(object.transform.spinDegrees);
    if (object.spinDegreesPerSecond != 0)
        json["spin-speed"] = number(object.spinDegreesPerSecond);
    json["color"] = numbers(options.objectColor ? *options.objectColor : object.color);
    if (object.texture == ObjectTexture::Off)
        json["texture"] = "off";
    else if (object.texture == ObjectTexture::File)
        json["texture-file"] = pathFrom(folder, object.texturePath);
    json["tiling"] = number(tiling);
    if (object.mesh == MeshKind::Model) {
        const std::optional<ClipChoice>& clip =
            options.modelClip ? options.modelClip : object.animation;
        if (clip) {
            json["animation"] = clipOf(*clip);
            const float time = options.modelClipTime.value_or(object.animationTime);
            if (time > 0)
                json["animation-time"] = number(time);
        }
    }
    if (!object.tam.empty())
        json["tam"] = object.tam;
    json["shading"] = materialKeys(material);
    return json;
}

Json lightOf(const Light& light) {
    Json json = Json::object();
    json["type"] = nameOf(light.type, {{LightType::Directional, "directional"},
                                       {LightType::Point, "point"},
                                       {LightType::Spot, "spot"}});
    if (light.type != LightType::Point)
        json["direction"] = numbers(light.direction);
    if (light.type != LightType::Directional)
        json["position"] = numbers(light.position);
    json["color"] = numbers(light.color);
    json["intensity"] = number(light.intensity);
    if (light.type != LightType::Directional) {
        json["start"] = number(light.attenuationStart);
        json["range"] = number(light.range);
    }
    if (light.type == LightType::Spot) {
        const double toDegrees = 180.0 / 3.14159265358979;
        json["inner"] = number(float(std::acos(double(light.spotInnerCos)) * toDegrees));
        json["outer"] = number(float(std::acos(double(light.spotOuterCos)) * toDegrees));
    }
    return json;
}

/// A spec field's text as the JSON value the reader takes for it.
Json specValue(const bake::SpecField& field, const std::string& text) {
    if (field.valueHint == "N")
        return std::strtoull(text.c_str(), nullptr, 10);
    if (field.valueHint == "F")
        return std::strtod(text.c_str(), nullptr);
    if (field.valueHint.find(",...") != std::string::npos) {
        Json array = Json::array();
        size_t start = 0;
        while (start <= text.size() && !text.empty()) {
            const size_t comma = text.find(',', start);
            array.push_back(std::strtod(text.substr(start, comma - start).c_str(), nullptr));
            if (comma == std::string::npos)
                break;
            start = comma + 1;
        }
        return array;
    }
    return text;
}

/// A TAM: its file, or the spec fields that differ from the default spec.
Json tamOf(const std::string& tamPath, const bake::TamSpec& spec, const fs::path& folder) {
    if (!tamPath.empty())
        return pathFrom(folder, tamPath);
    Json json = Json::object();
    const bake::TamSpec defaults = defaultRenderSpec();
    for (const bake::SpecField& field : bake::specFields()) {
        const std::string text = bake::getSpecField(spec, field.key);
        if (text == bake::getSpecField(defaults, field.key))
            continue;
        json[field.key] = field.valueHint == "PATH" && !text.empty() ? Json(pathFrom(folder, text))
                                                                     : specValue(field, text);
    }
    return json;
}

Json animationOf(const Animation& animation) {
    Json json = Json::object();
    if (animation.numbered)
        json["frames"] = animation.frames;
    if (animation.orbitDegrees != 0)
        json["orbit"] = number(animation.orbitDegrees);
    if (animation.lightOrbitDegrees != 0)
        json["light-orbit"] = number(animation.lightOrbitDegrees);
    if (animation.zoom)
        json["zoom"] = numbers(*animation.zoom);
    if (animation.framesPerSecond != Animation{}.framesPerSecond)
        json["fps"] = animation.framesPerSecond;
    if (animation.orbitDegreesPerSecond != 0)
        json["orbit-speed"] = number(animation.orbitDegreesPerSecond);
    if (animation.lightOrbitDegreesPerSecond != 0)
        json["light-orbit-speed"] = number(animation.lightOrbitDegreesPerSecond);
    if (animation.zoomPerSecond != 0)
        json["zoom-speed"] = number(animation.zoomPerSecond);
    if (animation.clipSpeed != Animation{}.clipSpeed)
        json["clip-speed"] = number(animation.clipSpeed);
    if (!animation.clipPlaying)
        json["clip-playing"] = false;
    return json;
}

/// `text` (JSON as dump(2) writes it) with every array of numbers on one line: "[1.0, 0.5, 0.0]".
std::string withFlatNumberArrays(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    bool inString = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            out += c;
            if (c == '\\' && i + 1 < text.size())
                out += text[++i];
            else if (c == '"')
                inString = false;
            continue;
        }
        if (c == '"') {
            inString = true;
            out += c;
            continue;
        }
        if (c == '[') {
            const size_t end = text.find(']', i);
            const std::string inner = text.substr(i + 1, end - i - 1);
            if (end != std::string::npos &&
                inner.find_first_not_of("0123456789.-+eE, \n") == std::string::npos) {
                out += '[';
                bool first = true;
                size_t start = 0;
                while (start < inner.size()) {
                    const size_t comma = std::min(inner.find(',', start), inner.size());
                    const size_t from = inner.find_first_not_of(" \n", start);
                    if (from < comma) {
                        const size_t to = inner.find_last_not_of(" \n", comma - 1);
                        out.append(first ? "" : ", ").append(inner, from, to - from + 1);
                        first = false;
                    }
                    start = comma + 1;
                }
                out += ']';
                i = end;
                continue;
            }
        }
        out += c;
    }
    return out;
}

} // namespace

std::string sceneFileText(const SceneSnapshot& scene, const std::string& folder) {
    const RenderOptions& options = scene.options;
    const fs::path base(folder);
    Json json = Json::object();
    json["width"] = options.width;
    json["height"] = options.height;
    if (options.samples == 4) // the one count above 1 that "msaa" takes
        json["msaa"] = options.samples;

    const std::vector<SceneObject> knot(options.objects.empty() ? 1 : 0, SceneObject{});
    const std::vector<SceneObject>& objects = options.objects.empty() ? knot : options.objects;
    Json list = Json::array();
    for (size_t i = 0; i < objects.size(); ++i) {
        const Material& material =
            i < scene.materials.size() ? scene.materials[i] : options.shading.material;
        const float tiling =
            i < scene.tiling.size() ? scene.tiling[i] : objects[i].tiling.value_or(material.tiling);
        list.push_back(objectOf(objects[i], options, material, tiling, base));
    }
    json["objects"] = std::move(list);

    Json lights = Json::array();
    const std::vector<Light> fallback = {defaultLight()};
    for (const Light& light : options.lights.empty() ? fallback : options.lights)
        lights.push_back(lightOf(light));
    json["lights"] = std::move(lights);

    const OrbitCamera& camera = options.camera;
    json["camera"] = {{"distance", number(camera.distance)},
                      {"azimuth", number(camera.azimuthDegrees)},
                      {"elevation", number(camera.elevationDegrees)},
                      {"fov", number(camera.fovDegrees)}};
    if (camera.pan[0] != 0 || camera.pan[1] != 0)
        json["camera"]["pan"] = numbers(camera.pan);
    const float* paper =
        scene.background ? scene.background : options.shading.material.hatchBackground;
    json["shading"] = {
        {"ambient", number(options.shading.ambientStrength)},
        {"ambient-color", numbers(options.shading.ambientColor)},
        {"paper", Json::array({number(paper[0]), number(paper[1]), number(paper[2])})}};
    json["tam"] = tamOf(options.tamPath, options.spec, base);
    if (!options.tams.empty()) {
        Json tams = Json::object();
        for (const NamedTam& tam : options.tams)
            tams[tam.name] = tamOf(tam.path, tam.spec, base);
        json["tams"] = std::move(tams);
    }
    if (Json animation = animationOf(options.animation); !animation.empty())
        json["animation"] = std::move(animation);
    return withFlatNumberArrays(json.dump(2)) + "\n";
}

Result<void> writeSceneFile(const SceneSnapshot& scene, const std::string& path) {
    return bake::writeFileAtomically(path,
                                     sceneFileText(scene, fs::path(path).parent_path().string()));
}

} // namespace hatch::render_cli
