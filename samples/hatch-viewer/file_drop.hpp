// Files dropped on the window (glfwSetDropCallback), collected until the frame loop takes
// them. The window's user pointer is this object while it lives.
#pragma once

#include <string>
#include <vector>

struct GLFWwindow;

namespace hatch::viewer {

class FileDrop {
public:
    explicit FileDrop(GLFWwindow* window);
    FileDrop(const FileDrop&) = delete;
    FileDrop& operator=(const FileDrop&) = delete;
    ~FileDrop();

    /// The paths dropped since the last call.
    std::vector<std::string> take();

private:
    static void onDrop(GLFWwindow* window, int count, const char** paths);

    GLFWwindow* window_;
    std::vector<std::string> dropped_;
};

} // namespace hatch::viewer
