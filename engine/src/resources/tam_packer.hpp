// TamPacker: turns a TAM that is already on the GPU (an R8 2D-array image with a full mip
// chain, as a GPU bake leaves it) into the renderer's TamImages by compute passes recorded
// into the caller's command buffer: no CPU round trip, and byte for byte what uploadTam makes
// from the same texels (shaders/render/tam_pack.comp).
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/compute_pipeline.hpp"
#include "resources/tam_images.hpp"

#include <memory>

namespace hatch::detail {

/// What a packing keeps alive until the command buffer that records it has executed.
struct TamPackScratch {
    vk::Buffer box, pairs, boxPairs;
    vk::Unique<VkDescriptorPool> pool;
};

class TamPacker {
public:
    static Result<TamPacker> create(const vk::MemoryContext& memory);
    TamPacker() = default;

    /// Records the packing of `source` into `cmd` and returns the TAM's images (ready for
    /// fragment-shader sampling once `cmd` has executed) and the scratch to retire with it.
    Result<std::pair<TamImages, std::unique_ptr<TamPackScratch>>>
    record(VkCommandBuffer cmd, const TamImageSource& source, VkDescriptorSetLayout tamSetLayout,
           VkSampler tamSampler) const;

private:
    vk::MemoryContext memory_;
    vk::Unique<VkDescriptorSetLayout> setLayout_;
    vk::Unique<VkPipelineLayout> layout_;
    vk::ComputePipeline pipeline_;
    vk::Unique<VkSampler> fetch_; ///< nearest, for the source's texelFetch
};

} // namespace hatch::detail
