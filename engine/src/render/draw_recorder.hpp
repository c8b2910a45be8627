// Recording a planned draw: into a dynamic-rendering pass the renderer begins itself, or into
// the host's pass. Sets the dynamic state (viewport, scissor, depth compare op and writes,
// cull mode), binds only what changes between items.
#pragma once

#include "render/draw_plan.hpp"

namespace hatch::detail {

struct RecordContext {
    const vk::Dispatch& fn;
    VkPipelineLayout layout;
    VkDescriptorSet frameSet;
    uint32_t viewOffset; ///< dynamic offset of the view's uniforms (the items' materials have
                         ///< their own, PlannedItem::materialOffset)
};

/// The pass state of a self-begun pass on `target`.
PassState passOf(const RenderTarget& target);

/// Records the plan's prepass (when `depthPrepass`), surfaces and outlines into a pass that is
/// already begun.
void recordPass(const RecordContext& context, VkCommandBuffer cmd, const PassState& pass,
                bool depthPrepass, const DrawPlan& plan);

/// Begins a pass on `target`, records the plan and ends the pass.
void recordOwnPass(const RecordContext& context, VkCommandBuffer cmd, const RenderTarget& target,
                   bool depthPrepass, const DrawPlan& plan);

} // namespace hatch::detail
