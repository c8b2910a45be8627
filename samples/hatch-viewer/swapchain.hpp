// Swapchain: the window's VkSwapchainKHR, a view and a framebuffer (with the shared depth
// image, and with MSAA the shared multisampled colour image) per swapchain image, and a "rendering
// finished" semaphore per image (the present of image i waits on semaphore i, so a semaphore is
// never re-signalled while a present still waits on it). recreate() replaces all of it at a new
// size, after a resize or an out-of-date or suboptimal swapchain.
#pragma once

#include "device_object.hpp"
#include "gpu_memory.hpp"
#include "vulkan_device.hpp"

#include <vector>

namespace hatch::viewer {

/// The surface format the viewer draws in: B8G8R8A8_UNORM or R8G8B8A8_UNORM (hatch's output
/// is written as is, like hatch-render's PNGs), else the surface's first format.
VkSurfaceFormatKHR chooseSurfaceFormat(const Device& device, VkSurfaceKHR surface);

inline constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

class Swapchain {
public:
    /// `samples` above 1: a multisampled colour image too, resolved into the swapchain image
    /// (frame_pass.hpp's attachment order).
    Swapchain(const Device& device, VkSurfaceKHR surface, VkSurfaceFormatKHR format,
              VkRenderPass pass, VkExtent2D wanted,
              VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;
    ~Swapchain();

    /// Waits for the device to be idle, then rebuilds everything at `wanted` (clamped to what
    /// the surface allows).
    void recreate(VkExtent2D wanted);

    VkExtent2D extent() const { return extent_; }
    /// The images can be copied into (TRANSFER_DST usage: the TAM cell view).
    bool copyTarget() const { return copyTarget_; }
    VkFormat format() const { return format_.format; }
    uint32_t imageCount() const { return uint32_t(images_.size()); }
    VkImage image(uint32_t i) const { return images_[i]; }
    VkFramebuffer framebuffer(uint32_t i) const { return framebuffers_[i].get(); }
    VkSemaphore renderFinished(uint32_t i) const { return renderFinished_[i].get(); }

    /// vkAcquireNextImageKHR, signalling `acquired`: VK_SUCCESS, VK_SUBOPTIMAL_KHR or
    /// VK_ERROR_OUT_OF_DATE_KHR; other results throw.
    VkResult acquire(VkSemaphore acquired, uint32_t& index) const;
    /// vkQueuePresentKHR of `index` after renderFinished(index): the same three results.
    VkResult present(uint32_t index) const;

private:
    void build(VkExtent2D wanted, VkSwapchainKHR old);
    void releaseImages();

    const Device& device_;
    VkSurfaceKHR surface_;
    VkSurfaceFormatKHR format_;
    VkRenderPass pass_;
    VkSampleCountFlagBits samples_;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkExtent2D extent_{0, 0};
    bool copyTarget_ = false;
    std::vector<VkImage> images_;
    std::vector<DeviceObject<VkImageView>> views_;
    std::vector<DeviceObject<VkFramebuffer>> framebuffers_;
    std::vector<DeviceObject<VkSemaphore>> renderFinished_;
    GpuImage depth_;
    GpuImage multisampled_; ///< the colour samples (samples_ above 1 only)
};

} // namespace hatch::viewer
