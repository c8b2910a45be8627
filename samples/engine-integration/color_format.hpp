// The host's choice of frame formats, and decoding its read-back pixels to 8-bit RGB.
// hatch draws into whatever formats its RendererDesc names; the host picks formats that
// differ from hatch's defaults (R8G8B8A8_UNORM, D32_SFLOAT) on purpose.
#pragma once

#include "host_device.hpp"

#include <cstdint>
#include <span>
#include <vector>

namespace host {

enum class ColorChoice { Auto, Rgba16f, Bgra8 };

/// Auto: R16G16B16A16_SFLOAT where it can be rendered to and copied from, else
/// B8G8R8A8_UNORM. Throws HostError when the explicit choice is unsupported.
VkFormat chooseColorFormat(const HostDevice& device, ColorChoice choice);

/// D16_UNORM: every device supports it as a depth attachment.
inline constexpr VkFormat kDepthFormat = VK_FORMAT_D16_UNORM;

/// "R16G16B16A16_SFLOAT" or "B8G8R8A8_UNORM".
const char* formatName(VkFormat format);

/// Bytes per texel of a colour format chooseColorFormat() returns.
uint32_t bytesPerPixel(VkFormat format);

/// Tightly packed texels of `format` to 8-bit RGB (values clamped to 0…1, no transfer curve).
std::vector<uint8_t> toRgb8(VkFormat format, std::span<const uint8_t> texels, size_t pixels);

} // namespace host
