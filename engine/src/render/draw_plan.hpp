// DrawPlan: what one draw() records, worked out and checked before anything is recorded, so an
// error never leaves a half-recorded pass in the caller's command buffer. Items are sorted by
// pipeline, TAM and texture, so switching state between them is rare.
#pragma once

#include "render/pipeline_set.hpp"
#include "render/uniforms.hpp"
#include "resources/gpu_mesh.hpp"
#include "resources/id_table.hpp"
#include "resources/surface_textures.hpp"
#include "resources/tam_images.hpp"

#include <array>
#include <vector>

namespace hatch::detail {

/// A material as one draw uses it: checked and packed once, its pipelines and surface choice by
/// item traits.
struct MaterialUseSlot {
    bool ready = false;
    const TamImages* tam = nullptr;
    float boxFirstMip = 0;
    std::array<VkPipeline, kItemTraitCombinations> pipelines{}; ///< by ItemTraits::index()
    std::array<bool, kItemTraitCombinations> surfaceOn{};       ///< the variant samples the texture
    /// The variant maps the TAM by object-space coordinates (triplanar or field).
    std::array<bool, kItemTraitCombinations> objectSpace{};
    /// The variant is a cutout: the outline and the prepass discard by the texture's alpha too.
    std::array<bool, kItemTraitCombinations> cutout{};
};

struct PlannedItem {
    VkPipeline pipeline = VK_NULL_HANDLE;
    VkPipeline outline = VK_NULL_HANDLE; ///< VK_NULL_HANDLE without an outline
    VkPipeline prepass = VK_NULL_HANDLE; ///< VK_NULL_HANDLE without a depth prepass
    VkDescriptorSet tamSet = VK_NULL_HANDLE;
    VkDescriptorSet textureSet = VK_NULL_HANDLE; ///< also read by cutout outlines and prepasses
    bool cutout = false; ///< the outline and prepass pipelines read textureSet
    VkCullModeFlags cull = VK_CULL_MODE_BACK_BIT;
    const GpuMesh* mesh = nullptr;
    uint32_t item = 0;           ///< index into the draw's items (joint palettes)
    uint32_t material = 0;       ///< the draw's material index
    uint32_t materialOffset = 0; ///< dynamic offset of its record (set by the renderer)
    DrawPush push;               ///< the joint offset relative to the view's first joint
};

/// What a draw plan reads.
struct PlanResources {
    const IdTable<GpuMesh>& meshes;
    const IdTable<TamImages>& tams;
    const TamImages& whiteTam; ///< bound for items without hatching
    const SurfaceTextures& textures;
    PipelineSet& pipelines;
};

struct DrawPlan {
    std::vector<PlannedItem> items; ///< in the draw's item order
    std::vector<uint32_t> order;    ///< recording order: indices into `items`
    /// One record per FrameParams::materials entry (zero for materials no item uses).
    std::vector<MaterialRecord> materials;
    uint32_t joints = 0; ///< joint matrices of the skinned items, packed in item order
    bool anyOutline = false;
    std::vector<MaterialUseSlot> uses; ///< per material, reused across draws
};

/// Fills `plan` (reusing its storage) for `items` under `frame`.
Result<void> planDraw(const PlanResources& resources, const FrameParams& frame,
                      std::span<const DrawItem> items, DrawPlan& plan);

/// Compiles what `materials` under `lights` need for every kind of mesh (Renderer::prepare);
/// the skinned and the vertex-colour variants only when asked for.
Result<void> preparePipelines(const PlanResources& resources, std::span<const Material> materials,
                              std::span<const Light> lights, bool depthPrepass, bool skinnedToo,
                              bool colorsToo);

} // namespace hatch::detail
