#include "frame_ring.hpp"

#include "color_format.hpp"
#include "host_error.hpp"

#include <cstdint>

namespace host {

namespace {

FrameSlot createSlot(const HostDevice& device, const FrameSetup& setup, VkCommandPool pool) {
    const VulkanApi& api = device.api();
    FrameSlot slot;
    slot.color = createImage(device, setup.extent, setup.colorFormat,
                             VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                             VK_IMAGE_ASPECT_COLOR_BIT);
    slot.depth =
        createImage(device, setup.extent, setup.depthFormat,
                    VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    slot.readback =
        createReadbackBuffer(device, VkDeviceSize(setup.extent.width) * setup.extent.height *
                                         bytesPerPixel(setup.colorFormat));

    VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    allocate.commandPool = pool;
    allocate.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    allocate.commandBufferCount = 1;
    check(api.vkAllocateCommandBuffers(device.get(), &allocate, &slot.cmd),
          "vkAllocateCommandBuffers");

    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    VkFence fence = VK_NULL_HANDLE;
    check(api.vkCreateFence(device.get(), &fenceInfo, nullptr, &fence), "vkCreateFence");
    slot.fence = DeviceObject<VkFence>(device.get(), fence, api.vkDestroyFence);
    return slot;
}

} // namespace

FrameRing::FrameRing(const HostDevice& device, const FrameSetup& setup)
    : device_(device), setup_(setup) {
    const VulkanApi& api = device.api();
    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = device.queueFamily();
    VkCommandPool pool = VK_NULL_HANDLE;
    check(api.vkCreateCommandPool(device.get(), &poolInfo, nullptr, &pool), "vkCreateCommandPool");
    pool_ = DeviceObject<VkCommandPool>(device.get(), pool, api.vkDestroyCommandPool);
    for (uint32_t i = 0; i < setup.framesInFlight; ++i)
        slots_.push_back(createSlot(device, setup, pool));
}

FrameRing::~FrameRing() {
    // No throwing here: a failed wait (device lost) leaves nothing better to do than the
    // device's own wait-idle in ~HostDevice.
    for (FrameSlot& slot : slots_) {
        const VkFence fence = slot.fence.get();
        if (slot.pending)
            device_.api().vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX);
    }
}

void FrameRing::wait(FrameSlot& slot) {
    if (!slot.pending)
        return;
    const VkFence fence = slot.fence.get();
    check(device_.api().vkWaitForFences(device_.get(), 1, &fence, VK_TRUE, UINT64_MAX),
          "vkWaitForFences");
    check(device_.api().vkResetFences(device_.get(), 1, &fence), "vkResetFences");
    slot.pending = false;
}

FrameSlot& FrameRing::begin(uint32_t frameIndex) {
    FrameSlot& current = slot(frameIndex);
    wait(current);
    const VulkanApi& api = device_.api();
    check(api.vkResetCommandBuffer(current.cmd, 0), "vkResetCommandBuffer");
    VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    check(api.vkBeginCommandBuffer(current.cmd, &info), "vkBeginCommandBuffer");
    return current;
}

void FrameRing::submit(FrameSlot& slot) {
    const VulkanApi& api = device_.api();
    check(api.vkEndCommandBuffer(slot.cmd), "vkEndCommandBuffer");
    VkCommandBufferSubmitInfo command{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    command.commandBuffer = slot.cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &command;
    check(api.vkQueueSubmit2(device_.queue(), 1, &submit, slot.fence.get()), "vkQueueSubmit2");
    slot.pending = true;
}

void FrameRing::finish(FrameSlot& slot) {
    wait(slot);
    invalidate(device_, slot.readback);
}

} // namespace host
