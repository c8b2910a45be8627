#include "render/draw_plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <tuple>

namespace hatch::detail {

namespace {

/// Checks an item's joint palette against its mesh (jointCount 0: rigid).
Result<void> checkPalette(const DrawItem& item, uint32_t jointCount) {
    const std::string mesh = "mesh id " + std::to_string(item.mesh);
    if (jointCount == 0) {
        if (!item.joints.empty())
            return makeError("draw: joint matrices given for the rigid " + mesh);
        return {};
    }
    if (item.joints.size() != size_t(jointCount) * 16)
        return makeError("draw: skinned " + mesh + " needs " + std::to_string(jointCount) +
                         " joint matrices (" + std::to_string(jointCount * 16) + " floats), got " +
                         std::to_string(item.joints.size()) + " floats");
    if (!std::all_of(item.joints.begin(), item.joints.end(),
                     [](float x) { return std::isfinite(x); }))
        return makeError("draw: the joint matrices of " + mesh + " are not all finite");
    return {};
}

Result<const TamImages*> materialTam(const PlanResources& r, const Material& m, uint32_t index) {
    if (!m.hatching)
        return &r.whiteTam;
    const TamImages* tam = r.tams.find(m.tam);
    if (!tam)
        return makeError(ErrorCode::NotFound, "draw: material " + std::to_string(index) +
                                                  " uses TAM id " + std::to_string(m.tam) +
                                                  ", which does not exist (never created, or "
                                                  "destroyed)");
    if (m.tone == ToneEvaluation::PerVertex && tam->shape.tones > 16)
        return makeError(ErrorCode::Unsupported,
                         "draw: material " + std::to_string(index) +
                             ": per-vertex tone blends at most 16 tones; TAM id " +
                             std::to_string(m.tam) + " has " + std::to_string(tam->shape.tones));
    return tam;
}

/// What the tiling is multiplied by for the shaders: 1 for UV mapping and per-unit tiling;
/// for object-space coordinates (triplanar and field, as the chosen variant maps them)
/// counted across the mesh's bounding size, 1 / that size.
float tilingUnitScale(const Material& m, const GpuMesh& mesh, bool objectSpace) {
    if (!objectSpace || m.tilingUnit == TilingUnit::ObjectUnit)
        return 1.0f;
    return 1.0f / mesh.boundingSize;
}

} // namespace

Result<void> planDraw(const PlanResources& r, const FrameParams& frame,
                      std::span<const DrawItem> items, DrawPlan& plan) {
    plan.items.clear();
    plan.materials.assign(frame.materials.size(), MaterialRecord{});
    plan.joints = 0;
    plan.anyOutline = false;
    const LightCounts lights = countLights(frame.lights);
    std::vector<MaterialUseSlot>& uses = plan.uses;
    uses.assign(frame.materials.size(), MaterialUseSlot{});
    for (uint32_t i = 0; i < items.size(); ++i) {
        const DrawItem& item = items[i];
        const GpuMesh* mesh = r.meshes.find(item.mesh);
        if (!mesh)
            return makeError(ErrorCode::NotFound, "draw: unknown mesh id " +
                                                      std::to_string(item.mesh) +
                                                      " (never uploaded, or destroyed)");
        if (item.texture != kNoTexture && !r.textures.contains(item.texture))
            return makeError(ErrorCode::NotFound, "draw: unknown texture id " +
                                                      std::to_string(item.texture) +
                                                      " (never uploaded, or destroyed)");
        if (item.material >= frame.materials.size())
            return makeError("draw: item " + std::to_string(i) + " uses material " +
                             std::to_string(item.material) + " of " +
                             std::to_string(frame.materials.size()) + " given");
        const Material& material = frame.materials[item.material];
        MaterialUseSlot& use = uses[item.material];
        if (!use.ready) {
            auto tam = materialTam(r, material, item.material);
            if (!tam)
                return tam.error();
            auto record = packMaterial(material, (*tam)->shape, item.material);
            if (!record)
                return record.error();
            plan.materials[item.material] = *record;
            use.tam = *tam;
            use.boxFirstMip = boxFilterFirstMip(material, use.tam->shape.size);
            use.ready = true;
        }
        if (material.mapping == TextureMapping::Uv && !mesh->hasUvs && material.hatching)
            return makeError("draw: item " + std::to_string(i) + ": material " +
                             std::to_string(item.material) + " maps the TAM by UVs, but mesh id " +
                             std::to_string(item.mesh) +
                             " has none (use TextureMapping::Auto or Triplanar)");
        const bool hasPatchCoords = mesh->patchCoords.get() != VK_NULL_HANDLE;
        if (material.mapping == TextureMapping::Field && !hasPatchCoords && material.hatching)
            return makeError("draw: item " + std::to_string(i) + ": material " +
                             std::to_string(item.material) +
                             " maps the TAM along the surface's field, but mesh id " +
                             std::to_string(item.mesh) +
                             " has no patch coordinates (MeshData::patchCoords; compute them "
                             "with hatch::form::buildStrokeMapping)");
        const bool skinned = mesh->jointCount > 0;
        if (auto palette = checkPalette(item, mesh->jointCount); !palette)
            return palette.error();
        const ItemTraits traits{
            mesh->hasUvs,   skinned,          item.texture != kNoTexture,
            hasPatchCoords, mesh->uvsFitAuto, mesh->colors.get() != VK_NULL_HANDLE};
        VkPipeline& pipeline = use.pipelines[traits.index()];
        if (pipeline == VK_NULL_HANDLE) {
            const PipelineVariant variant =
                chooseVariant(material, lights, traits, use.tam->shape.mipLevels, use.boxFirstMip);
            auto compiled = r.pipelines.hatch(variant, true);
            if (!compiled)
                return compiled.error();
            pipeline = *compiled;
            use.surfaceOn[traits.index()] =
                variant.surface != SurfaceTexture::Off || variant.cutout;
            use.objectSpace[traits.index()] = variant.triplanar || variant.field;
            use.cutout[traits.index()] = variant.cutout;
        }
        auto push = packDraw(item, material.tiling,
                             tilingUnitScale(material, *mesh, use.objectSpace[traits.index()]));
        if (!push)
            return push.error();
        push->normalMatrix[7] = float(plan.joints); // relative to the view's first joint
        plan.joints += mesh->jointCount;
        PlannedItem p;
        p.pipeline = pipeline;
        p.tamSet = use.tam->set.set;
        const TextureId texture = use.surfaceOn[traits.index()] ? item.texture : kNoTexture;
        p.textureSet = r.textures.set(texture);
        p.cutout = use.cutout[traits.index()];
        p.cull = material.doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
        p.mesh = mesh;
        p.item = i;
        p.material = item.material;
        p.push = *push;
        if (material.outlineWidth > 0) {
            auto outline = r.pipelines.outline(skinned, p.cutout);
            if (!outline)
                return outline.error();
            p.outline = *outline;
            plan.anyOutline = true;
        }
        if (frame.depthPrepass) {
            auto prepass = r.pipelines.prepass(skinned, p.cutout);
            if (!prepass)
                return prepass.error();
            p.prepass = *prepass;
        }
        plan.items.push_back(p);
    }
    plan.order.resize(plan.items.size());
    for (uint32_t i = 0; i < plan.order.size(); ++i)
        plan.order[i] = i;
    const std::vector<PlannedItem>& planned = plan.items;
    std::sort(plan.order.begin(), plan.order.end(), [&planned](uint32_t x, uint32_t y) {
        const PlannedItem &a = planned[x], &b = planned[y];
        return std::tie(a.pipeline, a.tamSet, a.material, a.textureSet, a.cull, a.mesh, x) <
               std::tie(b.pipeline, b.tamSet, b.material, b.textureSet, b.cull, b.mesh, y);
    });
    return {};
}

Result<void> preparePipelines(const PlanResources& r, std::span<const Material> materials,
                              std::span<const Light> lights, bool depthPrepass, bool skinnedToo,
                              bool colorsToo) {
    if (lights.size() > kMaxLights)
        return makeError("prepare: " + std::to_string(lights.size()) + " lights given; at most " +
                         std::to_string(kMaxLights) + " are supported");
    if (!std::all_of(lights.begin(), lights.end(), knownLightType))
        return makeError("prepare: a light has an unknown type");
    const LightCounts counts = countLights(lights);
    for (uint32_t i = 0; i < materials.size(); ++i) {
        const Material& m = materials[i];
        auto tam = materialTam(r, m, i);
        if (!tam)
            return tam.error();
        if (auto record = packMaterial(m, (*tam)->shape, i); !record)
            return record.error();
        const float boxFirstMip = boxFilterFirstMip(m, (*tam)->shape.size);
        for (bool skinned : {false, true}) {
            if (skinned && !skinnedToo)
                break;
            for (bool hasUvs : {true, false})
                for (bool hasTexture : {false, true})
                    for (bool hasPatchCoords : {false, true})
                        for (bool uvsFitAuto : {true, false})
                            for (bool hasColors : {false, true}) {
                                if (hasColors && !colorsToo)
                                    continue;
                                if (hasPatchCoords && m.mapping != TextureMapping::Field)
                                    continue; // the same variants as without
                                // Only Auto on a mesh with UVs tells the two apart.
                                if (!uvsFitAuto && !(hasUvs && m.mapping == TextureMapping::Auto))
                                    continue;
                                const ItemTraits traits{hasUvs,         skinned,    hasTexture,
                                                        hasPatchCoords, uvsFitAuto, hasColors};
                                const PipelineVariant v = chooseVariant(
                                    m, counts, traits, (*tam)->shape.mipLevels, boxFirstMip);
                                if (auto p = r.pipelines.hatch(v, false); !p)
                                    return p.error();
                            }
            // A cutout material cuts items with a texture on a mesh with UVs, not the others.
            for (bool cutout : {false, true}) {
                if (cutout && !(m.alphaCutoff > 0.0f))
                    break;
                if (m.outlineWidth > 0)
                    if (auto p = r.pipelines.outline(skinned, cutout); !p)
                        return p.error();
                if (depthPrepass)
                    if (auto p = r.pipelines.prepass(skinned, cutout); !p)
                        return p.error();
            }
        }
    }
    return {};
}

} // namespace hatch::detail
