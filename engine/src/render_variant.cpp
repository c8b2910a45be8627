#include "render_variant.hpp"

namespace hatch::detail {

SpecializationValues specializationValues(const PipelineVariant& variant) {
    return {uint32_t(variant.path),
            variant.boxBlend ? VK_TRUE : VK_FALSE,
            variant.triplanar ? VK_TRUE : VK_FALSE,
            uint32_t(variant.surface),
            variant.lodBias ? VK_TRUE : VK_FALSE,
            variant.directionalLights,
            variant.pointLights,
            variant.spotLights,
            variant.specular ? VK_TRUE : VK_FALSE,
            variant.lightColors ? VK_TRUE : VK_FALSE};
}

PipelineVariant chooseVariant(const Shading& shading, std::span<const Light> lights,
                              const ItemTraits& traits, uint32_t tamMipLevels) {
    const bool meshHasUvs = traits.meshHasUvs, itemHasTexture = traits.itemHasTexture;
    PipelineVariant v;
    for (const Light& light : lights) {
        if (light.type == LightType::Directional)
            ++v.directionalLights;
        else if (light.type == LightType::Point)
            ++v.pointLights;
        else
            ++v.spotLights;
    }
    if (shading.plainPhong)
        v.path = ShadingPath::Phong;
    else if (shading.tone == ToneEvaluation::PerVertex)
        v.path = ShadingPath::PerVertex;
    else if (shading.tone == ToneEvaluation::Filtered)
        v.path = ShadingPath::Filtered;
    else
        v.path = ShadingPath::PerFragment;
    // The shader's box weight is clamp(lod - boxFilterLevel + 0.5, 0, 1) with lod at most
    // (mips - 1) + lodBias, so it can only be non-zero below this bound.
    v.boxBlend = !shading.plainPhong &&
                 shading.boxFilterLevel < float(tamMipLevels) - 0.5f + shading.lodBias;
    v.triplanar = !shading.plainPhong && (shading.mapping == TextureMapping::Triplanar ||
                                          (shading.mapping == TextureMapping::Auto && !meshHasUvs));
    v.lodBias = !shading.plainPhong && shading.lodBias != 0.0f;
    v.afterDepthPrepass = shading.depthPrepass;
    v.specular = shading.specularStrength != 0.0f &&
                 (shading.plainPhong || shading.lookup != LookupSource::Diffuse);
    v.lightColors = !shading.plainPhong && shading.showLightColors;
    v.skinned = traits.meshIsSkinned;
    // A surface texture needs the mesh's UVs.
    v.surface = itemHasTexture && meshHasUvs ? shading.surface : SurfaceTexture::Off;
    if (v.path == ShadingPath::Phong && v.surface == SurfaceTexture::Hatched)
        v.surface = SurfaceTexture::AsIs; // Phong shows the texture as albedo either way
    return v;
}

} // namespace hatch::detail
