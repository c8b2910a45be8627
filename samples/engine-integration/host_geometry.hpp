// HostGeometry: the host engine's own opaque geometry, drawn in the same rendering pass as
// hatch, before and after it, with depth testing and depth writes: flat rectangles at a depth.
#pragma once

#include "device_object.hpp"
#include "host_device.hpp"

#include <array>

namespace host {

struct HostQuad {
    std::array<float, 4> rect{};  ///< x0, y0, x1, y1 in normalised device coordinates
    std::array<float, 3> color{}; ///< opaque
    float depth = 0.5f;           ///< 0 near … 1 far
};

class HostGeometry {
public:
    /// Throws HostError.
    HostGeometry(const HostDevice& device, VkFormat colorFormat, VkFormat depthFormat);

    /// Draws `quad` into the rendering pass that is begun on `cmd` (depth test LESS, depth
    /// writes on); sets its own viewport and scissor.
    void record(VkCommandBuffer cmd, VkExtent2D extent, const HostQuad& quad) const;

private:
    const VulkanApi& api_;
    DeviceObject<VkPipelineLayout> layout_;
    DeviceObject<VkPipeline> pipeline_;
};

} // namespace host
