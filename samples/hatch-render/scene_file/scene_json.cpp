// applySceneFile: reads and parses the file, then applies each section. The camera,
// animation, image, output, shading and TAM values go through the same flag parsers as the
// command line (so they have the same range checks); objects and lights have readers of
// their own (scene_json_objects.cpp, scene_json_lights.cpp).
#include "scene_json.hpp"

#include "render_flags.hpp"
#include "scene_json_parts.hpp"

#include "hatch/bake/atomic_file.hpp"
#include "hatch/bake/spec_text.hpp"

#include <filesystem>
#include <span>
#include <system_error>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

constexpr uintmax_t kMaxSceneBytes = 16u << 20;

/// A key of a section that stands for a flag.
struct FlagKey {
    std::string_view key;
    JsonType type;
    std::string_view flag;
    bool path = false; ///< a file path, relative to the scene file
};

constexpr FlagKey kTopFlags[] = {
    {"width", JsonType::Integer, "width"},
    {"height", JsonType::Integer, "height"},
    {"output", JsonType::Text, "out", true},
    {"msaa", JsonType::Integer, "msaa"},
};
constexpr FlagKey kCameraFlags[] = {
    {"distance", JsonType::Number, "camera-distance"},
    {"azimuth", JsonType::Number, "camera-azimuth"},
    {"elevation", JsonType::Number, "camera-elevation"},
    {"fov", JsonType::Number, "camera-fov"},
    {"pan", JsonType::Numbers2, "camera-pan"},
};
constexpr FlagKey kAnimationFlags[] = {
    {"frames", JsonType::Integer, "frames"},
    {"orbit", JsonType::Number, "orbit"},
    {"light-orbit", JsonType::Number, "light-orbit"},
    {"zoom", JsonType::Numbers2, "zoom"},
    {"fps", JsonType::Integer, "fps"},
};
constexpr FlagKey kShadingFlags[] = {
    {"ambient", JsonType::Number, "ambient"},
    {"ambient-color", JsonType::Numbers3, "ambient-color"},
    {"ambient-scale", JsonType::Number, "ambient-scale"},
    {"diffuse", JsonType::Number, "diffuse"},
    {"specular", JsonType::Number, "specular"},
    {"spec-index", JsonType::Number, "spec-index"},
    {"lookup", JsonType::Text, "lookup"},
    {"combine", JsonType::Text, "combine"},
    {"tone", JsonType::Text, "tone"},
    {"ink", JsonType::Numbers3, "ink"},
    {"paper", JsonType::Numbers3, "paper"},
    {"tiling", JsonType::Number, "tiling"},
    {"lod-bias", JsonType::Number, "lod-bias"},
    {"box-cell", JsonType::Number, "box-cell"},
    {"box-switch", JsonType::Text, "box-switch"},
    {"surface", JsonType::Text, "surface"},
    {"mapping", JsonType::Text, "mapping"},
    {"tiling-unit", JsonType::Text, "tiling-unit"},
    {"outline-width", JsonType::Number, "outline-width"},
    {"outline-color", JsonType::Numbers3, "outline-color"},
};

class SceneReader {
public:
    SceneReader(RenderOptions& options, fs::path folder)
        : options_(options), folder_(std::move(folder)) {}

