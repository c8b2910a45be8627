#include "window_system.hpp"

#include "viewer_error.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace hatch::viewer {

namespace {

/// GLFW's description of its last error, or `fallback`.
std::string glfwProblem(const char* fallback) {
    const char* description = nullptr;
    glfwGetError(&description);
    return description ? description : fallback;
}

} // namespace

Glfw::Glfw() {
    if (glfwInit() != GLFW_TRUE)
        throwRuntime("cannot initialise GLFW: " + glfwProblem("no display?"));
    if (glfwVulkanSupported() != GLFW_TRUE) {
        const std::string problem = glfwProblem("no Vulkan loader");
        glfwTerminate();
        throwRuntime("GLFW finds no Vulkan: " + problem);
    }
}

Glfw::~Glfw() {
    glfwTerminate();
}

std::vector<const char*> Glfw::instanceExtensions() const {
    uint32_t count = 0;
    const char** names = glfwGetRequiredInstanceExtensions(&count);
    if (names == nullptr)
        throwRuntime("GLFW cannot make Vulkan surfaces: " + glfwProblem("no extensions"));
    return {names, names + count};
}

bool Glfw::canPresent(VkInstance instance, VkPhysicalDevice device, uint32_t family) const {
    return glfwGetPhysicalDevicePresentationSupport(instance, device, family) == GLFW_TRUE;
}

Window::Window(const Glfw&, uint32_t width, uint32_t height, const std::string& title) {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
    glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
    window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
    if (window_ == nullptr)
        throwRuntime("cannot create a window: " + glfwProblem("unknown GLFW error"));
}

Window::~Window() {
    glfwDestroyWindow(window_);
}

VkExtent2D Window::framebufferExtent() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(window_, &width, &height);
    return {uint32_t(width > 0 ? width : 0), uint32_t(height > 0 ? height : 0)};
}

bool Window::closeRequested() const {
    return glfwWindowShouldClose(window_) == GLFW_TRUE;
}

void Window::pollEvents() const {
    glfwPollEvents();
}

void Window::waitEvents() const {
    glfwWaitEvents();
}

Surface::Surface(VkInstance instance, const Window& window) : instance_(instance) {
    check(glfwCreateWindowSurface(instance, window.get(), nullptr, &surface_),
          "glfwCreateWindowSurface");
}

Surface::~Surface() {
    vkDestroySurfaceKHR(instance_, surface_, nullptr);
}

} // namespace hatch::viewer
