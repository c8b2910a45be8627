// A TAM as the renderer holds it: the tone-pair image (resources/tam_layers.hpp), its
// box-filtered twin, and the descriptor set (set 1 of the hatching pipeline) that binds both.
#pragma once

#include "hatch/tam_texture.hpp"
#include "hatch/vk/image.hpp"
#include "render/uniforms.hpp"
#include "resources/owned_set.hpp"
#include "resources/submit_once.hpp"

namespace hatch::detail {

struct TamImages {
    vk::Image pairs, boxPairs;
    OwnedSet set;
    TamShape shape;
};

/// The TAM of two uploaded (or packed) images, with its descriptor set: `sampler` samples both.
Result<TamImages> assembleTam(const vk::DeviceRef& device, vk::Image pairs, vk::Image boxPairs,
                              VkDescriptorSetLayout setLayout, VkSampler sampler,
                              const TamShape& shape);

/// Checks `tam` (a power-of-two square with a full mip chain, the texel count that implies)
/// and uploads it with `submit`; `sampler` samples both images.
Result<TamImages> uploadTam(const vk::MemoryContext& memory, const TamTexture& tam,
                            VkDescriptorSetLayout setLayout, VkSampler sampler,
                            const SubmitOnce& submit);

} // namespace hatch::detail
