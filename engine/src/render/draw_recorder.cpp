#include "render/draw_recorder.hpp"

#include <array>
#include <cstring>

namespace hatch::detail {

PassState passOf(const RenderTarget& target) {
    PassState pass;
    pass.extent = target.extent;
    pass.viewport = target.viewport;
    pass.scissor = target.scissor;
    pass.depthCompare = target.depthCompare;
    pass.depthWrite = target.depthWrite;
    return pass;
}

namespace {

/// What is bound, so each item binds only what differs from the one before.
class Bindings {
public:
    Bindings(const RecordContext& context, VkCommandBuffer cmd) : c_(context), cmd_(cmd) {}

    void pipeline(VkPipeline p) {
        if (p != pipeline_)
            c_.fn.vkCmdBindPipeline(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, p);
        pipeline_ = p;
    }
    void set(uint32_t index, VkDescriptorSet set) {
        VkDescriptorSet& bound = index == 1 ? tam_ : texture_;
        if (set != bound)
            c_.fn.vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, c_.layout, index,
                                          1, &set, 0, nullptr);
        bound = set;
    }
    /// Set 0 at the view's offset and the item's material record.
    void material(uint32_t offset) {
        if (offset == material_)
            return;
        const uint32_t offsets[2] = {c_.viewOffset, offset};
        c_.fn.vkCmdBindDescriptorSets(cmd_, VK_PIPELINE_BIND_POINT_GRAPHICS, c_.layout, 0, 1,
                                      &c_.frameSet, 2, offsets);
        material_ = offset;
    }
    void cull(VkCullModeFlags mode) {
        if (mode != cull_)
            c_.fn.vkCmdSetCullMode(cmd_, mode);
        cull_ = mode;
    }
    void draw(const PlannedItem& p) {
        c_.fn.vkCmdPushConstants(cmd_, c_.layout,
                                 VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                                 sizeof p.push, &p.push);
        const GpuMesh& mesh = *p.mesh;
        if (&mesh != mesh_) {
            const std::array<VkBuffer, 2> buffers{mesh.vertices.get(), mesh.skin.get()};
            const std::array<VkDeviceSize, 2> offsets{0, 0};
            c_.fn.vkCmdBindVertexBuffers(cmd_, 0, mesh.jointCount > 0 ? 2u : 1u, buffers.data(),
                                         offsets.data());
            if (mesh.patchCoords.get() !=
                VK_NULL_HANDLE) { // binding 2, read by the field-mapping variants
                const VkBuffer patchCoords = mesh.patchCoords.get();
                const VkDeviceSize zero = 0;
                c_.fn.vkCmdBindVertexBuffers(cmd_, 2, 1, &patchCoords, &zero);
            }
            if (mesh.colors.get() != VK_NULL_HANDLE) { // binding 3, read by the colour variants
                const VkBuffer colors = mesh.colors.get();
                const VkDeviceSize zero = 0;
                c_.fn.vkCmdBindVertexBuffers(cmd_, 3, 1, &colors, &zero);
            }
            c_.fn.vkCmdBindIndexBuffer(cmd_, mesh.indices.get(), 0, VK_INDEX_TYPE_UINT32);
            mesh_ = &mesh;
        }
        c_.fn.vkCmdDrawIndexed(cmd_, mesh.indexCount, 1, 0, 0, 0);
    }

private:
    const RecordContext& c_;
    VkCommandBuffer cmd_;
    VkPipeline pipeline_ = VK_NULL_HANDLE;
    VkDescriptorSet tam_ = VK_NULL_HANDLE, texture_ = VK_NULL_HANDLE;
    VkCullModeFlags cull_ = ~0u;
    uint32_t material_ = ~0u;
    const GpuMesh* mesh_ = nullptr;
};

} // namespace

void recordPass(const RecordContext& c, VkCommandBuffer cmd, const PassState& pass,
                bool depthPrepass, const DrawPlan& plan) {
    const vk::Dispatch& fn = c.fn;
    VkViewport viewport = pass.viewport;
    if (viewport.width == 0)
        viewport = {0, 0, float(pass.extent.width), float(pass.extent.height), 0, 1};
    VkRect2D scissor = pass.scissor;
    if (scissor.extent.width == 0)
        scissor = {{int32_t(viewport.x), int32_t(viewport.y)},
                   {uint32_t(viewport.width), uint32_t(viewport.height)}};
    fn.vkCmdSetViewport(cmd, 0, 1, &viewport);
    fn.vkCmdSetScissor(cmd, 0, 1, &scissor);
    Bindings bind(c, cmd); // binds set 0 with each item's material (Bindings::material)
    if (depthPrepass) {
        fn.vkCmdSetDepthCompareOp(cmd, pass.depthCompare);
        fn.vkCmdSetDepthWriteEnable(cmd, pass.depthWrite ? VK_TRUE : VK_FALSE);
        for (uint32_t i : plan.order) {
            const PlannedItem& p = plan.items[i];
            bind.pipeline(p.prepass);
            bind.material(p.materialOffset);
            if (p.cutout)
                bind.set(2, p.textureSet);
            bind.cull(p.cull);
            bind.draw(p);
        }
        // The prepass wrote the nearest depth: shade only that.
        fn.vkCmdSetDepthCompareOp(cmd, VK_COMPARE_OP_EQUAL);
        fn.vkCmdSetDepthWriteEnable(cmd, VK_FALSE);
    } else {
        fn.vkCmdSetDepthCompareOp(cmd, pass.depthCompare);
        fn.vkCmdSetDepthWriteEnable(cmd, pass.depthWrite ? VK_TRUE : VK_FALSE);
    }
    for (uint32_t i : plan.order) {
        const PlannedItem& p = plan.items[i];
        bind.pipeline(p.pipeline);
        bind.material(p.materialOffset);
        bind.set(1, p.tamSet);
        bind.set(2, p.textureSet);
        bind.cull(p.cull);
        bind.draw(p);
    }
    // Outlines after the surfaces: the hulls' back faces only pass the depth test around the
    // silhouettes.
    if (plan.anyOutline) {
        fn.vkCmdSetDepthCompareOp(cmd, pass.depthCompare);
        fn.vkCmdSetDepthWriteEnable(cmd, pass.depthWrite ? VK_TRUE : VK_FALSE);
        bind.cull(VK_CULL_MODE_FRONT_BIT);
        for (uint32_t i : plan.order)
            if (const PlannedItem& p = plan.items[i]; p.outline != VK_NULL_HANDLE) {
                bind.pipeline(p.outline);
                bind.material(p.materialOffset);
                if (p.cutout)
                    bind.set(2, p.textureSet);
                bind.draw(p);
            }
    }
}

void recordOwnPass(const RecordContext& c, VkCommandBuffer cmd, const RenderTarget& target,
                   bool depthPrepass, const DrawPlan& plan) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = target.color;
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = target.clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    std::memcpy(color.clearValue.color.float32, target.clearColor, sizeof target.clearColor);
    if (target.resolveColor != VK_NULL_HANDLE) {
        color.resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
        color.resolveImageView = target.resolveColor;
        color.resolveImageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    }
    VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    depth.imageView = target.depth;
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = target.clearDepth ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {target.clearDepthValue, 0};
    VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
    rendering.renderArea = {{0, 0}, target.extent};
    rendering.layerCount = 1;
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachments = &color;
    rendering.pDepthAttachment = &depth;
    c.fn.vkCmdBeginRendering(cmd, &rendering);
    recordPass(c, cmd, passOf(target), depthPrepass, plan);
    c.fn.vkCmdEndRendering(cmd);
}

} // namespace hatch::detail
