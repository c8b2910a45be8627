// TamImage: a baked TAM on the GPU, as the bake job leaves it, for a GPU-side hand-off to a
// renderer without a CPU round trip.
#pragma once

#include "hatch/result.hpp"

#include <vulkan/vulkan.h>

#include <cstdint>
#include <memory>

namespace hatch::bake {

/// Where the image stands when the job hands it over. Record a barrier from `stage` /
/// `access` to your own use before reading it (the layout is already final). When
/// `queueFamily` differs from the family that will use it, the job has released the image
/// to `dstQueueFamily` (GpuBakeOptions::imageQueueFamily): record the matching acquire
/// barrier (same layouts, srcQueueFamilyIndex = queueFamily, dstQueueFamilyIndex =
/// dstQueueFamily) on the using queue.
struct TamImageState {
    VkImageLayout layout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_COPY_BIT; ///< last write's stage
    VkAccessFlags2 access = VK_ACCESS_2_TRANSFER_WRITE_BIT;     ///< last write's access
    uint32_t queueFamily = VK_QUEUE_FAMILY_IGNORED;             ///< family that wrote it
    uint32_t dstQueueFamily = VK_QUEUE_FAMILY_IGNORED; ///< released to (IGNORED: no transfer)
};

/// The TAM as a VK_FORMAT_R8_UNORM 2D array image: layer = tone, a full mip chain to 1×1
/// (mip 0 = finest), texel for texel the bytes of Tam::texels. Usage: sampled, transfer
/// source and destination. Exclusive sharing. Owns its image, memory and a 2D-array view of
/// every level and layer; destroy it (or let it go out of scope) only once no pending
/// command buffer uses it.
class TamImage {
public:
    TamImage();
    TamImage(TamImage&&) noexcept;
    TamImage& operator=(TamImage&&) noexcept;
    ~TamImage();

    VkImage image() const;
    VkImageView view() const; ///< VK_IMAGE_VIEW_TYPE_2D_ARRAY of all levels and layers
    VkFormat format() const { return VK_FORMAT_R8_UNORM; }
    uint32_t size() const { return size_; }         ///< width and height of mip 0
    uint32_t mipCount() const { return mipCount_; } ///< full chain to 1×1
    uint32_t layerCount() const { return layers_; } ///< tones
    const TamImageState& state() const { return state_; }
    explicit operator bool() const { return static_cast<bool>(impl_); }

    struct Impl; ///< the Vulkan objects (library internal)
    TamImage(std::unique_ptr<Impl> impl, uint32_t size, uint32_t mipCount, uint32_t layers,
             const TamImageState& state);

private:
    std::unique_ptr<Impl> impl_;
    uint32_t size_ = 0;
    uint32_t mipCount_ = 0;
    uint32_t layers_ = 0;
    TamImageState state_;
};

} // namespace hatch::bake
