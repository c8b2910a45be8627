#include "failing_allocator.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>

#include <malloc.h>

namespace hatch::test {

FailingAllocator::FailingAllocator(uint64_t failAt) : failAt_(failAt) {
    callbacks_.pUserData = this;
    callbacks_.pfnAllocation = allocate;
    callbacks_.pfnReallocation = reallocate;
    callbacks_.pfnFree = release;
}

bool FailingAllocator::shouldFail() {
    ++count_;
    if (failAt_ != 0 && count_ >= failAt_)
        failed_ = true;
    return failed_;
}

void* FailingAllocator::allocate(void* self, size_t size, size_t alignment,
                                 VkSystemAllocationScope) {
    auto* a = static_cast<FailingAllocator*>(self);
    if (a->shouldFail() || size == 0)
        return nullptr;
    alignment = std::max(alignment, sizeof(void*));
    void* memory = nullptr;
    return ::posix_memalign(&memory, alignment, size) == 0 ? memory : nullptr;
}

void* FailingAllocator::reallocate(void* self, void* original, size_t size, size_t alignment,
                                   VkSystemAllocationScope scope) {
    if (!original)
        return allocate(self, size, alignment, scope);
    if (size == 0) {
        release(self, original);
        return nullptr;
    }
    void* moved = allocate(self, size, alignment, scope);
    if (!moved)
        return nullptr; // the original stays valid, as the specification asks
    std::memcpy(moved, original, std::min(size, ::malloc_usable_size(original)));
    std::free(original);
    return moved;
}

void FailingAllocator::release(void*, void* memory) {
    std::free(memory);
}

} // namespace hatch::test
