// PipelineSet: every pipeline a renderer has compiled, by variant, compiled on first use.
#pragma once

#include "hatch/device.hpp"
#include "render/pipeline.hpp"

#include <array>
#include <unordered_map>

namespace hatch::detail {

class PipelineSet {
public:
    PipelineSet() = default;
    PipelineSet(const vk::DeviceRef& device, RenderShaders shaders, VkPipelineLayout layout,
                const RendererDesc& desc, const MessageCallback* onMessage)
        : device_(device), shaders_(std::move(shaders)), layout_(layout), desc_(desc),
          onMessage_(onMessage) {}

    /// `duringDraw`: compiling now is a hitch worth telling the host about.
    Result<VkPipeline> hatch(const PipelineVariant& variant, bool duringDraw);
    /// `cutout`: the variant that discards by the surface texture's alpha.
    Result<VkPipeline> outline(bool skinned, bool cutout);
    Result<VkPipeline> prepass(bool skinned, bool cutout);
    uint32_t count() const;

private:
    template <class Create>
    Result<VkPipeline> compiledOnce(vk::Unique<VkPipeline>& slot, const Create& create);

    vk::DeviceRef device_;
    RenderShaders shaders_;
    VkPipelineLayout layout_ = VK_NULL_HANDLE;
    RendererDesc desc_;
    const MessageCallback* onMessage_ = nullptr;
    std::unordered_map<uint32_t, vk::Unique<VkPipeline>> hatch_; ///< by PipelineVariant::key
    std::array<vk::Unique<VkPipeline>, 4> outline_;              ///< [skinned * 2 + cutout]
    std::array<vk::Unique<VkPipeline>, 4> prepass_;              ///< [skinned * 2 + cutout]
};

} // namespace hatch::detail
