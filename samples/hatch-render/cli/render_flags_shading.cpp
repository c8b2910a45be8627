// The shading flags: every field of hatch::Material, the frame's ambient light, and the object
// colour.
#include "render_flags.hpp"
#include "value_parse.hpp"

#include <algorithm>
#include <type_traits>

namespace hatch::render_cli {

namespace {

const NumberRange kNonNegative{0.0f, kUnbounded};
const NumberRange kPositive{0.0f, kUnbounded, true};

template <class Owner> Owner& owner(RenderOptions& options) {
    if constexpr (std::is_same_v<Owner, Material>)
        return options.shading.material;
    else
        return options.shading;
}

template <class Owner> ApplyFlag number(float Owner::*field, NumberRange range) {
    return [field, range](std::string_view value, RenderOptions& options) -> Result<void> {
        auto parsed = parseNumber(value, range);
        if (!parsed)
            return parsed.error();
        owner<Owner>(options).*field = *parsed;
        return {};
    };
}

template <class Owner> ApplyFlag color(float (Owner::*field)[3]) {
    return [field](std::string_view value, RenderOptions& options) -> Result<void> {
        auto rgb = parseColor(value);
        if (!rgb)
            return rgb.error();
        std::copy(rgb->begin(), rgb->end(), owner<Owner>(options).*field);
        return {};
    };
}

ApplyFlag enabling(const ShadingSwitch& shadingSwitch) {
    return [shadingSwitch](std::string_view, RenderOptions& options) -> Result<void> {
        options.shading.material.*shadingSwitch.field = !shadingSwitch.inverted;
        return {};
    };
}

template <class T> ApplyFlag choice(T Material::*field, Choices<T> choices) {
    return [field, choices](std::string_view value, RenderOptions& options) -> Result<void> {
        auto parsed = parseChoice(value, choices);
        if (!parsed)
            return parsed.error();
        options.shading.material.*field = *parsed;
        return {};
    };
}

Result<void> setBoxCell(std::string_view value, RenderOptions& options) {
    auto size = parseNumber(value, {0.0f, 4096.0f});
    if (!size)
        return size.error();
    const auto cell = uint32_t(*size);
    if (float(cell) != *size || (cell & (cell - 1)) != 0)
        return makeError("expected 0 (never) or a power of two up to 4096");
    options.shading.material.boxFilterCellSize = cell;
    return {};
}

Result<void> setTiling(std::string_view value, RenderOptions& options) {
    auto tiling = parseNumber(value, kPositive);
    if (!tiling)
        return tiling.error();
    options.shading.material.tiling = *tiling;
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
            return enabling(shadingSwitch);
    return {};
}

} // namespace

const std::vector<ShadingSwitch>& shadingSwitches() {
    static const std::vector<ShadingSwitch> switches = {
        {"object-color-in-lookup", &Material::objectColorInLookup, false},
        {"show-object-color", &Material::showObjectColor, false},
        {"show-light-colors", &Material::showLightColors, false},
        {"phong", &Material::hatching, true},
        {"double-sided", &Material::doubleSided, false},
    };
    return switches;
}

std::vector<RenderFlag> shadingFlags() {
    return {
        {"ambient", "F", "ambient light strength, >= 0 (0)",
         number(&ShadingOptions::ambientStrength, kNonNegative)},
        {"ambient-color", "R,G,B", "ambient light colour (1,1,1)",
         color(&ShadingOptions::ambientColor)},
        {"ambient-scale", "F",
         "how much of the ambient light this material takes (Material::ambientScale), >= 0 (1)",
         number(&Material::ambientScale, kNonNegative)},
        {"diffuse", "F", "diffuse strength, >= 0 (1)",
         number(&Material::diffuseStrength, kNonNegative)},
        {"specular", "F", "specular strength, >= 0; > 0 for --lookup specular (1)",
         number(&Material::specularStrength, kNonNegative)},
        {"spec-index", "F", "specular (Phong) exponent, > 0 (32)",
         number(&Material::specularIndex, kPositive)},
        {"lookup", "diffuse|specular|both", "which light terms select the tone (diffuse)",
         choice<LookupSource>(&Material::lookup, {{"diffuse", LookupSource::Diffuse},
                                                  {"specular", LookupSource::Specular},
                                                  {"both", LookupSource::DiffuseAndSpecular}})},
        {"combine", "max|sum", "how several lights combine (max)",
         choice<LightCombine>(&Material::combine,
                              {{"max", LightCombine::Max}, {"sum", LightCombine::Sum}})},
        {"tone", "vertex|fragment|filtered|interpolated",
         "tone blend weights per vertex (Praun), per fragment, per fragment box-filtered over "
         "the tones a pixel spans, or the lookup interpolated from the vertices (fragment)",
         choice<ToneEvaluation>(&Material::tone,
                                {{"vertex", ToneEvaluation::PerVertex},
                                 {"fragment", ToneEvaluation::PerFragment},
                                 {"filtered", ToneEvaluation::Filtered},
                                 {"interpolated", ToneEvaluation::InterpolatedLookup}})},
        {"object-color", "R,G,B", "colour of the object (1,1,1)", setObjectColor},
        {"object-color-in-lookup", "", "darker object colours select darker tones",
         enabling("object-color-in-lookup")},
        {"show-object-color", "", "multiply the hatching by the object colour",
         enabling("show-object-color")},
        {"show-light-colors", "", "multiply the hatching by the lights' colour",
         enabling("show-light-colors")},
        {"phong", "", "no hatching: the same lookup value as a continuous tone", enabling("phong")},
        {"double-sided", "", "draw back faces too, lit from the viewer's side",
         enabling("double-sided")},
        {"ink", "R,G,B", "ink colour of the strokes (0,0,0)", color(&Material::hatchForeground)},
        {"paper", "R,G,B", "paper colour, also the background (1,1,1)",
         color(&Material::hatchBackground)},
        {"tiling", "F",
         "TAM repetitions per UV unit, > 0, for every object (sphere, torus and models 4, plane "
         "2, knot 1)",
         setTiling},
        {"lod-bias", "F", "added to the mip level the hardware selects (0)",
         number(&Material::lodBias, {-16.0f, 16.0f})},
        {"box-cell", "PX",
         "TAM cells of this size and smaller are replaced by box-filtered mips; a power of "
         "two, 0 = never (0)",
         setBoxCell},
        {"box-switch", "crossfade|hard",
         "how the box-filtered mips take over: over the level above, or at once (crossfade)",
         choice<BoxFilterTransition>(
             &Material::boxFilterTransition,
             {{"crossfade", BoxFilterTransition::Crossfade}, {"hard", BoxFilterTransition::Hard}})},
        {"surface", "off|as-is|hatched",
         "how objects' surface textures show: not at all, as they are under the hatching, or "
         "hatched (dark texels select dark tones) (as-is)",
         choice<SurfaceTexture>(&Material::surface, {{"off", SurfaceTexture::Off},
                                                     {"as-is", SurfaceTexture::AsIs},
                                                     {"hatched", SurfaceTexture::Hatched}})},
        {"mapping", "auto|uv|triplanar|field",
         "where the strokes' texture coordinates come from: UVs, or object-space triplanar for "
         "meshes without UVs; always UVs; always triplanar; lapped patches along the surface's "
         "curvature field, computed once per mesh and cached next to the model (auto)",
         choice<TextureMapping>(&Material::mapping, {{"auto", TextureMapping::Auto},
                                                     {"uv", TextureMapping::Uv},
                                                     {"triplanar", TextureMapping::Triplanar},
                                                     {"field", TextureMapping::Field}})},
        {"tiling-unit", "size|unit",
         "what triplanar and field tiling counts against: the object's bounding size, or one "
         "object-space unit (size)",
         choice<TilingUnit>(&Material::tilingUnit,
                            {{"size", TilingUnit::ObjectSize}, {"unit", TilingUnit::ObjectUnit}})},
        {"outline-width", "PX", "silhouette outline width in pixels, >= 0; 0 = none (0)",
         number(&Material::outlineWidth, kNonNegative)},
        {"outline-color", "R,G,B", "outline colour (0,0,0)", color(&Material::outlineColor)},
    };
}

} // namespace hatch::render_cli
