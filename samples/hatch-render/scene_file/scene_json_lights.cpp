// readLights: the "lights" array of a scene file. The keys are the --light fields by name:
// type, direction, position, color, intensity, start, range, and a spot light's inner and
// outer cone half-angles in degrees.
#include "light_parse.hpp"
#include "scene_json_parts.hpp"

#include <cmath>

namespace hatch::render_cli {

namespace {

const NumberRange kNonNegative{0.0f, kMaxCoordinate};

Result<void> readDirection(const Json& value, const std::string& path, Light& light) {
    auto xyz = numbersAt<3>(value, path);
    if (!xyz)
        return xyz.error();
    // In double: the length of (3e38, 3e38, 3e38) overflows a float.
    const double length = std::hypot(double((*xyz)[0]), double((*xyz)[1]), double((*xyz)[2]));
    if (!(length > 1e-6))
        return errorAt(path, "must not be zero");
    for (size_t i = 0; i < 3; ++i)
        light.direction[i] = float(double((*xyz)[i]) / length);
    return {};
}

Result<void> readAttenuation(const Json& value, const std::string& path, Light& light) {
    if (value.contains("start")) {
        auto start = numberAt(value["start"], childPath(path, "start"), kNonNegative);
        if (!start)
            return start.error();
        light.attenuationStart = *start;
    }
    if (value.contains("range")) {
        auto range = numberAt(value["range"], childPath(path, "range"), kNonNegative);
        if (!range)
            return range.error();
        light.range = *range;
    }
    if (!(light.range > light.attenuationStart))
        return errorAt(childPath(path, "range"), "must be greater than start");
    return {};
}

Result<void> readCones(const Json& value, const std::string& path, Light& light) {
    const float toDegrees = 180.0f / 3.14159265358979f;
    float inner = std::acos(light.spotInnerCos) * toDegrees;
    float outer = std::acos(light.spotOuterCos) * toDegrees;
    const NumberRange angle{0.0f, 90.0f};
    if (value.contains("inner")) {
        auto degrees = numberAt(value["inner"], childPath(path, "inner"), angle);
        if (!degrees)
            return degrees.error();
        inner = *degrees;
    }
    if (value.contains("outer")) {
        auto degrees = numberAt(value["outer"], childPath(path, "outer"), angle);
        if (!degrees)
            return degrees.error();
        outer = *degrees;
    }
    if (auto set = setSpotCones(inner, outer, light); !set)
        return errorAt(childPath(path, "outer"), set.error().message);
    return {};
}

/// The keys every light may have, and those of its type.
std::vector<std::string> keysOf(LightType type) {
    std::vector<std::string> keys = {"type", "color", "intensity"};
    if (type != LightType::Point)
        keys.push_back("direction");
    if (type != LightType::Directional)
        keys.insert(keys.end(), {"position", "start", "range"});
    if (type == LightType::Spot)
        keys.insert(keys.end(), {"inner", "outer"});
    return keys;
}

Result<Light> readLight(const Json& value, const std::string& path) {
    if (!value.is_object() || !value.contains("type"))
        return errorAt(path, "expected an object with a \"type\": directional, point or spot");
    auto typeName = textAt(value["type"], childPath(path, "type"));
    if (!typeName)
        return typeName.error();
    auto type = parseChoice<LightType>(*typeName, {{"directional", LightType::Directional},
                                                   {"point", LightType::Point},
                                                   {"spot", LightType::Spot}});
    if (!type)
        return errorAt(childPath(path, "type"), type.error().message);
    if (auto checked = checkObject(value, path, keysOf(*type)); !checked)
        return checked.error();

    Light light;
    light.type = *type;
    for (const char* required : {"direction", "position"}) {
        const std::vector<std::string> keys = keysOf(*type);
        if (std::find(keys.begin(), keys.end(), required) != keys.end() &&
            !value.contains(required))
            return errorAt(path, std::string("a ")
                                     .append(*typeName)
                                     .append(" light needs \"")
                                     .append(required)
                                     .append("\""));
    }
    if (value.contains("direction"))
        if (auto read = readDirection(value["direction"], childPath(path, "direction"), light);
            !read)
            return read.error();
    if (value.contains("position")) {
        auto xyz = numbersAt<3>(value["position"], childPath(path, "position"), kCoordinateRange);
        if (!xyz)
            return xyz.error();
        for (size_t i = 0; i < 3; ++i)
            light.position[i] = (*xyz)[i];
    }
    if (value.contains("color")) {
        auto rgb = numbersAt<3>(value["color"], childPath(path, "color"), {0.0f, 1.0f});
        if (!rgb)
            return rgb.error();
        for (size_t i = 0; i < 3; ++i)
            light.color[i] = (*rgb)[i];
    }
    if (value.contains("intensity")) {
        auto intensity = numberAt(value["intensity"], childPath(path, "intensity"), kNonNegative);
        if (!intensity)
            return intensity.error();
        light.intensity = *intensity;
    }
    if (light.type != LightType::Directional)
        if (auto read = readAttenuation(value, path, light); !read)
            return read.error();
    if (light.type == LightType::Spot)
        if (auto read = readCones(value, path, light); !read)
            return read.error();
    return light;
}

} // namespace

Result<std::vector<Light>> readLights(const Json& value, const std::string& path) {
    if (auto checked = checkArray(value, path, 1, kMaxLights, "lights"); !checked)
        return checked.error();
    std::vector<Light> lights;
    for (size_t i = 0; i < value.size(); ++i) {
        auto light = readLight(value[i], indexPath(path, i));
        if (!light)
            return light.error();
        lights.push_back(*light);
    }
    return lights;
}

} // namespace hatch::render_cli