    Result<void> apply(const Json& scene) {
        std::vector<std::string> keys = {"description", "objects", "lights",    "camera",
                                         "shading",     "tam",     "animation", "tams"};
        for (const FlagKey& flag : kTopFlags)
            keys.emplace_back(flag.key);
        if (auto checked = checkObject(scene, "", keys); !checked)
            return checked;
        if (scene.contains("description"))
            if (auto text = textAt(scene["description"], "description"); !text)
                return text.error();
        if (auto applied = applyFlags(scene, "", kTopFlags, false); !applied)
            return applied;
        if (scene.contains("objects"))
            if (auto applied = applyObjects(scene["objects"]); !applied)
                return applied;
        if (scene.contains("lights"))
            if (auto applied = applyLights(scene["lights"]); !applied)
                return applied;
        if (scene.contains("camera"))
            if (auto applied = applyFlags(scene["camera"], "camera", kCameraFlags); !applied)
                return applied;
        if (scene.contains("animation"))
            if (auto applied = applyAnimation(scene["animation"]); !applied)
                return applied;
        if (scene.contains("shading"))
            if (auto applied = applyShading(scene["shading"]); !applied)
                return applied;
        if (scene.contains("tam"))
            if (auto applied = applyTam(scene["tam"]); !applied)
                return applied;
        if (scene.contains("tams"))
            if (auto applied = applyNamedTams(scene["tams"]); !applied)
                return applied;
        if (scene.contains("objects"))
            if (auto applied = applyObjectMaterials(scene["objects"]); !applied)
                return applied;
        return {};
    }

private:
    /// The animation's flags, and hatch-viewer's rates (Animation::orbitDegreesPerSecond, …),
    /// which have no flag.
    Result<void> applyAnimation(const Json& section) {
        struct Rate {
            std::string_view key;
            float Animation::*field;
        };
        static constexpr Rate kRates[] = {
            {"orbit-speed", &Animation::orbitDegreesPerSecond},
            {"light-orbit-speed", &Animation::lightOrbitDegreesPerSecond},
            {"zoom-speed", &Animation::zoomPerSecond},
        };
        std::vector<std::string> keys;
        for (const FlagKey& flag : kAnimationFlags)
            keys.emplace_back(flag.key);
        for (const Rate& rate : kRates)
            keys.emplace_back(rate.key);
        keys.emplace_back("clip-speed");
        keys.emplace_back("clip-playing");
        if (auto checked = checkObject(section, "animation", keys); !checked)
            return checked;
        if (auto applied = applyFlags(section, "animation", kAnimationFlags, false); !applied)
            return applied;
        for (const Rate& rate : kRates) {
            if (!section.contains(rate.key))
                continue;
            auto value =
                numberAt(section[rate.key], childPath("animation", rate.key), kCoordinateRange);
            if (!value)
                return value.error();
            options_.animation.*rate.field = *value;
        }
        if (section.contains("clip-speed")) { // the timeline's slider: 0 (still) and up
            auto speed = numberAt(section["clip-speed"], childPath("animation", "clip-speed"),
                                  NumberRange{0.0f, 1e6f});
            if (!speed)
                return speed.error();
            options_.animation.clipSpeed = *speed;
        }
        if (section.contains("clip-playing")) {
            auto playing = boolAt(section["clip-playing"], childPath("animation", "clip-playing"));
            if (!playing)
                return playing.error();
            options_.animation.clipPlaying = *playing;
        }
        return {};
    }

    /// Applies each key of `flags` that `section` has through its flag; with `closed`, any
    /// other key is an error.
    Result<void> applyFlags(const Json& section, const std::string& path,
                            std::span<const FlagKey> flags, bool closed = true) {
        if (closed) {
            std::vector<std::string> keys;
            for (const FlagKey& flag : flags)
                keys.emplace_back(flag.key);
            if (auto checked = checkObject(section, path, keys); !checked)
                return checked;
        }
        for (const FlagKey& flag : flags) {
            if (!section.contains(flag.key))
                continue;
            if (auto applied = applyFlag(section[flag.key], childPath(path, flag.key), flag);
                !applied)
                return applied;
        }
        return {};
    }

    Result<void> applyFlag(const Json& value, const std::string& path, const FlagKey& key) {
        auto text = flagTextAt(value, path, key.type);
        if (!text)
            return text.error();
        if (key.path)
            text = resolvePath(folder_, *text);
        const RenderFlag* flag = findFlag(key.flag);
        if (auto applied = flag->apply(*text, options_); !applied)
            return errorAt(path, applied.error().message);
        return {};
    }

    Result<void> applyObjects(const Json& value) {
        auto objects = readObjects(value, "objects", folder_);
        if (!objects)
            return objects.error();
        options_.objects = std::move(*objects);
        options_.sources.objectsFromScene = true;
        options_.objectColor.reset(); // earlier flags give way to the scene
        options_.tilingGiven = false;
        return {};
    }

