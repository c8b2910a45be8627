// readObjects: the "objects" array of a scene file.
#include "scene_json_parts.hpp"

#include <limits>

namespace fs = std::filesystem;

namespace hatch::render_cli {

namespace {

constexpr uint32_t kMaxSegments = 2048;
constexpr uint32_t kMaxPlaneSegments = 1024;
constexpr uint32_t kMaxTubeSegments = 256;
const NumberRange kPositive{0.0f, kMaxCoordinate, true};

Result<Transform> readTransform(const Json& value, const std::string& path) {
    if (auto checked = checkObject(value, path, {"translate", "rotate", "scale", "spin"}); !checked)
        return checked.error();
    Transform transform;
    if (value.contains("translate")) {
        auto translate =
            numbersAt<3>(value["translate"], childPath(path, "translate"), kCoordinateRange);
        if (!translate)
            return translate.error();
        transform.translate = *translate;
    }
    if (value.contains("rotate")) {
        auto rotate = numbersAt<3>(value["rotate"], childPath(path, "rotate"), kCoordinateRange);
        if (!rotate)
            return rotate.error();
        transform.rotateDegrees = *rotate;
    }
    if (value.contains("scale")) {
        const Json& scale = value["scale"];
        const std::string scalePath = childPath(path, "scale");
        if (scale.is_array()) {
            auto xyz = numbersAt<3>(scale, scalePath, kPositive);
            if (!xyz)
                return xyz.error();
            transform.scale = *xyz;
        } else {
            auto uniform = numberAt(scale, scalePath, kPositive);
            if (!uniform)
                return uniform.error();
            transform.scale = {*uniform, *uniform, *uniform};
        }
    }
    if (value.contains("spin")) {
        auto spin = numberAt(value["spin"], childPath(path, "spin"), kCoordinateRange);
        if (!spin)
            return spin.error();
        transform.spinDegrees = *spin;
    }
    return transform;
}

Result<std::array<float, 4>> readColor(const Json& value, const std::string& path) {
    const NumberRange unit{0.0f, 1.0f};
    if (value.is_array() && value.size() == 4)
        return numbersAt<4>(value, path, unit);
    auto rgb = numbersAt<3>(value, path, unit);
    if (!rgb)
        return errorAt(path, "expected an array of 3 (or 4) numbers, each in [0, 1]");
    return std::array<float, 4>{(*rgb)[0], (*rgb)[1], (*rgb)[2], 1.0f};
}

/// A model's "up" (x, y, z, -x, -y, -z) and "strict-textures".
Result<void> readImportKeys(const Json& value, const std::string& path, SceneObject& object) {
    if (value.contains("up")) {
        const std::string upPath = childPath(path, "up");
        auto text = textAt(value["up"], upPath);
        if (!text)
            return text.error();
        auto up = assets::parseUpAxis(*text);
        if (!up)
            return errorAt(upPath, up.error().message);
        object.up = *up;
    }
    if (value.contains("strict-textures")) {
        auto strict = boolAt(value["strict-textures"], childPath(path, "strict-textures"));
        if (!strict)
            return strict.error();
        object.strictTextures = *strict;
    }
    return {};
}

/// "mesh" or "model", and the tessellation that goes with a mesh.
Result<void> readShape(const Json& value, const std::string& path, const fs::path& folder,
                       SceneObject& object) {
    if (value.contains("mesh") == value.contains("model"))
        return errorAt(path, "expected exactly one of 'mesh' and 'model'");
    if (value.contains("model")) {
        auto model = textAt(value["model"], childPath(path, "model"));
        if (!model)
            return model.error();
        if (model->empty())
            return errorAt(childPath(path, "model"), "expected a model file");
        object.mesh = MeshKind::Model;
        object.modelPath = resolvePath(folder, *model);
        for (const char* key : {"segments", "tube-segments"})
            if (value.contains(key))
                return errorAt(childPath(path, key), "only for a procedural mesh");
        if (value.contains("normalize")) {
            auto normalize = boolAt(value["normalize"], childPath(path, "normalize"));
            if (!normalize)
                return normalize.error();
            object.normalize = *normalize;
        }
        return readImportKeys(value, path, object);
    }
    for (const char* key : {"up", "strict-textures"})
        if (value.contains(key))
            return errorAt(childPath(path, key), "only for a model");
    auto name = textAt(value["mesh"], childPath(path, "mesh"));
    if (!name)
        return name.error();
    auto mesh = parseChoice<MeshKind>(*name, {{"sphere", MeshKind::Sphere},
                                              {"torus", MeshKind::Torus},
                                              {"plane", MeshKind::Plane},
                                              {"knot", MeshKind::Knot}});
    if (!mesh)
        return errorAt(childPath(path, "mesh"), mesh.error().message);
    object.mesh = *mesh;
    if (value.contains("normalize"))
        return errorAt(childPath(path, "normalize"), "only for a model");
    if (value.contains("segments")) {
        const bool plane = object.mesh == MeshKind::Plane;
        auto segments = countAt(value["segments"], childPath(path, "segments"), plane ? 1 : 3,
                                plane ? kMaxPlaneSegments : kMaxSegments);
        if (!segments)
            return segments.error();
        object.segments = *segments;
    }
    if (value.contains("tube-segments")) {
        if (object.mesh != MeshKind::Knot && object.mesh != MeshKind::Torus)
            return errorAt(childPath(path, "tube-segments"), "only for a knot or a torus");
        auto tube =
            countAt(value["tube-segments"], childPath(path, "tube-segments"), 3, kMaxTubeSegments);
        if (!tube)
            return tube.error();
        object.tubeSegments = *tube;
    }
    return {};
}

Result<void> readTexture(const Json& value, const std::string& path, const fs::path& folder,
                         SceneObject& object) {
    if (value.contains("texture")) {
        auto mode = textAt(value["texture"], childPath(path, "texture"));
        if (!mode)
            return mode.error();
        auto texture = parseChoice<ObjectTexture>(
            *mode, {{"auto", ObjectTexture::Auto}, {"off", ObjectTexture::Off}});
        if (!texture)
            return errorAt(childPath(path, "texture"), texture.error().message);
        object.texture = *texture;
    }
    if (value.contains("texture-file")) {
        const std::string filePath = childPath(path, "texture-file");
        if (object.texture == ObjectTexture::Off)
            return errorAt(filePath, "cannot be combined with \"texture\": \"off\"");
        auto file = textAt(value["texture-file"], filePath);
        if (!file)
            return file.error();
        if (file->empty())
            return errorAt(filePath, "expected an image file");
        object.texture = ObjectTexture::File;
        object.texturePath = resolvePath(folder, *file);
    }
    return {};
}

/// "animation" (a clip index or name) and "animation-time", models only.
Result<void> readClip(const Json& value, const std::string& path, SceneObject& object) {
    for (const char* key : {"animation", "animation-time"})
        if (value.contains(key) && object.mesh != MeshKind::Model)
            return errorAt(childPath(path, key), "only for a model");
    const std::string clipPath = childPath(path, "animation");
    const std::string timePath = childPath(path, "animation-time");
    if (!value.contains("animation")) {
        if (value.contains("animation-time"))
            return errorAt(timePath, "only with \"animation\"");
        return {};
    }
    const Json& clip = value["animation"];
    if (clip.is_string() && !clip.get<std::string>().empty())
        object.animation = ClipChoice{clip.get<std::string>(), clipPath};
    else if (clip.is_number_unsigned() &&
             clip.get<uint64_t>() <= std::numeric_limits<uint32_t>::max())
        object.animation = ClipChoice{static_cast<uint32_t>(clip.get<uint64_t>()), clipPath};
    else
        return errorAt(clipPath, "expected a clip index (an integer >= 0) or a clip name");
    if (value.contains("animation-time")) {
        auto time = numberAt(value["animation-time"], timePath, NumberRange{0.0f, kUnbounded});
        if (!time)
            return time.error();
        object.animationTime = *time;
    }
    return {};
}

Result<SceneObject> readObject(const Json& value, const std::string& path, const fs::path& folder) {
    if (auto checked = checkObject(value, path,
                                   {"name", "mesh", "model", "segments", "tube-segments",
                                    "normalize", "transform", "color", "texture", "texture-file",
                                    "shading", "tam", "tiling", "animation", "animation-time", "up",
                                    "strict-textures", "spin-speed"});
        !checked)
        return checked.error();
    SceneObject object;
    object.origin = path;
    if (value.contains("name")) {
        auto name = textAt(value["name"], childPath(path, "name"));
        if (!name)
            return name.error();
        object.origin.append(" (").append(*name).append(")");
    }
    if (auto shape = readShape(value, path, folder, object); !shape)
        return shape.error();
    if (auto clip = readClip(value, path, object); !clip)
        return clip.error();
    if (value.contains("transform")) {
        auto transform = readTransform(value["transform"], childPath(path, "transform"));
        if (!transform)
            return transform.error();
        object.transform = *transform;
    }
    if (value.contains("color")) {
        auto color = readColor(value["color"], childPath(path, "color"));
        if (!color)
            return color.error();
        object.color = *color;
    }
    if (auto texture = readTexture(value, path, folder, object); !texture)
        return texture.error();
    if (value.contains("tiling")) {
        auto tiling = numberAt(value["tiling"], childPath(path, "tiling"), kPositive);
        if (!tiling)
            return tiling.error();
        object.tiling = *tiling;
    }
    if (value.contains("spin-speed")) {
        auto speed = numberAt(value["spin-speed"], childPath(path, "spin-speed"), kCoordinateRange);
        if (!speed)
            return speed.error();
        object.spinDegreesPerSecond = *speed;
    }
    return object;
}

} // namespace

std::string resolvePath(const fs::path& folder, const std::string& value) {
    const fs::path file(value);
    if (file.is_absolute() || folder.empty())
        return value;
    return (folder / file).lexically_normal().string();
}

Result<std::vector<SceneObject>> readObjects(const Json& value, const std::string& path,
                                             const fs::path& folder) {
    if (auto checked = checkArray(value, path, 1, kMaxSceneObjects, "objects"); !checked)
        return checked.error();
    std::vector<SceneObject> objects;
    for (size_t i = 0; i < value.size(); ++i) {
        auto object = readObject(value[i], indexPath(path, i), folder);
        if (!object)
            return object.error();
        objects.push_back(std::move(*object));
    }
    return objects;
}

} // namespace hatch::render_cli
