#include "color_format.hpp"

#include "host_error.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace host {

namespace {

bool canRenderAndCopy(const HostDevice& device, VkFormat format) {
    VkFormatProperties properties{};
    device.api().vkGetPhysicalDeviceFormatProperties(device.physical(), format, &properties);
    const VkFormatFeatureFlags wanted =
        VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT | VK_FORMAT_FEATURE_TRANSFER_SRC_BIT;
    return (properties.optimalTilingFeatures & wanted) == wanted;
}

/// IEEE 754 binary16 to float.
float halfToFloat(uint16_t half) {
    const float sign = half & 0x8000 ? -1.0f : 1.0f;
    const int exponent = (half >> 10) & 0x1f;
    const int mantissa = half & 0x3ff;
    if (exponent == 0)
        return sign * std::ldexp(float(mantissa), -24);
    if (exponent == 31)
        return mantissa ? NAN : sign * INFINITY;
    return sign * std::ldexp(float(mantissa + 1024), exponent - 25);
}

uint8_t toByte(float value) {
    if (!(value > 0.0f)) // also NaN
        return 0;
    return uint8_t(std::lround(std::min(value, 1.0f) * 255.0f));
}

} // namespace

VkFormat chooseColorFormat(const HostDevice& device, ColorChoice choice) {
    const VkFormat wide = VK_FORMAT_R16G16B16A16_SFLOAT;
    const VkFormat narrow = VK_FORMAT_B8G8R8A8_UNORM;
    if (choice == ColorChoice::Auto)
        return canRenderAndCopy(device, wide) ? wide : narrow;
    const VkFormat format = choice == ColorChoice::Rgba16f ? wide : narrow;
    if (!canRenderAndCopy(device, format)) {
        std::string message = device.name();
        message += " cannot render to and copy from ";
        message += formatName(format);
        throw HostError(message);
    }
    return format;
}

const char* formatName(VkFormat format) {
    switch (format) {
    case VK_FORMAT_R16G16B16A16_SFLOAT:
        return "R16G16B16A16_SFLOAT";
    case VK_FORMAT_B8G8R8A8_UNORM:
        return "B8G8R8A8_UNORM";
    case VK_FORMAT_D16_UNORM:
        return "D16_UNORM";
    default:
        return "another format";
    }
}

uint32_t bytesPerPixel(VkFormat format) {
    return format == VK_FORMAT_R16G16B16A16_SFLOAT ? 8 : 4;
}

std::vector<uint8_t> toRgb8(VkFormat format, std::span<const uint8_t> texels, size_t pixels) {
    std::vector<uint8_t> rgb(pixels * 3);
    if (format == VK_FORMAT_R16G16B16A16_SFLOAT) {
        for (size_t i = 0; i < pixels; ++i)
            for (size_t c = 0; c < 3; ++c) {
                uint16_t half = 0;
                std::memcpy(&half, texels.data() + i * 8 + c * 2, sizeof half);
                rgb[i * 3 + c] = toByte(halfToFloat(half));
            }
    } else { // B8G8R8A8_UNORM
        for (size_t i = 0; i < pixels; ++i)
            for (size_t c = 0; c < 3; ++c)
                rgb[i * 3 + c] = texels[i * 4 + 2 - c];
    }
    return rgb;
}

} // namespace host
