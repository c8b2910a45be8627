// FailingAllocator: Vulkan allocation callbacks for fault injection. The Nth host allocation
// (counting from 1, allocations and reallocations alike) fails, as the driver would on out of
// memory, and so does every one after it until reset(); the others are served by the C heap.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace hatch::test {

class FailingAllocator {
public:
    /// failAt 0: never fail (count only).
    explicit FailingAllocator(uint64_t failAt = 0);
    FailingAllocator(const FailingAllocator&) = delete;
    FailingAllocator& operator=(const FailingAllocator&) = delete;

    /// Give this to DeviceHandles::allocator.
    const VkAllocationCallbacks* callbacks() const { return &callbacks_; }

    uint64_t allocations() const { return count_; }
    /// From now on every allocation succeeds (and is still counted).
    void disarm() {
        failAt_ = 0;
        failed_ = false;
    }
    bool failed() const { return failed_; }

private:
    static void* allocate(void* self, size_t size, size_t alignment, VkSystemAllocationScope);
    static void* reallocate(void* self, void* original, size_t size, size_t alignment,
                            VkSystemAllocationScope);
    static void release(void* self, void* memory);
    bool shouldFail();

    VkAllocationCallbacks callbacks_{};
    uint64_t failAt_;
    uint64_t count_ = 0;
    bool failed_ = false;
};

} // namespace hatch::test
