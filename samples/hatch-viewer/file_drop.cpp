#include "file_drop.hpp"

#include <GLFW/glfw3.h>

namespace hatch::viewer {

FileDrop::FileDrop(GLFWwindow* window) : window_(window) {
    glfwSetWindowUserPointer(window_, this);
    glfwSetDropCallback(window_, onDrop);
}

FileDrop::~FileDrop() {
    glfwSetDropCallback(window_, nullptr);
    glfwSetWindowUserPointer(window_, nullptr);
}

std::vector<std::string> FileDrop::take() {
    std::vector<std::string> paths;
    paths.swap(dropped_);
    return paths;
}

void FileDrop::onDrop(GLFWwindow* window, int count, const char** paths) {
    auto* self = static_cast<FileDrop*>(glfwGetWindowUserPointer(window));
    if (!self)
        return;
    for (int i = 0; i < count; ++i)
        if (paths[i])
            self->dropped_.emplace_back(paths[i]);
}

} // namespace hatch::viewer
