// OneShot: a command pool, one primary command buffer and a fence for record → submit → wait
// work (uploads, readbacks, bake batches). Not for per-frame rendering: that records into
// the caller's command buffer.
#pragma once

#include "hatch/vk/unique.hpp"

namespace hatch::vk {

class OneShot {
public:
    static Result<OneShot> create(const DeviceRef& device, VkQueue queue, uint32_t family);
    OneShot() = default;

    /// Resets and begins the command buffer.
    Result<VkCommandBuffer> begin();
    /// Ends, submits and waits for completion.
    Result<void> submitAndWait();

private:
    DeviceRef device_;
    VkQueue queue_ = VK_NULL_HANDLE;
    Unique<VkCommandPool> pool_;
    Unique<VkFence> fence_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE; // freed with the pool
};

/// A full compute→compute / transfer memory barrier (shader writes visible to later reads).
void computeBarrier(const Dispatch& fn, VkCommandBuffer cmd);

/// Barrier making compute or transfer writes visible to host reads.
void hostReadBarrier(const Dispatch& fn, VkCommandBuffer cmd);

} // namespace hatch::vk
