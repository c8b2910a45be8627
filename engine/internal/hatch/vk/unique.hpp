// Unique<T>: a move-only owner of one Vulkan device-level handle; destroys it in the
// destructor through the caller's dispatch table.
#pragma once

#include "hatch/vk/device_ref.hpp"

#include <utility>

namespace hatch::vk {

template <class T> struct Destroyer; // specialised below for each handle type

#define HATCH_VK_DESTROYER(Type, destroyFn)                                                        \
    template <> struct Destroyer<Type> {                                                           \
        static void destroy(const DeviceRef& d, Type h) {                                          \
            d.fn->destroyFn(d.device, h, d.allocator);                                             \
        }                                                                                          \
    };
HATCH_VK_DESTROYER(VkBuffer, vkDestroyBuffer)
HATCH_VK_DESTROYER(VkImage, vkDestroyImage)
HATCH_VK_DESTROYER(VkImageView, vkDestroyImageView)
HATCH_VK_DESTROYER(VkDeviceMemory, vkFreeMemory)
HATCH_VK_DESTROYER(VkSampler, vkDestroySampler)
HATCH_VK_DESTROYER(VkShaderModule, vkDestroyShaderModule)
HATCH_VK_DESTROYER(VkPipeline, vkDestroyPipeline)
HATCH_VK_DESTROYER(VkPipelineLayout, vkDestroyPipelineLayout)
HATCH_VK_DESTROYER(VkDescriptorSetLayout, vkDestroyDescriptorSetLayout)
HATCH_VK_DESTROYER(VkDescriptorPool, vkDestroyDescriptorPool)
HATCH_VK_DESTROYER(VkCommandPool, vkDestroyCommandPool)
HATCH_VK_DESTROYER(VkFence, vkDestroyFence)
HATCH_VK_DESTROYER(VkQueryPool, vkDestroyQueryPool)
#undef HATCH_VK_DESTROYER

template <class T> class Unique {
public:
    Unique() = default;
    Unique(const DeviceRef& device, T handle) : device_(device), handle_(handle) {}
    Unique(const Unique&) = delete;
    Unique& operator=(const Unique&) = delete;
    Unique(Unique&& other) noexcept
        : device_(other.device_), handle_(std::exchange(other.handle_, T{})) {}
    Unique& operator=(Unique&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = other.device_;
            handle_ = std::exchange(other.handle_, T{});
        }
        return *this;
    }
    ~Unique() { reset(); }

    T get() const { return handle_; }
    explicit operator bool() const { return handle_ != T{}; }
    const DeviceRef& device() const { return device_; }

    void reset() {
        if (handle_ != T{})
            Destroyer<T>::destroy(device_, handle_);
        handle_ = T{};
    }

private:
    DeviceRef device_;
    T handle_{};
};

} // namespace hatch::vk
