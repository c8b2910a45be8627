// The renderer's surface textures: mipmapped RGBA8 images, each with its own descriptor set
// (set 1 of the hatching pipeline), plus a 1×1 white texture bound for items without one.
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/image.hpp"
#include "hatch/vk/unique.hpp"
#include "submit_once.hpp"

#include <functional>
#include <vector>

namespace hatch::detail {

class SurfaceTextures {
public:
    /// `setLayout` has one combined image sampler at binding 0.
    static Result<SurfaceTextures> create(const vk::MemoryContext& memory,
                                          VkDescriptorSetLayout setLayout,
                                          const SubmitOnce& submit);

    Result<TextureId> upload(const TextureData& texture, const SubmitOnce& submit);

    bool contains(TextureId id) const { return id < textures_.size(); }
    /// The set of `id`, or of the white texture for kNoTexture.
    VkDescriptorSet set(TextureId id) const {
        return id == kNoTexture ? white_.set : textures_[id].set;
    }

private:
    struct Texture {
        vk::Image image;
        vk::Unique<VkDescriptorPool> pool;
        VkDescriptorSet set = VK_NULL_HANDLE;
    };
    Result<Texture> make(const TextureData& texture, const SubmitOnce& submit) const;

    vk::MemoryContext memory_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    vk::Unique<VkSampler> sampler_;
    Texture white_;
    std::vector<Texture> textures_;
};

} // namespace hatch::detail
