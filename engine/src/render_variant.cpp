#include "render_variant.hpp"

namespace hatch::detail {

SpecializationValues specializationValues(const PipelineVariant& variant) {
    return {uint32_t(variant.path), variant.boxBlend ? VK_TRUE : VK_FALSE,
            variant.triplanar ? VK_TRUE : VK_FALSE, uint32_t(variant.surface),
            variant.lodBias ? VK_TRUE : VK_FALSE};
}

PipelineVariant chooseVariant(const Shading& shading, bool meshHasUvs, bool itemHasTexture,
                              uint32_t tamMipLevels) {
    PipelineVariant v;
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
    // A surface texture needs the mesh's UVs.
    v.surface = itemHasTexture && meshHasUvs ? shading.surface : SurfaceTexture::Off;
    if (v.path == ShadingPath::Phong && v.surface == SurfaceTexture::Hatched)
        v.surface = SurfaceTexture::AsIs; // Phong shows the texture as albedo either way
    return v;
}

} // namespace hatch::detail
