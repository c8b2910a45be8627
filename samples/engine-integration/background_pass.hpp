// BackgroundPass: the host's own graphics pipeline and pass. It clears the frame's depth,
// and fills its colour with a vertical gradient (a full-screen triangle from the host's own
// GLSL), before hatch draws over it.
#pragma once

#include "device_object.hpp"
#include "host_device.hpp"

#include <array>

namespace host {

struct Gradient {
    std::array<float, 4> top{};
    std::array<float, 4> bottom{};
};

class BackgroundPass {
public:
    /// Throws HostError.
    BackgroundPass(const HostDevice& device, VkFormat colorFormat, VkFormat depthFormat);

    /// One dynamic-rendering pass: colour cleared then covered by the gradient, depth cleared
    /// to 1. Expects colour in COLOR_ATTACHMENT_OPTIMAL and depth in
    /// DEPTH_ATTACHMENT_OPTIMAL; writes colour at COLOR_ATTACHMENT_OUTPUT and depth at
    /// EARLY/LATE_FRAGMENT_TESTS, and leaves both layouts as they were.
    void record(VkCommandBuffer cmd, VkImageView color, VkImageView depth, VkExtent2D extent,
                const Gradient& gradient) const;
    /// Begins the pass record() records (colour and depth cleared), for a frame that draws
    /// more into it: the caller ends it.
    void begin(VkCommandBuffer cmd, VkImageView color, VkImageView depth, VkExtent2D extent) const;
    /// The gradient alone, into a pass that is begun (no depth test, no depth writes).
    void recordInPass(VkCommandBuffer cmd, VkExtent2D extent, const Gradient& gradient) const;

private:
    const VulkanApi& api_;
    DeviceObject<VkPipelineLayout> layout_;
    DeviceObject<VkPipeline> pipeline_;
};

} // namespace host
