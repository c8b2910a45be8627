// GPU-assisted validation, where the suite runs under it (HATCH_GPU_ASSISTED_VALIDATION set,
// see tests/CMakeLists.txt): the layer must really instrument the device, or a clean run of
// the suites beside this one would prove nothing. Its visible mark is the descriptor-set
// binding slot it reserves for itself: maxBoundDescriptorSets is one lower than the driver's.
#include "vulkan_fixture.hpp"

#include "hatch/context.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

using namespace hatch;

namespace {

uint32_t maxBoundDescriptorSets(const DeviceHandles& handles) {
    auto getProperties = reinterpret_cast<PFN_vkGetPhysicalDeviceProperties>(
        handles.getInstanceProcAddr(handles.instance, "vkGetPhysicalDeviceProperties"));
    VkPhysicalDeviceProperties properties{};
    getProperties(handles.physicalDevice, &properties);
    return properties.limits.maxBoundDescriptorSets;
}

} // namespace

TEST(GpuAssistedValidation, TheLayerInstrumentsTheDevice) {
    if (std::getenv("HATCH_GPU_ASSISTED_VALIDATION") == nullptr)
        GTEST_SKIP() << "runs as GpuAssistedValidation.* with HATCH_GPU_ASSISTED_VALIDATION set";
    ContextOptions plain;
    plain.device = "lavapipe";
    plain.printDevice = false;
    auto driverOnly = HeadlessContext::create(plain);
    ASSERT_TRUE(driverOnly.ok()) << driverOnly.error().message;
    const uint32_t driverSets = maxBoundDescriptorSets(driverOnly->handles());
    const uint32_t instrumentedSets = maxBoundDescriptorSets(test::lavapipeContext().handles());
    EXPECT_EQ(instrumentedSets + 1, driverSets)
        << "GPU-assisted validation did not reserve its binding slot: it is not active";
}
