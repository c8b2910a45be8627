// parseLight: one --light value to a hatch::Light.
#include "light_parse.hpp"

#include "value_parse.hpp"

#include <cmath>
#include <vector>

namespace hatch::render_cli {

namespace {

constexpr std::string_view kSyntax =
    "expected dir:X,Y,Z[:INTENSITY[:R,G,B]], point:X,Y,Z[:INTENSITY[:R,G,B][:START,RANGE]] or "
    "spot:X,Y,Z:DX,DY,DZ:INNER,OUTER[:INTENSITY[:R,G,B][:START,RANGE]]";

Result<void> setDirection(std::string_view text, Light& light) {
    auto xyz = parseNumbers(text, 3);
    if (!xyz)
        return makeError("direction: " + xyz.error().message);
    // In double: the length of (3e38, 3e38, 3e38) overflows a float.
    const double length = std::hypot(double((*xyz)[0]), double((*xyz)[1]), double((*xyz)[2]));
    if (!(length > 1e-6))
        return makeError("direction: must not be zero");
    for (int i = 0; i < 3; ++i)
        light.direction[i] = float(double((*xyz)[size_t(i)]) / length);
    return {};
}

Result<void> setPosition(std::string_view text, Light& light) {
    auto xyz = parseNumbers(text, 3, kCoordinateRange);
    if (!xyz)
        return makeError("position: " + xyz.error().message);
    for (int i = 0; i < 3; ++i)
        light.position[i] = (*xyz)[size_t(i)];
    return {};
}

Result<void> setIntensity(std::string_view text, Light& light) {
    auto intensity = parseNumber(text, {0.0f, kMaxCoordinate});
    if (!intensity)
        return makeError("intensity: " + intensity.error().message);
    light.intensity = *intensity;
    return {};
}

Result<void> setColor(std::string_view text, Light& light) {
    auto rgb = parseColor(text);
    if (!rgb)
        return makeError("colour: " + rgb.error().message);
    for (int i = 0; i < 3; ++i)
        light.color[i] = (*rgb)[size_t(i)];
    return {};
}

Result<void> setAttenuation(std::string_view text, Light& light) {
    auto values = parseNumbers(text, 2, {0.0f, kMaxCoordinate});
    if (!values)
        return makeError("START,RANGE: " + values.error().message);
    if (!((*values)[1] > (*values)[0]))
        return makeError("START,RANGE: RANGE must be greater than START");
    light.attenuationStart = (*values)[0];
    light.range = (*values)[1];
    return {};
}

Result<void> setCones(std::string_view text, Light& light) {
    auto values = parseNumbers(text, 2, {0.0f, 90.0f});
    if (!values)
        return makeError("INNER,OUTER: " + values.error().message);
    if (auto set = setSpotCones((*values)[0], (*values)[1], light); !set)
        return makeError("INNER,OUTER: " + set.error().message);
    return {};
}

/// The parts after the intensity (parts[first - 1]) of a point or spot light: R,G,B and/or
/// START,RANGE, in that order, told apart by their number of values.
Result<void> setPointExtras(const std::vector<std::string_view>& parts, size_t first,
                            Light& light) {
    bool colorAllowed = true;
    bool attenuationAllowed = true;
    for (size_t i = first; i < parts.size(); ++i) {
        const size_t values = splitAt(parts[i], ',').size();
        if (values == 3 && colorAllowed) {
            if (auto set = setColor(parts[i], light); !set)
                return set;
            colorAllowed = false;
        } else if (values == 2 && attenuationAllowed) {
            if (auto set = setAttenuation(parts[i], light); !set)
                return set;
            colorAllowed = attenuationAllowed = false;
        } else {
            return makeError(std::string(kSyntax));
        }
    }
    return {};
}

Result<Light> parseSpot(const std::vector<std::string_view>& parts) {
    if (parts.size() < 4 || parts.size() > 7)
        return makeError(std::string(kSyntax));
    Light light;
    light.type = LightType::Spot;
    if (auto set = setPosition(parts[1], light); !set)
        return set.error();
    if (auto set = setDirection(parts[2], light); !set)
        return set.error();
    if (auto set = setCones(parts[3], light); !set)
        return set.error();
    if (parts.size() > 4)
        if (auto set = setIntensity(parts[4], light); !set)
            return set.error();
    if (auto set = setPointExtras(parts, 5, light); !set)
        return set.error();
    return light;
}

} // namespace

Result<void> setSpotCones(float innerDegrees, float outerDegrees, Light& light) {
    if (!(innerDegrees >= 0 && innerDegrees < outerDegrees && outerDegrees <= 90))
        return makeError("expected 0 <= inner < outer <= 90 degrees");
    const float toRadians = 3.14159265358979f / 180.0f;
    light.spotInnerCos = std::cos(innerDegrees * toRadians);
    light.spotOuterCos = std::cos(outerDegrees * toRadians);
    return {};
}

Result<Light> parseLight(std::string_view text) {
    const std::vector<std::string_view> parts = splitAt(text, ':');
    Light light;
    if (parts[0] == "dir") {
        if (parts.size() < 2 || parts.size() > 4)
            return makeError(std::string(kSyntax));
        light.type = LightType::Directional;
        if (auto set = setDirection(parts[1], light); !set)
            return set.error();
        if (parts.size() > 3)
            if (auto set = setColor(parts[3], light); !set)
                return set.error();
    } else if (parts[0] == "point") {
        if (parts.size() < 2 || parts.size() > 5)
            return makeError(std::string(kSyntax));
        light.type = LightType::Point;
        if (auto set = setPosition(parts[1], light); !set)
            return set.error();
        if (auto set = setPointExtras(parts, 3, light); !set)
            return set.error();
    } else if (parts[0] == "spot") {
        return parseSpot(parts);
    } else {
        return makeError(std::string(kSyntax));
    }
    if (parts.size() > 2)
        if (auto set = setIntensity(parts[2], light); !set)
            return set.error();
    return light;
}

} // namespace hatch::render_cli
