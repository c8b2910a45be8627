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
    options.objectColor = std::array<float, 4>{(*rgb)[0], (*rgb)[1], (*rgb)[2], 1.0f};
    return {};
}

ApplyFlag enabling(const std::string& name) {
    for (const ShadingSwitch& shadingSwitch : shadingSwitches())
        if (shadingSwitch.name == name)
            return enabling(shadingSwitch.field);
    return {};
}

} // namespace

const std::vector<ShadingSwitch>& shadingSwitches() {
    static const std::vector<ShadingSwitch> switches = {
        {"object-color-in-lookup", &Shading::objectColorInLookup},
        {"show-object-color", &Shading::showObjectColor},
        {"show-light-colors", &Shading::showLightColors},
        {"phong", &Shading::plainPhong},
    };
    return switches;
}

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
         enabling("object-color-in-lookup")},
        {"show-object-color", "", "multiply the hatching by the object colour",
         enabling("show-object-color")},
        {"show-light-colors", "", "multiply the hatching by the lights' colour",
         enabling("show-light-colors")},
        {"phong", "", "no hatching: plain Phong shading", enabling("phong")},
        {"ink", "R,G,B", "ink colour of the strokes (0,0,0)", color(&Shading::hatchForeground)},
        {"paper", "R,G,B", "paper colour, also the background (1,1,1)",
         color(&Shading::hatchBackground)},
        {"tiling", "F",
         "TAM repetitions per UV unit, > 0, for every object (sphere, torus and models 4, plane "
         "2, knot 1)",
         setTiling},
        {"lod-bias", "F", "added to the mip level the hardware selects (0)",
         number(&Shading::lodBias, {-16.0f, 16.0f})},
        {"box-level", "F",
         "mip level from which box-filtered mips replace the TAM's, >= 0 (1000: never)",
         number(&Shading::boxFilterLevel, kNonNegative)},
        {"surface", "off|as-is|hatched",
         "how objects' surface textures show: not at all, as they are under the hatching, or "
         "hatched (dark texels select dark tones) (as-is)",
         choice<SurfaceTexture>(&Shading::surface, {{"off", SurfaceTexture::Off},
                                                    {"as-is", SurfaceTexture::AsIs},
                                                    {"hatched", SurfaceTexture::Hatched}})},
        {"mapping", "auto|uv|triplanar",
         "where the strokes' texture coordinates come from: UVs, or object-space triplanar for "
         "meshes without UVs; always UVs; always triplanar (auto)",
         choice<TextureMapping>(&Shading::mapping, {{"auto", TextureMapping::Auto},
                                                    {"uv", TextureMapping::Uv},
                                                    {"triplanar", TextureMapping::Triplanar}})},
        {"outline-width", "PX", "silhouette outline width in pixels, >= 0; 0 = none (0)",
         number(&Shading::outlineWidth, kNonNegative)},
        {"outline-color", "R,G,B", "outline colour (0,0,0)", color(&Shading::outlineColor)},
    };
}

} // namespace hatch::render_cli
