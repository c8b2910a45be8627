// FrameRing: the host's frames in flight. Each slot owns its colour and depth images, a
// host-visible readback buffer, a command buffer and a fence; frame i uses slot
// i % framesInFlight, and the host waits on that slot's fence before reusing any of it
// (which is also what makes hatch's uniform slot frameIndex % framesInFlight safe to reuse).
#pragma once

#include "gpu_memory.hpp"
#include "host_device.hpp"

#include <vector>

namespace host {

struct FrameSetup {
    VkExtent2D extent{0, 0};
    VkFormat colorFormat = VK_FORMAT_UNDEFINED;
    VkFormat depthFormat = VK_FORMAT_UNDEFINED;
    uint32_t framesInFlight = 2;
};

struct FrameSlot {
    GpuImage color;
    GpuImage depth;
    GpuBuffer readback; ///< the frame's colour, tightly packed, after the post step
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    DeviceObject<VkFence> fence;
    bool pending = false; ///< submitted and not yet waited on
};

class FrameRing {
public:
    /// Throws HostError.
    FrameRing(const HostDevice& device, const FrameSetup& setup);
    FrameRing(const FrameRing&) = delete;
    FrameRing& operator=(const FrameRing&) = delete;
    /// Waits for every frame still in flight, so nothing they use is destroyed under them.
    ~FrameRing();

    const FrameSetup& setup() const { return setup_; }

    /// The slot of frame `frameIndex`, once the GPU has finished the frame that used it last;
    /// its command buffer reset and begun.
    FrameSlot& begin(uint32_t frameIndex);
    /// Ends the slot's command buffer and submits it with the slot's fence.
    void submit(FrameSlot& slot);
    /// Waits for the slot's frame (if in flight) and makes its readback visible to the host.
    void finish(FrameSlot& slot);
    FrameSlot& slot(uint32_t frameIndex) { return slots_[frameIndex % slots_.size()]; }

private:
    void wait(FrameSlot& slot);

    const HostDevice& device_;
    FrameSetup setup_;
    DeviceObject<VkCommandPool> pool_;
    std::vector<FrameSlot> slots_;
};

} // namespace host
