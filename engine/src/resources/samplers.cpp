#include "resources/samplers.hpp"

#include <string>

namespace hatch::detail {

Result<vk::Unique<VkSampler>> createRepeatingSampler(const vk::DeviceRef& d,
                                                     VkSamplerAddressMode addressW,
                                                     float maxAnisotropy, const char* what) {
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    info.magFilter = VK_FILTER_LINEAR;
    info.minFilter = VK_FILTER_LINEAR;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR; // trilinear (hardware LOD)
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
    info.addressModeW = addressW;
    info.maxLod = VK_LOD_CLAMP_NONE;
    if (maxAnisotropy > 1.0f) {
        info.anisotropyEnable = VK_TRUE;
        info.maxAnisotropy = maxAnisotropy;
    }
    VkSampler sampler = VK_NULL_HANDLE;
    if (VkResult r = d.fn->vkCreateSampler(d.device, &info, d.allocator, &sampler); r != VK_SUCCESS)
        return vk::vkError((std::string("vkCreateSampler (") + what + ")").c_str(), r);
    return vk::Unique<VkSampler>(d, sampler);
}

} // namespace hatch::detail