    /// "tams": {"NAME": "file.ktx2" or {spec keys}, …}, TAMs that objects name.
    Result<void> applyNamedTams(const Json& value) {
        if (!value.is_object())
            return errorAt("tams", "expected an object of named TAMs");
        if (value.size() > kMaxNamedTams)
            return errorAt("tams", "at most " + std::to_string(kMaxNamedTams) + " TAMs");
        options_.tams.clear();
        for (const auto& [name, tam] : value.items()) {
            const std::string path = childPath("tams", name);
            if (name.empty() || name == "default")
                return errorAt(path, "a TAM needs a name other than 'default' (the scene's TAM)");
            // The same rules as the scene's "tam", read into a scratch copy.
            RenderOptions scratch;
            SceneReader reader(scratch, folder_);
            if (auto applied = reader.applyTam(tam); !applied)
                return errorAt(path, applied.error().message);
            options_.tams.push_back({name, scratch.tamPath, scratch.spec, path});
        }
        return {};
    }

    /// Each object's "shading" (its own material over the scene's) and "tam" (a name from
    /// "tams").
    Result<void> applyObjectMaterials(const Json& objects) {
        for (size_t i = 0; i < objects.size() && i < options_.objects.size(); ++i) {
            const Json& object = objects[i];
            SceneObject& target = options_.objects[i];
            const std::string path = "objects[" + std::to_string(i) + "]";
            if (object.contains("tam")) {
                auto name = textAt(object["tam"], childPath(path, "tam"));
                if (!name)
                    return name.error();
                const bool known = *name == "default" ||
                                   std::any_of(options_.tams.begin(), options_.tams.end(),
                                               [&](const NamedTam& t) { return t.name == *name; });
                if (!known)
                    return errorAt(childPath(path, "tam"),
                                   "no TAM named " + samples::quoted(*name) + " in \"tams\"");
                target.tam = *name == "default" ? "" : *name;
            }
            if (object.contains("shading"))
                if (auto read =
                        readObjectShading(object["shading"], childPath(path, "shading"), target);
                    !read)
                    return read;
        }
        return {};
    }

    /// An object's shading keys: checked by applying them to a scratch copy, kept as flag
    /// texts to apply over the scene's material when the scene is drawn.
    Result<void> readObjectShading(const Json& shading, const std::string& path,
                                   SceneObject& object) {
        std::vector<std::string> keys;
        for (const FlagKey& flag : kShadingFlags)
            if (isMaterialKey(flag.key))
                keys.emplace_back(flag.key);
        for (const ShadingSwitch& shadingSwitch : shadingSwitches())
            keys.push_back(shadingSwitch.name);
        if (auto checked = checkObject(shading, path, keys); !checked)
            return checked;
        RenderOptions scratch;
        object.shading.clear();
        for (const ShadingSwitch& shadingSwitch : shadingSwitches()) {
            if (!shading.contains(shadingSwitch.name))
                continue;
            auto on = boolAt(shading[shadingSwitch.name], childPath(path, shadingSwitch.name));
            if (!on)
                return on.error();
            object.shading.emplace_back(shadingSwitch.name, *on ? "true" : "false");
        }
        for (const FlagKey& flag : kShadingFlags) {
            if (!shading.contains(flag.key) || !isMaterialKey(flag.key))
                continue;
            const std::string keyPath = childPath(path, flag.key);
            auto text = flagTextAt(shading[flag.key], keyPath, flag.type);
            if (!text)
                return text.error();
            if (auto applied = findFlag(flag.flag)->apply(*text, scratch); !applied)
                return errorAt(keyPath, applied.error().message);
            object.shading.emplace_back(flag.flag, *text);
        }
        return {};
    }

    /// Shading keys that belong to an object's material: not the frame's ambient light, and
    /// not "tiling" (an object has its own "tiling" key).
    static bool isMaterialKey(std::string_view key) {
        return key != "ambient" && key != "ambient-color" && key != "tiling";
    }

    Result<void> applyLights(const Json& value) {
        auto lights = readLights(value, "lights");
        if (!lights)
            return lights.error();
        options_.lights = std::move(*lights);
        options_.sources.lightsFromScene = true;
        return {};
    }

