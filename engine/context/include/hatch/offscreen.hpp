// Offscreen: a colour + depth render target with readback, for headless rendering (tests,
// hatch-render), and tiny camera-matrix helpers. Part of the context helper, not the library.
#pragma once

#include "hatch/renderer.hpp"

#include <array>
#include <functional>
#include <memory>
#include <vector>

namespace hatch {

/// What an Offscreen target holds.
struct OffscreenDesc {
    uint32_t width = 0, height = 0;
    /// Samples of the colour and depth attachments; above 1, target() resolves the colour into
    /// a single-sample image, which render() reads back.
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

class Offscreen {
public:
    /// RGBA8 colour and D32 depth of width × height on the device of `handles`.
    static Result<Offscreen> create(const DeviceHandles& handles, uint32_t width, uint32_t height);
    static Result<Offscreen> create(const DeviceHandles& handles, const OffscreenDesc& desc);

    Offscreen(Offscreen&&) noexcept;
    Offscreen& operator=(Offscreen&&) noexcept;
    ~Offscreen();

    RenderTarget target() const;
    /// Records `drawInto` between the layout transitions a RenderTarget needs, submits,
    /// waits, and returns the RGBA8 pixels row-major (the resolved colour with MSAA).
    Result<std::vector<uint8_t>> render(const std::function<void(VkCommandBuffer)>& drawInto);

    uint32_t width() const;
    uint32_t height() const;

private:
    struct Impl;
    explicit Offscreen(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

using Mat4 = std::array<float, 16>; // column-major

Mat4 lookAt(const std::array<float, 3>& eye, const std::array<float, 3>& center,
            const std::array<float, 3>& up);
/// Vulkan clip space: y down, depth 0…1.
Mat4 perspective(float fovYRadians, float aspect, float nearZ, float farZ);
/// A camera looking at the origin from `eye`.
Camera cameraAt(const std::array<float, 3>& eye, float aspect);

} // namespace hatch
