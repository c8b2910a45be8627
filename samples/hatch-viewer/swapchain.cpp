#include "swapchain.hpp"

#include "viewer_error.hpp"

#include <algorithm>

namespace hatch::viewer {

namespace {

VkPresentModeKHR choosePresentMode(const Device& device, VkSurfaceKHR surface) {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &count, nullptr);
    std::vector<VkPresentModeKHR> modes(count);
    vkGetPhysicalDeviceSurfacePresentModesKHR(device.physical(), surface, &count, modes.data());
    // Mailbox: no tearing and no waiting for vertical blank; FIFO is always there.
    const bool mailbox =
        std::find(modes.begin(), modes.end(), VK_PRESENT_MODE_MAILBOX_KHR) != modes.end();
    return mailbox ? VK_PRESENT_MODE_MAILBOX_KHR : VK_PRESENT_MODE_FIFO_KHR;
}

} // namespace

VkSurfaceFormatKHR chooseSurfaceFormat(const Device& device, VkSurfaceKHR surface) {
    uint32_t count = 0;
    vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, nullptr);
    std::vector<VkSurfaceFormatKHR> formats(count);
    vkGetPhysicalDeviceSurfaceFormatsKHR(device.physical(), surface, &count, formats.data());
    if (formats.empty())
        throwRuntime("the window surface offers no formats");
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
        for (const VkSurfaceFormatKHR& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
                return f;
    return formats.front();
}

Swapchain::Swapchain(const Device& device, VkSurfaceKHR surface, VkSurfaceFormatKHR format,
                     VkRenderPass pass, VkExtent2D wanted, VkSampleCountFlagBits samples)
    : device_(device), surface_(surface), format_(format), pass_(pass), samples_(samples) {
    build(wanted, VK_NULL_HANDLE);
}

Swapchain::~Swapchain() {
    releaseImages();
    vkDestroySwapchainKHR(device_.get(), swapchain_, nullptr);
}

void Swapchain::recreate(VkExtent2D wanted) {
    check(vkDeviceWaitIdle(device_.get()), "vkDeviceWaitIdle");
    releaseImages();
    const VkSwapchainKHR old = swapchain_;
    swapchain_ = VK_NULL_HANDLE;
    try {
        build(wanted, old);
    } catch (...) {
        vkDestroySwapchainKHR(device_.get(), old, nullptr);
        throw;
    }
    vkDestroySwapchainKHR(device_.get(), old, nullptr);
}

void Swapchain::releaseImages() {
    framebuffers_.clear();
    views_.clear();
    renderFinished_.clear();
    images_.clear();
    depth_ = {};
    multisampled_ = {};
}

void Swapchain::build(VkExtent2D wanted, VkSwapchainKHR old) {
    const VkDevice device = device_.get();
    VkSurfaceCapabilitiesKHR caps;
    check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device_.physical(), surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
    if (caps.currentExtent.width != UINT32_MAX) {
        extent_ = caps.currentExtent;
    } else {
        extent_.width =
            std::clamp(wanted.width, caps.minImageExtent.width, caps.maxImageExtent.width);
        extent_.height =
            std::clamp(wanted.height, caps.minImageExtent.height, caps.maxImageExtent.height);
    }
    VkImageUsageFlags usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    if ((caps.supportedUsageFlags & usage) != usage)
        throwRuntime("the window surface cannot be copied from (no TRANSFER_SRC usage), which "
                     "screenshots need");
    // The TAM cell view copies its pixels in after the pass, where the surface allows it.
    copyTarget_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
    if (copyTarget_)
        usage |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    uint32_t count = std::max(caps.minImageCount + 1, 3u);
    if (caps.maxImageCount != 0)
        count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
    info.surface = surface_;
    info.minImageCount = count;
    info.imageFormat = format_.format;
    info.imageColorSpace = format_.colorSpace;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = usage;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = choosePresentMode(device_, surface_);
    info.clipped = VK_TRUE;
    info.oldSwapchain = old;
    check(vkCreateSwapchainKHR(device, &info, nullptr, &swapchain_), "vkCreateSwapchainKHR");

    uint32_t images = 0;
    vkGetSwapchainImagesKHR(device, swapchain_, &images, nullptr);
    images_.resize(images);
    vkGetSwapchainImagesKHR(device, swapchain_, &images, images_.data());

    const bool multisampled = samples_ != VK_SAMPLE_COUNT_1_BIT;
    depth_ = makeImage(device_, extent_, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                       VK_IMAGE_ASPECT_DEPTH_BIT, samples_);
    if (multisampled)
        multisampled_ =
            makeImage(device_, extent_, format_.format,
                      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT,
                      VK_IMAGE_ASPECT_COLOR_BIT, samples_);
    for (VkImage image : images_) {
        VkImageViewCreateInfo viewInfo{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
        viewInfo.image = image;
        viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
        viewInfo.format = format_.format;
        viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
        VkImageView view = VK_NULL_HANDLE;
        check(vkCreateImageView(device, &viewInfo, nullptr, &view), "vkCreateImageView");
        views_.emplace_back(device, view, vkDestroyImageView);

        const VkImageView single[2] = {view, depth_.view.get()};
        const VkImageView resolved[3] = {multisampled ? multisampled_.view.get() : VK_NULL_HANDLE,
                                         depth_.view.get(), view};
        VkFramebufferCreateInfo fbInfo{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
        fbInfo.renderPass = pass_;
        fbInfo.attachmentCount = multisampled ? 3 : 2;
        fbInfo.pAttachments = multisampled ? resolved : single;
        fbInfo.width = extent_.width;
        fbInfo.height = extent_.height;
        fbInfo.layers = 1;
        VkFramebuffer framebuffer = VK_NULL_HANDLE;
        check(vkCreateFramebuffer(device, &fbInfo, nullptr, &framebuffer), "vkCreateFramebuffer");
        framebuffers_.emplace_back(device, framebuffer, vkDestroyFramebuffer);

        VkSemaphoreCreateInfo semInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
        VkSemaphore semaphore = VK_NULL_HANDLE;
        check(vkCreateSemaphore(device, &semInfo, nullptr, &semaphore), "vkCreateSemaphore");
        renderFinished_.emplace_back(device, semaphore, vkDestroySemaphore);
    }
}

VkResult Swapchain::acquire(VkSemaphore acquired, uint32_t& index) const {
    const VkResult r = vkAcquireNextImageKHR(device_.get(), swapchain_, UINT64_MAX, acquired,
                                             VK_NULL_HANDLE, &index);
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR && r != VK_ERROR_OUT_OF_DATE_KHR)
        check(r, "vkAcquireNextImageKHR");
    return r;
}

VkResult Swapchain::present(uint32_t index) const {
    const VkSemaphore wait = renderFinished_[index].get();
    VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain_;
    info.pImageIndices = &index;
    const VkResult r = vkQueuePresentKHR(device_.queue(), &info);
    if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR && r != VK_ERROR_OUT_OF_DATE_KHR)
        check(r, "vkQueuePresentKHR");
    return r;
}

} // namespace hatch::viewer
