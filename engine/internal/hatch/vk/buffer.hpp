// Buffer: a VkBuffer with its own memory. Host-visible buffers stay mapped.
#pragma once

#include "hatch/vk/unique.hpp"

#include <cstdint>
#include <span>

namespace hatch::vk {

enum class MemoryUse {
    Device,   ///< device-local, not mapped
    Upload,   ///< host-visible, written by the CPU
    Readback, ///< host-visible (cached if possible), read by the CPU
};

struct MemoryContext {
    DeviceRef device;
    VkPhysicalDeviceMemoryProperties memory{};
};

/// Picks a memory type index for `typeBits` with the properties that `use` wants.
Result<uint32_t> findMemoryType(const MemoryContext& ctx, uint32_t typeBits, MemoryUse use);

class Buffer {
public:
    static Result<Buffer> create(const MemoryContext& ctx, VkDeviceSize size,
                                 VkBufferUsageFlags usage, MemoryUse use);
    Buffer() = default;

    VkBuffer get() const { return buffer_.get(); }
    VkDeviceSize size() const { return size_; }
    /// Mapped memory for Upload/Readback buffers, nullptr otherwise.
    void* mapped() const { return mapped_; }
    /// Makes host writes visible (non-coherent memory) / device writes visible to the host.
    void flush() const;
    void invalidate() const;

    template <class T> std::span<T> as() const {
        return {static_cast<T*>(mapped_), size_t(size_ / sizeof(T))};
    }

private:
    Unique<VkDeviceMemory> memory_;
    Unique<VkBuffer> buffer_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
    bool coherent_ = true;
};

} // namespace hatch::vk
