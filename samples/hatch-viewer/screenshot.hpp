// Screenshot: the swapchain image read back (frame_record.hpp's copy) as an RGB image, and
// written as a PNG.
#pragma once

#include "gpu_memory.hpp"

#include "hatch/bake/contact_sheet.hpp"

#include <string>

namespace hatch::viewer {

/// The readback of a `format` image (B8G8R8A8 or R8G8B8A8, 4 bytes a pixel) as RGB.
bake::Image8 readbackToRgb(const GpuBuffer& readback, VkExtent2D extent, VkFormat format);

/// Writes `image` to `path` (missing folders are created). Throws a runtime ViewerError.
void writeScreenshot(const bake::Image8& image, const std::string& path);

} // namespace hatch::viewer
