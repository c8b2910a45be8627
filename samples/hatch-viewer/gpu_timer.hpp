// GpuTimer: the GPU time of each frame, from two timestamps per frame slot (top and bottom of
// the frame's command buffer). A slot's result is read once its fence has signalled, so
// reading never waits. Without timestamp support on the queue it measures nothing.
#pragma once

#include "device_object.hpp"
#include "vulkan_device.hpp"

#include <optional>
#include <vector>

namespace hatch::viewer {

class GpuTimer {
public:
    GpuTimer(const Device& device, uint32_t slots);

    /// Resets the slot's queries and writes the first timestamp.
    void begin(VkCommandBuffer cmd, uint32_t slot);
    /// For a span inside a render pass (where queries cannot be reset): reset() before the
    /// pass, then beginAfter() writes the first timestamp once the commands before it are done
    /// (bottom of pipe), and end() the second.
    void reset(VkCommandBuffer cmd, uint32_t slot) const;
    void beginAfter(VkCommandBuffer cmd, uint32_t slot);
    /// Writes the second timestamp.
    void end(VkCommandBuffer cmd, uint32_t slot) const;
    /// Milliseconds of the slot's last frame, after its fence; nullopt before its first
    /// frame or without timestamps.
    std::optional<double> read(uint32_t slot) const;

private:
    VkDevice device_;
    DeviceObject<VkQueryPool> pool_;
    double nanosecondsPerTick_ = 1.0;
    uint64_t mask_ = ~0ull;
    std::vector<bool> written_;
};

} // namespace hatch::viewer
