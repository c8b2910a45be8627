// ImGuiLayer: Dear ImGui (1.86) on the viewer's window and device: its context, the GLFW
// platform backend (with GLFW's input callbacks) and the Vulkan renderer backend, which draws
// in the viewer's VkRenderPass after hatch. Owns the descriptor pool the backend allocates
// from. One per process (ImGui's backends keep their state per context).
#pragma once

#include "device_object.hpp"
#include "frame_ring.hpp"
#include "vulkan_device.hpp"
#include "window_system.hpp"

namespace hatch::viewer {

class ImGuiLayer {
public:
    /// Uploads the font atlas through `frames` (one submission, waited for).
    /// `samples`: the pass's colour samples (MSAA), which ImGui's pipeline must match.
    ImGuiLayer(const Window& window, const Device& device, VkRenderPass pass,
               VkSampleCountFlagBits samples, uint32_t swapchainImages, FrameRing& frames);
    ImGuiLayer(const ImGuiLayer&) = delete;
    ImGuiLayer& operator=(const ImGuiLayer&) = delete;
    /// The device must be idle (no frame in flight still uses the backend's buffers).
    ~ImGuiLayer();

    /// Starts a UI frame (input, display size); build widgets after it.
    void newFrame() const;
    /// Finishes the UI frame and records its draw commands into the pass begun in `cmd`.
    void record(VkCommandBuffer cmd) const;
    /// After a swapchain recreation.
    void setImageCount(uint32_t swapchainImages) const;

private:
    DeviceObject<VkDescriptorPool> pool_;
    bool glfwBackend_ = false;
    bool vulkanBackend_ = false;
};

} // namespace hatch::viewer
