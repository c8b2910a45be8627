#include "render/pipeline_set.hpp"

#include <chrono>
#include <string>

namespace hatch::detail {

template <class Create>
Result<VkPipeline> PipelineSet::compiledOnce(vk::Unique<VkPipeline>& slot, const Create& create) {
    if (!slot) {
        auto created = create();
        if (!created)
            return created.error();
        slot = std::move(*created);
    }
    return slot.get();
}

Result<VkPipeline> PipelineSet::hatch(const PipelineVariant& variant, bool duringDraw) {
    vk::Unique<VkPipeline>& slot = hatch_[variant.key()];
    if (slot)
        return slot.get();
    const auto start = std::chrono::steady_clock::now();
    auto created = createHatchPipeline(device_, shaders_, layout_, desc_, variant);
    if (!created)
        return created.error();
    slot = std::move(*created);
    if (duringDraw && onMessage_ && *onMessage_) {
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count();
        (*onMessage_)(MessageSeverity::Warning,
                      "draw compiled pipeline variant " + std::to_string(variant.key()) + " in " +
                          std::to_string(int(ms + 0.5)) +
                          " ms; Renderer::prepare() compiles variants ahead of time");
    }
    return slot.get();
}

Result<VkPipeline> PipelineSet::outline(bool skinned, bool cutout) {
    return compiledOnce(outline_[size_t(skinned) * 2 + size_t(cutout)], [&] {
        return createOutlinePipeline(device_, shaders_, layout_, desc_, skinned, cutout);
    });
}

Result<VkPipeline> PipelineSet::prepass(bool skinned, bool cutout) {
    return compiledOnce(prepass_[size_t(skinned) * 2 + size_t(cutout)], [&] {
        return createDepthPrepassPipeline(device_, shaders_, layout_, desc_, skinned, cutout);
    });
}

uint32_t PipelineSet::count() const {
    uint32_t n = uint32_t(hatch_.size());
    for (const auto& set : {&outline_, &prepass_})
        for (const auto& p : *set)
            n += p ? 1u : 0u;
    return n;
}

} // namespace hatch::detail
