// FrameRing: the viewer's frames in flight (2). Each slot has a command buffer, a fence and the
// semaphore its swapchain image is acquired with; frame f uses slot f % 2 and waits on that
// slot's fence (the fence of frame f - 2) before touching any of it, which is also what makes
// hatch's per-frame slot (frameIndex % framesInFlight) safe to reuse.
#pragma once

#include "device_object.hpp"
#include "vulkan_device.hpp"

#include <cstdint>
#include <vector>

namespace hatch::viewer {

inline constexpr uint32_t kFramesInFlight = 2;

struct FrameSlot {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    DeviceObject<VkFence> fence;
    DeviceObject<VkSemaphore> imageAcquired;
    bool pending = false; ///< submitted, fence not yet waited on
};

class FrameRing {
public:
    explicit FrameRing(const Device& device);
    FrameRing(const FrameRing&) = delete;
    FrameRing& operator=(const FrameRing&) = delete;
    /// Waits for every frame still in flight.
    ~FrameRing();

    uint32_t slotIndex(uint64_t frame) const { return uint32_t(frame % slots_.size()); }
    /// The slot of `frame`, once the GPU has finished the frame that used it last.
    FrameSlot& wait(uint64_t frame);
    /// Resets and begins the slot's command buffer (one-time submit).
    void begin(FrameSlot& slot) const;
    /// Ends the command buffer and submits it: it waits for `acquired` at colour output,
    /// signals `finished` and the slot's fence.
    void submit(FrameSlot& slot, VkSemaphore acquired, VkSemaphore finished) const;
    /// Waits for every pending slot.
    void waitAll();

    /// Records into a fresh command buffer, submits it and waits (set-up work: font upload).
    template <class Record> void submitOnce(Record&& record) {
        FrameSlot& slot = wait(0);
        begin(slot);
        record(slot.cmd);
        submitAndWait(slot);
    }

private:
    void submitAndWait(FrameSlot& slot) const;

    const Device& device_;
    DeviceObject<VkCommandPool> pool_;
    std::vector<FrameSlot> slots_;
};

} // namespace hatch::viewer
