// The renderer's samplers: trilinear (anisotropic where asked) and repeating in u and v.
#pragma once

#include "hatch/vk/unique.hpp"

namespace hatch::detail {

/// `addressW` repeats for 2D textures and clamps for the TAM's layers; `maxAnisotropy` above 1
/// turns anisotropic filtering on.
Result<vk::Unique<VkSampler>> createRepeatingSampler(const vk::DeviceRef& device,
                                                     VkSamplerAddressMode addressW,
                                                     float maxAnisotropy, const char* what);

} // namespace hatch::detail
