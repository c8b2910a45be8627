// TamCellsView: the TAM's cells in the control panel, as its contact sheet (tones across from
// light to dark, levels down from coarse to fine), shrunk by a whole factor to fit the panel.
//
// Dear ImGui 1.86's Vulkan backend binds only its font texture for every draw (it ignores
// ImTextureID: "User texture binding ... not supported by this backend"), so an ImGui::Image of
// our own cannot be drawn. Instead the panel reserves an empty rectangle (ImGui::Dummy) and the
// viewer copies the sheet's pixels from a host-visible buffer into the swapchain image there,
// right after the render pass (frame_record's ImageOverlay). One buffer per frame in flight,
// rewritten only when the sheet changed and only after that slot's fence.
#pragma once

#include "frame_record.hpp"
#include "gpu_memory.hpp"
#include "viewer_scene.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hatch::viewer {

class TamCellsView {
public:
    /// `format`: the swapchain's (4-byte UNORM or sRGB RGBA/BGRA; others show no cells).
    TamCellsView(const Device& device, VkFormat format, bool copyTarget, uint32_t slots);

    /// Between ImGui::Begin and End: reserves the sheet of `tam` under the cursor.
    void reserve(const SceneTam& tam, size_t tamIndex);
    /// Once per frame after the UI was built and `slot`'s fence waited for: the copy of the
    /// reserved rectangle (clipped to the panel and to `extent`), or null.
    const ImageOverlay* overlayFor(uint32_t slot, VkExtent2D extent);

private:
    void rebuild(const SceneTam& tam, float maxWidth);

    const Device& device_;
    bool usable_ = false;
    // The sheet as shown (4 bytes a pixel, grey), and what it was made from.
    std::vector<uint8_t> pixels_;
    uint32_t width_ = 0, height_ = 0, factor_ = 1;
    std::string key_;
    uint64_t version_ = 0;
    // This frame's reservation, in framebuffer pixels.
    bool reserved_ = false;
    float x_ = 0, y_ = 0, clipX0_ = 0, clipY0_ = 0, clipX1_ = 0, clipY1_ = 0;
    struct Slot {
        std::optional<GpuBuffer> buffer;
        uint64_t version = 0;
    };
    std::vector<Slot> slots_;
    ImageOverlay overlay_;
};

} // namespace hatch::viewer
