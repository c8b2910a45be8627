// The renderer's surface textures: mipmapped RGBA8 images, each with its own descriptor set
// (set 2 of the hatching pipeline), plus a 1×1 white texture bound for items without one.
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/image.hpp"
#include "hatch/vk/unique.hpp"
#include "resources/id_table.hpp"
#include "resources/owned_set.hpp"
#include "resources/submit_once.hpp"

#include <memory>

namespace hatch::detail {

class SurfaceTextures {
public:
    struct Texture {
        vk::Image image;
        OwnedSet set;
    };

    /// `setLayout` has one combined image sampler at binding 0; `maxAnisotropy` above 1 turns
    /// anisotropic filtering on.
    static Result<SurfaceTextures> create(const vk::MemoryContext& memory,
                                          VkDescriptorSetLayout setLayout, float maxAnisotropy,
                                          const SubmitOnce& submit);

    Result<TextureId> upload(const TextureData& texture, const SubmitOnce& submit);
    /// Removes a texture (for the caller to retire); null for an unknown id.
    std::unique_ptr<Texture> take(TextureId id) { return textures_.take(id); }

    bool contains(TextureId id) const { return textures_.find(id) != nullptr; }
    uint32_t count() const { return textures_.live(); }
    /// The set of `id` (which must exist), or of the white texture for kNoTexture.
    VkDescriptorSet set(TextureId id) const {
        return id == kNoTexture ? white_.set.set : textures_.find(id)->set.set;
    }

private:
    Result<Texture> make(const TextureData& texture, const SubmitOnce& submit) const;

    vk::MemoryContext memory_;
    VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
    vk::Unique<VkSampler> sampler_;
    Texture white_;
    IdTable<Texture> textures_;
};

} // namespace hatch::detail
