// ComputePipeline: a compute pipeline from embedded SPIR-V, with its shader module.
#pragma once

#include "hatch/vk/unique.hpp"

#include <cstdint>
#include <span>

namespace hatch::vk {

class ComputePipeline {
public:
    static Result<ComputePipeline> create(const DeviceRef& device, VkPipelineLayout layout,
                                          std::span<const uint32_t> spirv, const char* name);
    ComputePipeline() = default;
    VkPipeline get() const { return pipeline_.get(); }

private:
    Unique<VkPipeline> pipeline_;
};

} // namespace hatch::vk
