#include "render/frame_slots.hpp"

#include <algorithm>
#include <array>
#include <cstring>
#include <string>

namespace hatch::detail {

namespace {

VkDeviceSize alignUp(VkDeviceSize value, VkDeviceSize alignment) {
    return (value + alignment - 1) / alignment * alignment;
}

} // namespace

Result<FrameSlots> FrameSlots::create(const vk::MemoryContext& memory,
                                      const VkPhysicalDeviceLimits& limits,
                                      const RendererDesc& desc, VkDescriptorSetLayout setLayout) {
    FrameSlots f;
    f.desc_ = desc;
    const VkDeviceSize uniformAlign =
        std::max<VkDeviceSize>(limits.minUniformBufferOffsetAlignment, 16);
    f.viewStride_ = alignUp(sizeof(ViewUniforms), uniformAlign);
    f.viewSlotStride_ = f.viewStride_ * desc.maxViewsPerFrame;
    // One uniform block per material record, bound at a dynamic offset per item: uniform
    // loads are scalar where storage-buffer loads can be per lane (CPU devices).
    f.materialStride_ = alignUp(sizeof(MaterialRecord), uniformAlign);
    f.materialSlotStride_ = f.materialStride_ * desc.maxMaterialsPerFrame;
    auto views = vk::Buffer::create(memory, f.viewSlotStride_ * desc.framesInFlight,
                                    VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload);
    if (!views)
        return views.error();
    f.views_ = std::move(*views);
    auto materials = vk::Buffer::create(memory, f.materialSlotStride_ * desc.framesInFlight,
                                        VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::Upload);
    if (!materials)
        return materials.error();
    f.materials_ = std::move(*materials);
    auto joints = JointPalettes::create(memory, desc.framesInFlight, desc.maxJointsPerFrame,
                                        limits.minStorageBufferOffsetAlignment);
    if (!joints)
        return joints.error();
    f.joints_ = std::move(*joints);

    const vk::DeviceRef& d = memory.device;
    const std::array<VkDescriptorPoolSize, 2> sizes{{
        {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 2 * desc.framesInFlight},
        {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, desc.framesInFlight},
    }};
    VkDescriptorPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    poolInfo.maxSets = desc.framesInFlight;
    poolInfo.poolSizeCount = uint32_t(sizes.size());
    poolInfo.pPoolSizes = sizes.data();
    VkDescriptorPool pool = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateDescriptorPool(d.device, &poolInfo, d.allocator, &pool);
        r != VK_SUCCESS)
        return vk::vkError("vkCreateDescriptorPool (frame slots)", r);
    f.pool_ = vk::Unique<VkDescriptorPool>(d, pool);
    std::vector<VkDescriptorSetLayout> layouts(desc.framesInFlight, setLayout);
    f.sets_.resize(desc.framesInFlight);
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = pool;
    alloc.descriptorSetCount = desc.framesInFlight;
    alloc.pSetLayouts = layouts.data();
    if (VkResult r = d.fn->vkAllocateDescriptorSets(d.device, &alloc, f.sets_.data());
        r != VK_SUCCESS)
        return vk::vkError("vkAllocateDescriptorSets (frame slots)", r);
    for (uint32_t i = 0; i < desc.framesInFlight; ++i) {
        const std::array<VkDescriptorBufferInfo, 3> buffers{{
            {f.views_.get(), f.viewSlotStride_ * i, sizeof(ViewUniforms)},
            {f.materials_.get(), f.materialSlotStride_ * i, sizeof(MaterialRecord)},
            f.joints_.slotRange(i),
        }};
        std::array<VkWriteDescriptorSet, 3> writes{};
        for (uint32_t b = 0; b < 3; ++b) {
            writes[b] = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
            writes[b].dstSet = f.sets_[i];
            writes[b].dstBinding = b;
            writes[b].descriptorCount = 1;
            writes[b].descriptorType = b < 2 ? VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC
                                             : VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
            writes[b].pBufferInfo = &buffers[b];
        }
        d.fn->vkUpdateDescriptorSets(d.device, uint32_t(writes.size()), writes.data(), 0, nullptr);
    }
    return f;
}

Result<ViewPlacement> FrameSlots::place(uint64_t frameIndex, uint32_t materials,
                                        uint32_t joints) const {
    if (anyFrame_ && frameIndex < frame_)
        return makeError(ErrorCode::InvalidArgument,
                         "draw: frameIndex " + std::to_string(frameIndex) + " goes back (frame " +
                             std::to_string(frame_) + " was recorded already)");
    ViewPlacement p;
    p.slot = uint32_t(frameIndex % desc_.framesInFlight);
    p.newFrame = !anyFrame_ || frameIndex != frame_;
    const uint32_t views = p.newFrame ? 0 : viewsUsed_;
    p.view = views;
    p.firstMaterial = p.newFrame ? 0 : materialsUsed_;
    p.firstJoint = p.newFrame ? 0 : jointsUsed_;
    if (views >= desc_.maxViewsPerFrame)
        return makeError(ErrorCode::InvalidState, "draw: frame " + std::to_string(frameIndex) +
                                                      " already has " + std::to_string(views) +
                                                      " views (RendererDesc::maxViewsPerFrame)");
    if (uint64_t(p.firstMaterial) + materials > desc_.maxMaterialsPerFrame)
        return makeError("draw: the frame's views pass more than " +
                         std::to_string(desc_.maxMaterialsPerFrame) +
                         " materials (RendererDesc::maxMaterialsPerFrame)");
    if (uint64_t(p.firstJoint) + joints > joints_.capacity())
        return makeError("draw: the frame's skinned items need more than " +
                         std::to_string(joints_.capacity()) +
                         " joint matrices (RendererDesc::maxJointsPerFrame)");
    return p;
}

void FrameSlots::commit(uint64_t frameIndex, const ViewPlacement& p, const ViewUniforms& view,
                        uint32_t materials, uint32_t joints) {
    std::memcpy(static_cast<uint8_t*>(views_.mapped()) + viewSlotStride_ * p.slot +
                    viewStride_ * p.view,
                &view, sizeof view);
    frame_ = frameIndex;
    anyFrame_ = true;
    viewsUsed_ = p.view + 1;
    materialsUsed_ = p.firstMaterial + materials;
    jointsUsed_ = p.firstJoint + joints;
}

void FrameSlots::writeMaterial(uint32_t slot, uint32_t index, const MaterialRecord& record) {
    std::memcpy(static_cast<uint8_t*>(materials_.mapped()) + materialSlotStride_ * slot +
                    materialStride_ * index,
                &record, sizeof record);
}

void FrameSlots::flush() const {
    views_.flush();
    materials_.flush();
    joints_.flush();
}

} // namespace hatch::detail
