// Offscreen: a colour + depth render target with readback, for headless rendering (tests,
// hatch-render), and tiny camera-matrix helpers. Part of the context helper, not the library.
#pragma once

#include "hatch/renderer.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/image.hpp"

#include <array>
#include <functional>
#include <vector>

namespace hatch {

class Offscreen {
public:
    /// RGBA8 colour and D32 depth of width × height on the device of `handles`.
    static Result<Offscreen> create(const DeviceHandles& handles, uint32_t width, uint32_t height);

    RenderTarget target() const;
    /// Records `drawInto` between the layout transitions a RenderTarget needs, submits,
    /// waits, and returns the RGBA8 pixels row-major.
    Result<std::vector<uint8_t>> render(const std::function<void(VkCommandBuffer)>& drawInto);

    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }

private:
    DeviceHandles handles_;
    std::shared_ptr<vk::Dispatch> fn_;
    vk::MemoryContext memory_;
    vk::Image color_, depth_;
    vk::Buffer readback_;
    uint32_t width_ = 0, height_ = 0;
};

using Mat4 = std::array<float, 16>; // column-major

Mat4 lookAt(const std::array<float, 3>& eye, const std::array<float, 3>& center,
            const std::array<float, 3>& up);
/// Vulkan clip space: y down, depth 0…1.
Mat4 perspective(float fovYRadians, float aspect, float nearZ, float farZ);
/// A camera looking at the origin from `eye`.
Camera cameraAt(const std::array<float, 3>& eye, float aspect);

} // namespace hatch
