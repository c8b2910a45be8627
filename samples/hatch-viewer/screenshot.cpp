#include "screenshot.hpp"

#include "viewer_error.hpp"

#include <cstring>
#include <filesystem>

namespace hatch::viewer {

bake::Image8 readbackToRgb(const GpuBuffer& readback, VkExtent2D extent, VkFormat format) {
    const bool bgra = format == VK_FORMAT_B8G8R8A8_UNORM || format == VK_FORMAT_B8G8R8A8_SRGB;
    bake::Image8 image{extent.width, extent.height, 3, {}};
    const size_t pixels = size_t(extent.width) * extent.height;
    image.pixels.resize(pixels * 3);
    const auto* source = static_cast<const uint8_t*>(readback.mapped);
    for (size_t i = 0; i < pixels; ++i) {
        const uint8_t* p = source + i * 4;
        image.pixels[i * 3 + 0] = bgra ? p[2] : p[0];
        image.pixels[i * 3 + 1] = p[1];
        image.pixels[i * 3 + 2] = bgra ? p[0] : p[2];
    }
    return image;
}

void writeScreenshot(const bake::Image8& image, const std::string& path) {
    const std::filesystem::path parent = std::filesystem::path(path).parent_path();
    std::error_code error;
    if (!parent.empty())
        std::filesystem::create_directories(parent, error);
    if (error)
        throwRuntime("--screenshot: cannot create " + parent.string() + ": " + error.message());
    unwrap(bake::writePng(image, path), "--screenshot");
}

} // namespace hatch::viewer
