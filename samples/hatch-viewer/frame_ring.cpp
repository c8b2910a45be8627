#include "frame_ring.hpp"

#include "viewer_error.hpp"

namespace hatch::viewer {

FrameRing::FrameRing(const Device& device) : device_(device) {
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = device.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    check(vkCreateCommandPool(device.get(), &poolInfo, nullptr, &pool), "vkCreateCommandPool");
    pool_ = {device.get(), pool, vkDestroyCommandPool};

    slots_.resize(kFramesInFlight);
    for (FrameSlot& slot : slots_) {
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        check(vkAllocateCommandBuffers(device.get(), &alloc, &slot.cmd),
              "vkAllocateCommandBuffers");
        VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        VkFence fence = VK_NULL_HANDLE;
        check(vkCreateFence(device.get(), &fenceInfo, nullptr, &fence), "vkCreateFence");
        slot.fence = {device.get(), fence, vkDestroyFence};
        VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore = VK_NULL_HANDLE;
        check(vkCreateSemaphore(device.get(), &semInfo, nullptr, &semaphore), "vkCreateSemaphore");
        slot.imageAcquired = {device.get(), semaphore, vkDestroySemaphore};
    }
}

FrameRing::~FrameRing() {
    for (FrameSlot& slot : slots_)
        if (slot.pending) {
            const VkFence fence = slot.fence.get();
            vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX);
        }
}

FrameSlot& FrameRing::wait(uint64_t frame) {
    FrameSlot& slot = slots_[slotIndex(frame)];
    if (slot.pending) {
        const VkFence fence = slot.fence.get();
        check(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
        check(vkResetFences(device_.get(), 1, &fence), "vkResetFences");
        slot.pending = false;
    }
    return slot;
}

void FrameRing::waitAll() {
    for (uint64_t i = 0; i < slots_.size(); ++i)
        wait(i);
}

void FrameRing::begin(FrameSlot& slot) const {
    check(vkResetCommandBuffer(slot.cmd, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(vkBeginCommandBuffer(slot.cmd, &info), "vkBeginCommandBuffer");
}

void FrameRing::submit(FrameSlot& slot, VkSemaphore acquired, VkSemaphore finished) const {
    check(vkEndCommandBuffer(slot.cmd), "vkEndCommandBuffer");
    VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    wait.semaphore = acquired;
    wait.stageMask = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    VkSemaphoreSubmitInfo signal{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
    signal.semaphore = finished;
    signal.stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
    VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd.commandBuffer = slot.cmd;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.waitSemaphoreInfoCount = 1;
    info.pWaitSemaphoreInfos = &wait;
    info.commandBufferInfoCount = 1;
    info.pCommandBufferInfos = &cmd;
    info.signalSemaphoreInfoCount = 1;
    info.pSignalSemaphoreInfos = &signal;
    check(vkQueueSubmit2(device_.queue(), 1, &info, slot.fence.get()), "vkQueueSubmit2");
    slot.pending = true;
}

void FrameRing::submitAndWait(FrameSlot& slot) const {
    check(vkEndCommandBuffer(slot.cmd), "vkEndCommandBuffer");
    VkCommandBufferSubmitInfo cmd{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmd.commandBuffer = slot.cmd;
    VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    info.commandBufferInfoCount = 1;
    info.pCommandBufferInfos = &cmd;
    const VkFence fence = slot.fence.get();
    check(vkQueueSubmit2(device_.queue(), 1, &info, fence), "vkQueueSubmit2");
    check(vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX), "vkWaitForFences");
    check(vkResetFences(device_.get(), 1, &fence), "vkResetFences");
}

} // namespace hatch::viewer
