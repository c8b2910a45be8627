#include "tam_cells_view.hpp"

#include "hatch/bake/contact_sheet.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace hatch::viewer {

namespace {

bool fourByteColor(VkFormat format) {
    switch (format) {
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
        return true;
    default:
        return false;
    }
}

} // namespace

TamCellsView::TamCellsView(const Device& device, VkFormat format, bool copyTarget, uint32_t slots)
    : device_(device), usable_(copyTarget && fourByteColor(format)), slots_(slots) {}

void TamCellsView::rebuild(const SceneTam& tam, float maxWidth) {
    bake::ContactSheetOptions options;
    options.margin = 2;
    const bake::Image8 sheet = bake::makeContactSheet(tam.tam, options);
    factor_ = std::max(1u, uint32_t(std::ceil(float(sheet.width) / std::max(maxWidth, 16.0f))));
    width_ = sheet.width / factor_;
    height_ = sheet.height / factor_;
    pixels_.assign(size_t(width_) * height_ * 4, 255);
    // A box filter over factor × factor texels (grey: the same in every colour channel).
    for (uint32_t y = 0; y < height_; ++y)
        for (uint32_t x = 0; x < width_; ++x) {
            uint32_t sum = 0;
            for (uint32_t dy = 0; dy < factor_; ++dy)
                for (uint32_t dx = 0; dx < factor_; ++dx)
                    sum += sheet.pixels[size_t(y * factor_ + dy) * sheet.width + x * factor_ + dx];
            const uint8_t grey = uint8_t(sum / (factor_ * factor_));
            uint8_t* p = &pixels_[(size_t(y) * width_ + x) * 4];
            p[0] = p[1] = p[2] = grey;
        }
    ++version_;
}

void TamCellsView::reserve(const SceneTam& tam, size_t tamIndex) {
    if (!usable_) {
        ImGui::TextDisabled("(the window's images cannot be copied into: no cell view)");
        return;
    }
    if (tam.tam.texels.empty())
        return;
    const float maxWidth = ImGui::GetContentRegionAvail().x;
    const std::string key = std::to_string(tamIndex) + "|" + tam.source + "|" +
                            std::to_string(reinterpret_cast<uintptr_t>(tam.tam.texels.data())) +
                            "|" + std::to_string(uint32_t(maxWidth));
    if (key != key_) {
        rebuild(tam, maxWidth);
        key_ = key;
    }
    ImGui::Text("%u tones x %u levels, shown at 1/%u", tam.tam.toneCount, tam.tam.spec.levelCount,
                factor_);
    const ImVec2 at = ImGui::GetCursorScreenPos();
    ImGui::Dummy(ImVec2(float(width_), float(height_)));
    ImDrawList* list = ImGui::GetWindowDrawList();
    const ImVec2 clipMin = list->GetClipRectMin(), clipMax = list->GetClipRectMax();
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    x_ = at.x * scale.x;
    y_ = at.y * scale.y;
    clipX0_ = clipMin.x * scale.x;
    clipY0_ = clipMin.y * scale.y;
    clipX1_ = clipMax.x * scale.x;
    clipY1_ = clipMax.y * scale.y;
    reserved_ = true;
}

const ImageOverlay* TamCellsView::overlayFor(uint32_t slot, VkExtent2D extent) {
    if (!reserved_)
        return nullptr;
    reserved_ = false;
    // The visible part: the sheet ∩ the panel's clip rectangle ∩ the framebuffer.
    const float x0 = std::max({x_, clipX0_, 0.0f}), y0 = std::max({y_, clipY0_, 0.0f});
    const float x1 = std::min({x_ + float(width_), clipX1_, float(extent.width)});
    const float y1 = std::min({y_ + float(height_), clipY1_, float(extent.height)});
    if (!(x1 - x0 >= 1.0f && y1 - y0 >= 1.0f))
        return nullptr;
    Slot& s = slots_[slot];
    const VkDeviceSize bytes = pixels_.size();
    if (!s.buffer || s.buffer->size < bytes)
        s.buffer = makeHostBuffer(device_, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
    if (s.version != version_ || s.buffer->size < bytes) {
        std::memcpy(s.buffer->mapped, pixels_.data(), pixels_.size()); // this slot's fence passed
        s.version = version_;
    }
    const uint32_t srcX = uint32_t(x0 - x_), srcY = uint32_t(y0 - y_);
    overlay_.buffer = s.buffer->buffer.get();
    overlay_.region = {};
    overlay_.region.bufferOffset = (VkDeviceSize(srcY) * width_ + srcX) * 4;
    overlay_.region.bufferRowLength = width_;
    overlay_.region.bufferImageHeight = height_;
    overlay_.region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    overlay_.region.imageOffset = {int32_t(x0), int32_t(y0), 0};
    overlay_.region.imageExtent = {uint32_t(x1) - uint32_t(x0), uint32_t(y1) - uint32_t(y0), 1};
    return &overlay_;
}

} // namespace hatch::viewer
