// DeviceObject<T>: a move-only owner of one device-level Vulkan handle, destroyed in the
// destructor with the vkDestroy*/vkFree* function it was created with.
#pragma once

#include <vulkan/vulkan.h>

#include <utility>

namespace hatch::viewer {

template <class Handle> class DeviceObject {
public:
    using Destroy = void(VKAPI_PTR*)(VkDevice, Handle, const VkAllocationCallbacks*);

    DeviceObject() = default;
    DeviceObject(VkDevice device, Handle handle, Destroy destroy)
        : device_(device), handle_(handle), destroy_(destroy) {}
    DeviceObject(const DeviceObject&) = delete;
    DeviceObject& operator=(const DeviceObject&) = delete;
    DeviceObject(DeviceObject&& other) noexcept
        : device_(other.device_), handle_(std::exchange(other.handle_, Handle{})),
          destroy_(other.destroy_) {}
    DeviceObject& operator=(DeviceObject&& other) noexcept {
        if (this != &other) {
            reset();
            device_ = other.device_;
            handle_ = std::exchange(other.handle_, Handle{});
            destroy_ = other.destroy_;
        }
        return *this;
    }
    ~DeviceObject() { reset(); }

    Handle get() const { return handle_; }
    explicit operator bool() const { return handle_ != Handle{}; }

    void reset() {
        if (handle_ != Handle{})
            destroy_(device_, handle_, nullptr);
        handle_ = Handle{};
    }

private:
    VkDevice device_ = VK_NULL_HANDLE;
    Handle handle_{};
    Destroy destroy_ = nullptr;
};

} // namespace hatch::viewer
