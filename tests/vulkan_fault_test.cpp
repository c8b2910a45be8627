// Fault injection: host out-of-memory at every allocation of GpuBaker::create (its buffers,
// device memory, shader modules, pipelines, command pool). A FailingAllocator fails the Nth
// allocation the library and the driver make through DeviceHandles::allocator, for every N
// up to the last one; creation must then fail with an error value, never crash, and succeed
// once N is past the last allocation (the baker then bakes).
//
// Not here: failures during a bake's command recording. There lavapipe (Mesa 22.3) crashes
// inside vkCmdPipelineBarrier2 after an allocation of its command pool failed, in the driver
// rather than in hatch (docs/security.md, "Not covered").
#include "failing_allocator.hpp"
#include "vulkan_fixture.hpp"

#include "hatch/bake/baker.hpp"

#include <gtest/gtest.h>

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

DeviceHandles handlesWith(const test::FailingAllocator& allocator) {
    DeviceHandles handles = test::lavapipeContext().handles();
    handles.allocator = allocator.callbacks();
    return handles;
}

} // namespace

TEST(VulkanFault, HostOutOfMemoryAnywhereInBakerCreationIsAnErrorValue) {
    uint64_t total = 0;
    {
        test::FailingAllocator counting;
        auto baker = bake::GpuBaker::create(handlesWith(counting));
        ASSERT_TRUE(baker.ok()) << baker.error().message;
        total = counting.allocations();
    }
    if (total == 0)
        GTEST_SKIP() << "the driver makes no host allocations through the callbacks";
    for (uint64_t n = 1; n <= total; ++n) {
        SCOPED_TRACE("failing allocation " + std::to_string(n) + " of " + std::to_string(total));
        test::FailingAllocator failing(n);
        auto baker = bake::GpuBaker::create(handlesWith(failing));
        if (failing.failed()) {
            ASSERT_FALSE(baker.ok());
            EXPECT_FALSE(baker.error().message.empty());
            EXPECT_EQ(baker.error().message.find('\n'), std::string::npos);
        }
    }
    test::FailingAllocator pastTheEnd(total + 1);
    auto baker = bake::GpuBaker::create(handlesWith(pastTheEnd));
    ASSERT_TRUE(baker.ok()) << baker.error().message;
    EXPECT_FALSE(pastTheEnd.failed());
    pastTheEnd.disarm(); // the bake's own allocations are not under test (see above)
    auto profile = bake::resolveProfile(tinySpec());
    ASSERT_TRUE(profile.ok());
    auto tam = baker->bake(tinySpec(), *profile);
    EXPECT_TRUE(tam.ok()) << tam.error().message;
}
