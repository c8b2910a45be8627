// FrameSlots: the renderer's per-frame data. Each of framesInFlight slots holds the uniforms of
// up to maxViewsPerFrame views, the material records and the joint palettes of one frame, and
// one descriptor set (set 0: the view block and the item's material record at dynamic
// offsets, the joints).
// Views of one frame share its materials and joints, packed one after the other.
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/buffer.hpp"
#include "render/uniforms.hpp"
#include "resources/joint_palettes.hpp"

#include <vector>

namespace hatch::detail {

/// Where one view of a frame puts its data.
struct ViewPlacement {
    uint32_t slot = 0;          ///< frame slot: frameIndex % framesInFlight
    uint32_t view = 0;          ///< view within the frame
    uint32_t firstMaterial = 0; ///< first free material record of the frame slot
    uint32_t firstJoint = 0;    ///< first free joint matrix of the frame slot
    bool newFrame = false;      ///< the first view of its frame
};

class FrameSlots {
public:
    static Result<FrameSlots> create(const vk::MemoryContext& memory,
                                     const VkPhysicalDeviceLimits& limits, const RendererDesc& desc,
                                     VkDescriptorSetLayout setLayout);
    FrameSlots() = default;

    /// Where the next view of frame `frameIndex` goes, needing `materials` records and `joints`
    /// matrices; nothing changes until commit(). Errors: a frame index that goes back, more
    /// views, materials or joints than the frame has room for.
    Result<ViewPlacement> place(uint64_t frameIndex, uint32_t materials, uint32_t joints) const;
    /// Writes a placed view's uniforms, materials and joints are written by the caller through
    /// material() and joints(); then marks the space used.
    void commit(uint64_t frameIndex, const ViewPlacement& placement, const ViewUniforms& view,
                uint32_t materials, uint32_t joints);

    /// Writes material record `index` of frame slot `slot`.
    void writeMaterial(uint32_t slot, uint32_t index, const MaterialRecord& record);
    const JointPalettes& joints() const { return joints_; }
    /// Makes the writes of a view visible to the device.
    void flush() const;

    VkDescriptorSet set(uint32_t slot) const { return sets_[slot]; }
    uint32_t dynamicOffset(const ViewPlacement& p) const { return uint32_t(viewStride_ * p.view); }
    /// The dynamic offset of material record `index` within a frame slot's range.
    uint32_t materialOffset(uint32_t index) const { return uint32_t(materialStride_ * index); }
    /// The last frame index recorded, and whether any was.
    uint64_t lastFrame() const { return frame_; }
    bool anyFrame() const { return anyFrame_; }

private:
    RendererDesc desc_;
    VkDeviceSize viewStride_ = 0, viewSlotStride_ = 0;
    VkDeviceSize materialStride_ = 0, materialSlotStride_ = 0;
    vk::Buffer views_, materials_;
    JointPalettes joints_;
    vk::Unique<VkDescriptorPool> pool_;
    std::vector<VkDescriptorSet> sets_;
    uint64_t frame_ = 0;
    bool anyFrame_ = false;
    uint32_t viewsUsed_ = 0, materialsUsed_ = 0, jointsUsed_ = 0;
};

} // namespace hatch::detail
