// The shading flags: every field of hatch::Shading, and the object colour.
#include "render_flags.hpp"
#include "value_parse.hpp"

#include <algorithm>

namespace hatch::render_cli {

namespace {

const NumberRange kNonNegative{0.0f, kUnbounded};
const NumberRange kPositive{0.0f, kUnbounded, true};

ApplyFlag number(float Shading::*field, NumberRange range) {
    return [field, range](std::string_view value, RenderOptions& options) -> Result<void> {
        auto parsed = parseNumber(value, range);
        if (!parsed)
            return parsed.error();
        options.shading.*field = *parsed;
        return {};
    };
}

using ShadingColor = float (Shading::*)[3];

ApplyFlag color(ShadingColor field) {
    return [field](std::string_view value, RenderOptions& options) -> Result<void> {
        auto rgb = parseColor(value);
        if (!rgb)
            return rgb.error();
        std::copy(rgb->begin(), rgb->end(), options.shading.*field);
        return {};
    };
}

ApplyFlag enabling(bool Shading::*field) {
    return [field](std::string_view, RenderOptions& options) -> Result<void> {
        options.shading.*field = true;
        return {};
    };
}

template <class T> ApplyFlag choice(T Shading::*field, Choices<T> choices) {
    return [field, choices](std::string_view value, RenderOptions& options) -> Result<void> {
        auto parsed = parseChoice(value, choices);
        if (!parsed)
            return parsed.error();
        options.shading.*field = *parsed;
        return {};
    };
}

Result<void> setTiling(std::string_view value, RenderOptions& options) {
    auto tiling = parseNumber(value, kPositive);
    if (!tiling)
        return tiling.error();
    options.shading.tiling = *tiling;
    options.tilingGiven = true;
    return {};
}

Result<void> setObjectColor(std::string_view value, RenderOptions& options) {
    auto rgb = parseColor(value);
    if (!rgb)
        return rgb.error();
    std::copy(rgb->begin(), rgb->end(), options.objectColor.begin());
    return {};
}

} // namespace

std::vector<RenderFlag> shadingFlags() {
    return {
        {"ambient", "F", "ambient light strength, >= 0 (0)",
         number(&Shading::ambientStrength, kNonNegative)},
        {"ambient-color", "R,G,B", "ambient light colour (1,1,1)", color(&Shading::ambientColor)},
        {"diffuse", "F", "diffuse strength, >= 0 (1)",
         number(&Shading::diffuseStrength, kNonNegative)},
        {"specular", "F", "specular strength, >= 0 (0)",
         number(&Shading::specularStrength, kNonNegative)},
        {"spec-index", "F", "specular (Phong) exponent, > 0 (32)",
         number(&Shading::specularIndex, kPositive)},
        {"lookup", "diffuse|specular|both", "which light terms select the tone (diffuse)",
         choice<LookupSource>(&Shading::lookup, {{"diffuse", LookupSource::Diffuse},
                                                 {"specular", LookupSource::Specular},
                                                 {"both", LookupSource::DiffuseAndSpecular}})},
        {"combine", "max|sum", "how several lights combine (max)",
         choice<LightCombine>(&Shading::combine,
                              {{"max", LightCombine::Max}, {"sum", LightCombine::Sum}})},
        {"tone", "vertex|fragment|filtered",
         "tone evaluated per vertex, per fragment, or per fragment box-filtered over the tones "
         "a pixel spans (fragment)",
         choice<ToneEvaluation>(&Shading::tone, {{"vertex", ToneEvaluation::PerVertex},
                                                 {"fragment", ToneEvaluation::PerFragment},
                                                 {"filtered", ToneEvaluation::Filtered}})},
        {"object-color", "R,G,B", "colour of the object (1,1,1)", setObjectColor},
        {"object-color-in-lookup", "", "darker object colours select darker tones",
         enabling(&Shading::objectColorInLookup)},
        {"show-object-color", "", "multiply the hatching by the object colour",
         enabling(&Shading::showObjectColor)},
        {"show-light-colors", "", "multiply the hatching by the lights' colour",
         enabling(&Shading::showLightColors)},
        {"phong", "", "no hatching: plain Phong shading", enabling(&Shading::plainPhong)},
        {"ink", "R,G,B", "ink colour of the strokes (0,0,0)", color(&Shading::hatchForeground)},
        {"paper", "R,G,B", "paper colour, also the background (1,1,1)",
         color(&Shading::hatchBackground)},
        {"tiling", "F", "TAM repetitions per UV unit, > 0 (sphere and torus 4, plane 2, knot 1)",
         setTiling},
        {"lod-bias", "F", "added to the mip level the hardware selects (0)",
         number(&Shading::lodBias, {-16.0f, 16.0f})},
        {"box-level", "F",
         "mip level from which box-filtered mips replace the TAM's, >= 0 (1000: never)",
         number(&Shading::boxFilterLevel, kNonNegative)},
    };
}

} // namespace hatch::render_cli
