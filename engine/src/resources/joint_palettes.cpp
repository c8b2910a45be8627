#include "resources/joint_palettes.hpp"

#include <algorithm>
#include <cstring>

namespace hatch::detail {

namespace {
constexpr VkDeviceSize kMatrixBytes = 16 * sizeof(float);
}

Result<JointPalettes> JointPalettes::create(const vk::MemoryContext& memory,
                                            uint32_t framesInFlight, uint32_t maxJointsPerFrame,
                                            VkDeviceSize alignment) {
    JointPalettes p;
    // A slot holds at least one matrix, so the buffer and its ranges are never empty.
    p.capacity_ = maxJointsPerFrame;
    p.slotJoints_ = std::max(maxJointsPerFrame, 1u);
    const VkDeviceSize align = std::max<VkDeviceSize>(alignment, 16);
    p.slotStride_ = (p.slotJoints_ * kMatrixBytes + align - 1) / align * align;
    auto buffer = vk::Buffer::create(memory, p.slotStride_ * framesInFlight,
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUse::Upload);
    if (!buffer)
        return buffer.error();
    p.buffer_ = std::move(*buffer);
    return p;
}

VkDescriptorBufferInfo JointPalettes::slotRange(uint32_t slot) const {
    return {buffer_.get(), slotStride_ * slot, slotJoints_ * kMatrixBytes};
}

void JointPalettes::write(uint32_t slot, uint32_t first, std::span<const float> joints) const {
    std::memcpy(static_cast<uint8_t*>(buffer_.mapped()) + slotStride_ * slot + first * kMatrixBytes,
                joints.data(), joints.size_bytes());
}

} // namespace hatch::detail
