// Fault injection: host out-of-memory at every point of a GPU bake. A FailingAllocator fails
// the Nth allocation the library and the driver make through DeviceHandles::allocator; the
// bake must then fail with an error value (never crash, never hang), and succeed once N is
// past the last allocation.
#include "failing_allocator.hpp"
#include "vulkan_fixture.hpp"

#include "hatch/bake/baker.hpp"

#include <gtest/gtest.h>

#include <set>

using namespace hatch;

namespace {

bake::TamSpec tinySpec() {
    bake::TamSpec spec;
    spec.toneCount = 2;
    spec.finestSize = 16;
    spec.levelCount = 1;
    spec.candidates = 8;
    spec.candidatesDark = 8;
    return spec;
}

/// One bake with allocations failing from the `failAt`th on (0: never); returns whether it
/// succeeded, and the number of allocations in `count`.
bool bakeWith(uint64_t failAt, uint64_t& count, std::string& error) {
    test::FailingAllocator allocator(failAt);
    DeviceHandles handles = test::lavapipeContext().handles();
    handles.allocator = allocator.callbacks();
    auto profile = bake::resolveProfile(tinySpec());
    if (!profile) {
        error = profile.error().message;
        return false;
    }
    bool ok = false;
    {
        auto baker = bake::GpuBaker::create(handles);
        if (!baker) {
            error = baker.error().message;
        } else if (auto tam = baker->bake(tinySpec(), *profile); !tam) {
            error = tam.error().message;
        } else {
            ok = true;
        }
    }
    count = allocator.allocations();
    return ok;
}

} // namespace

TEST(VulkanFault, HostOutOfMemoryAnywhereInABakeIsAnErrorValue) {
    uint64_t total = 0;
    std::string error;
    ASSERT_TRUE(bakeWith(0, total, error)) << error;
    if (total == 0)
        GTEST_SKIP() << "the driver makes no host allocations through the callbacks";
    // Every early allocation (object and pipeline creation), then a spread to the end.
    std::set<uint64_t> points;
    for (uint64_t n = 1; n <= std::min<uint64_t>(total, 24); ++n)
        points.insert(n);
    for (uint64_t k = 1; k <= 16; ++k)
        points.insert(std::max<uint64_t>(1, total * k / 16));
    for (uint64_t n : points) {
        SCOPED_TRACE("failing allocation " + std::to_string(n) + " of " + std::to_string(total));
        uint64_t count = 0;
        error.clear();
        const bool ok = bakeWith(n, count, error);
        if (n <= total && !ok)
            EXPECT_FALSE(error.empty());
        EXPECT_EQ(error.find('\n'), std::string::npos) << error;
    }
    uint64_t count = 0;
    EXPECT_TRUE(bakeWith(total + 1, count, error)) << "past the last allocation: " << error;
}
