#include "hatch/vk/one_shot.hpp"

namespace hatch::vk {

Result<OneShot> OneShot::create(const DeviceRef& d, VkQueue queue, uint32_t family) {
    OneShot s;
    s.device_ = d;
    s.queue_ = queue;
    VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool.queueFamilyIndex = family;
    VkCommandPool rawPool = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateCommandPool(d.device, &pool, d.allocator, &rawPool);
        r != VK_SUCCESS)
        return vkError("vkCreateCommandPool", r);
    s.pool_ = Unique<VkCommandPool>(d, rawPool);
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = rawPool;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    if (VkResult r = d.fn->vkAllocateCommandBuffers(d.device, &alloc, &s.cmd_); r != VK_SUCCESS)
        return vkError("vkAllocateCommandBuffers", r);
    VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence rawFence = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateFence(d.device, &fence, d.allocator, &rawFence); r != VK_SUCCESS)
        return vkError("vkCreateFence", r);
    s.fence_ = Unique<VkFence>(d, rawFence);
    return s;
}

Result<VkCommandBuffer> OneShot::begin() {
    if (VkResult r = device_.fn->vkResetCommandBuffer(cmd_, 0); r != VK_SUCCESS)
        return vkError("vkResetCommandBuffer", r);
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = device_.fn->vkBeginCommandBuffer(cmd_, &info); r != VK_SUCCESS)
        return vkError("vkBeginCommandBuffer", r);
    return cmd_;
}

Result<void> OneShot::submitAndWait() {
    const Dispatch& fn = *device_.fn;
    if (VkResult r = fn.vkEndCommandBuffer(cmd_); r != VK_SUCCESS)
        return vkError("vkEndCommandBuffer", r);
    VkFence fence = fence_.get();
    if (VkResult r = fn.vkResetFences(device_.device, 1, &fence); r != VK_SUCCESS)
        return vkError("vkResetFences", r);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    if (VkResult r = fn.vkQueueSubmit(queue_, 1, &submit, fence); r != VK_SUCCESS)
        return vkError("vkQueueSubmit", r);
    if (VkResult r = fn.vkWaitForFences(device_.device, 1, &fence, VK_TRUE, UINT64_MAX);
        r != VK_SUCCESS)
        return vkError("vkWaitForFences", r);
    return {};
}

void computeBarrier(const Dispatch& fn, VkCommandBuffer cmd) {
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask =
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask =
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_SHADER_READ_BIT | VK_ACCESS_2_SHADER_WRITE_BIT |
                            VK_ACCESS_2_TRANSFER_READ_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    fn.vkCmdPipelineBarrier2(cmd, &dep);
}

void hostReadBarrier(const Dispatch& fn, VkCommandBuffer cmd) {
    VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    barrier.srcStageMask =
        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_SHADER_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    fn.vkCmdPipelineBarrier2(cmd, &dep);
}

} // namespace hatch::vk
