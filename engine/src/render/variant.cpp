#include "render/variant.hpp"

#include <bit>

namespace hatch::detail {

LightCounts countLights(std::span<const Light> lights) {
    LightCounts c;
    for (const Light& light : lights) {
        if (light.type == LightType::Directional)
            ++c.directional;
        else if (light.type == LightType::Point)
            ++c.point;
        else
            ++c.spot;
    }
    return c;
}

SpecializationValues specializationValues(const PipelineVariant& variant) {
    return {uint32_t(variant.path),
            variant.boxBlend ? VK_TRUE : VK_FALSE,
            variant.triplanar ? VK_TRUE : VK_FALSE,
            uint32_t(variant.surface),
            variant.lodBias ? VK_TRUE : VK_FALSE,
            variant.lights.directional,
            variant.lights.point,
            variant.lights.spot,
            variant.specular ? VK_TRUE : VK_FALSE,
            variant.lightColors ? VK_TRUE : VK_FALSE,
            variant.field ? VK_TRUE : VK_FALSE,
            variant.cutout ? VK_TRUE : VK_FALSE};
}

float boxFilterFirstMip(const Material& material, uint32_t finestSize) {
    if (material.boxFilterCellSize == 0 || finestSize == 0)
        return 1e6f;
    return float(std::countr_zero(finestSize) - std::countr_zero(material.boxFilterCellSize));
}

PipelineVariant chooseVariant(const Material& m, const LightCounts& lights,
                              const ItemTraits& traits, uint32_t tamMipLevels, float boxFirstMip) {
    PipelineVariant v;
    v.lights = lights;
    const bool hatching = m.hatching;
    // A surface texture needs the mesh's UVs.
    v.surface = traits.itemHasTexture && traits.meshHasUvs ? m.surface : SurfaceTexture::Off;
    if (!hatching)
        v.path = ShadingPath::NoHatch;
    else if (m.tone == ToneEvaluation::PerVertex)
        // A hatched surface texture varies inside faces, so its lookup cannot be blended from
        // the vertices' weights: such items interpolate the lookup instead.
        v.path = v.surface == SurfaceTexture::Hatched ? ShadingPath::InterpolatedLookup
                                                      : ShadingPath::PerVertex;
    else if (m.tone == ToneEvaluation::Filtered)
        v.path = ShadingPath::Filtered;
    else if (m.tone == ToneEvaluation::InterpolatedLookup)
        v.path = ShadingPath::InterpolatedLookup;
    else
        v.path = ShadingPath::PerFragment;
    // The box weight can only be non-zero where the LOD (at most (mips - 1) + lodBias)
    // reaches a crossfade that starts one level above the first replaced mip.
    v.boxBlend = hatching && boxFirstMip - 1.0f < float(tamMipLevels) - 1.0f + m.lodBias;
    v.triplanar =
        hatching &&
        (m.mapping == TextureMapping::Triplanar ||
         (m.mapping == TextureMapping::Auto && (!traits.meshHasUvs || !traits.meshUvsFitAuto)));
    // Field mapping needs the mesh's patch coordinates (draw() refuses it otherwise; prepare()
    // asks for meshes without them too and gets the plain variant).
    v.field = hatching && m.mapping == TextureMapping::Field && traits.meshHasPatchCoords;
    v.lodBias = hatching && m.lodBias != 0.0f;
    v.specular = m.specularStrength != 0.0f && m.lookup != LookupSource::Diffuse;
    v.lightColors = m.showLightColors;
    v.skinned = traits.meshIsSkinned;
    v.cutout = m.alphaCutoff > 0.0f && traits.itemHasTexture && traits.meshHasUvs;
    v.vertexColors = traits.meshHasColors;
    return v;
}

} // namespace hatch::detail
