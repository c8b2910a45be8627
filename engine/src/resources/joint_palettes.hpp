// The joint palettes of skinned draw items: one host-visible storage buffer with a slot of
// maxJointsPerFrame matrices per frame in flight (binding 3 of set 0), filled by draw().
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/buffer.hpp"

#include <span>

namespace hatch::detail {

class JointPalettes {
public:
    /// `alignment` is the device's minStorageBufferOffsetAlignment.
    static Result<JointPalettes> create(const vk::MemoryContext& memory, uint32_t framesInFlight,
                                        uint32_t maxJointsPerFrame, VkDeviceSize alignment);
    JointPalettes() = default;

    /// The range frame slot `slot` binds.
    VkDescriptorBufferInfo slotRange(uint32_t slot) const;

    /// Joint matrices one frame may use (RendererDesc::maxJointsPerFrame; the slots hold at
    /// least one, so the buffer is never empty).
    uint32_t capacity() const { return capacity_; }

    /// Copies `joints` (16 floats per matrix) to slot `slot` at joint `first`; the caller
    /// has checked that they fit.
    void write(uint32_t slot, uint32_t first, std::span<const float> joints) const;
    /// Makes this frame's writes visible to the device.
    void flush() const { buffer_.flush(); }

private:
    vk::Buffer buffer_;
    VkDeviceSize slotStride_ = 0;
    uint32_t capacity_ = 0;   ///< joints a frame may use
    uint32_t slotJoints_ = 0; ///< joints a slot holds: max(capacity_, 1)
};

} // namespace hatch::detail