    Result<void> applyShading(const Json& shading) {
        std::vector<std::string> keys;
        for (const FlagKey& flag : kShadingFlags)
            keys.emplace_back(flag.key);
        for (const ShadingSwitch& shadingSwitch : shadingSwitches())
            keys.push_back(shadingSwitch.name);
        if (auto checked = checkObject(shading, "shading", keys); !checked)
            return checked;
        for (const ShadingSwitch& shadingSwitch : shadingSwitches()) {
            if (!shading.contains(shadingSwitch.name))
                continue;
            auto on = boolAt(shading[shadingSwitch.name], childPath("shading", shadingSwitch.name));
            if (!on)
                return on.error();
            options_.shading.material.*shadingSwitch.field = shadingSwitch.inverted ? !*on : *on;
        }
        if (auto applied = applyFlags(shading, "shading", kShadingFlags, false); !applied)
            return applied;
        if (shading.contains("tiling")) {
            // The scene's tiling is the default of its objects, which may have their own.
            for (SceneObject& object : options_.objects)
                if (!object.tiling)
                    object.tiling = options_.shading.material.tiling;
            options_.tilingGiven = options_.objects.empty();
        }
        return {};
    }

    Result<void> applyTam(const Json& tam) {
        if (tam.is_string()) {
            if (tam.get<std::string>().empty())
                return errorAt("tam", "expected a .ktx2 file");
            options_.tamPath = resolvePath(folder_, tam.get<std::string>());
            options_.spec = defaultRenderSpec();
            options_.specFlagsGiven = false;
            options_.sources.tamFromScene = true;
            options_.sources.specFromScene = false;
            return {};
        }
        if (!tam.is_object())
            return errorAt("tam", "expected a .ktx2 file name or an object of TAM spec fields");
        std::vector<std::string> keys;
        for (const bake::SpecField& field : bake::specFields())
            keys.push_back(field.key);
        if (auto checked = checkObject(tam, "tam", keys); !checked)
            return checked;
        options_.tamPath.clear();
        options_.spec = defaultRenderSpec();
        options_.specFlagsGiven = false;
        options_.sources.tamFromScene = false;
        options_.sources.specFromScene = true;
        for (const bake::SpecField& field : bake::specFields()) {
            if (!tam.contains(field.key))
                continue;
            const std::string path = childPath("tam", field.key);
            auto text = flagTextAt(tam[field.key], path, specType(field));
            if (!text)
                return text.error();
            if (field.valueHint == "PATH" && !text->empty())
                text = resolvePath(folder_, *text);
            if (auto set = bake::setSpecField(options_.spec, field.key, *text); !set)
                return makeError(std::string("tam.").append(set.error().message));
        }
        return {};
    }

    static JsonType specType(const bake::SpecField& field) {
        if (field.valueHint == "N")
            return JsonType::Integer;
        if (field.valueHint == "F")
            return JsonType::Number;
        if (field.valueHint.find(",...") != std::string::npos)
            return JsonType::Numbers;
        return JsonType::Text;
    }

    RenderOptions& options_;
    fs::path folder_;
};

Result<Json> parseJson(std::string_view text) {
    try {
        return Json::parse(text.begin(), text.end());
    } catch (const Json::exception& e) {
        // e.what() is "[json.exception.parse_error.101] parse error at line 3, column 5: ..."
        std::string message = e.what();
        if (const size_t bracket = message.find("] "); bracket != std::string::npos)
            message.erase(0, bracket + 2);
        return makeError(std::string("not valid JSON: ").append(message));
    }
}

} // namespace

Result<void> applySceneText(std::string_view text, const std::string& path,
                            RenderOptions& options) {
    auto scene = parseJson(text);
    if (!scene)
        return scene.error();
    options.scenePath = path;
    SceneReader reader(options, fs::path(path).parent_path());
    try {
        return reader.apply(*scene);
    } catch (const Json::exception& e) { // not expected: every access is checked first
        return makeError(std::string("unexpected JSON error: ").append(e.what()));
    }
}

Result<void> applySceneFile(const std::string& path, RenderOptions& options) {
    std::error_code ec;
    if (!fs::exists(fs::status(path, ec)))
        return makeError("no such file");
    auto bytes = bake::readFile(path, kMaxSceneBytes);
    if (!bytes) {
        // "cannot read 'PATH': WHY": the caller names the path already.
        const std::string& message = bytes.error().message;
        const size_t colon = message.find("': ");
        return makeError(colon == std::string::npos ? message : message.substr(colon + 3));
    }
    return applySceneText(
        std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()), path,
        options);
}

} // namespace hatch::render_cli
