// The window system: GLFW (initialised once per Glfw object), one window without a client API
// (Vulkan draws into it), and the VkSurfaceKHR on that window.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace hatch::viewer {

/// glfwInit in the constructor, glfwTerminate in the destructor. Throws a runtime ViewerError
/// (no display, no Vulkan loader for GLFW).
class Glfw {
public:
    Glfw();
    Glfw(const Glfw&) = delete;
    Glfw& operator=(const Glfw&) = delete;
    ~Glfw();

    /// The instance extensions a window surface needs (VK_KHR_surface and the platform's).
    std::vector<const char*> instanceExtensions() const;
    /// Whether `family` of `device` can present to this platform's windows.
    bool canPresent(VkInstance instance, VkPhysicalDevice device, uint32_t family) const;
};

class Window {
public:
    Window(const Glfw& glfw, uint32_t width, uint32_t height, const std::string& title);
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;
    ~Window();

    GLFWwindow* get() const { return window_; }
    /// The framebuffer's size in pixels; 0×0 while the window is minimised.
    VkExtent2D framebufferExtent() const;
    bool closeRequested() const;
    void pollEvents() const;
    /// Blocks until the next event (while minimised).
    void waitEvents() const;

private:
    GLFWwindow* window_ = nullptr;
};

class Surface {
public:
    Surface(VkInstance instance, const Window& window);
    Surface(const Surface&) = delete;
    Surface& operator=(const Surface&) = delete;
    ~Surface();

    VkSurfaceKHR get() const { return surface_; }

private:
    VkInstance instance_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
};

} // namespace hatch::viewer
