# hatch-viewer: the interactive viewer. A GLFW window and swapchain of its own, one VkRenderPass
# per frame in which hatch::Renderer::recordInPass draws the scene and Dear ImGui (Debian's
# 1.86, whose GLFW and Vulkan backends are compiled into libimgui.a) draws the controls. Scenes,
# models and TAMs come through hatch-render's scene code (hatch_render_scene), so the viewer
# reads the same scene files and flags.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI IMPORTED_TARGET imgui)
pkg_check_modules(GLFW IMPORTED_TARGET glfw3)
if(NOT IMGUI_FOUND OR NOT GLFW_FOUND)
  message(STATUS "hatch-viewer: not built (needs libimgui-dev and libglfw3-dev)")
  return()
endif()

# Debian's imgui headers are not clean under the project's warnings: include them as system
# headers, so the warnings stay on for the viewer's own code.
add_library(hatch_viewer_imgui INTERFACE)
target_include_directories(hatch_viewer_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIRS})
target_link_libraries(hatch_viewer_imgui INTERFACE ${IMGUI_LINK_LIBRARIES} PkgConfig::GLFW)

file(GLOB HATCH_VIEWER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hatch-viewer ${HATCH_VIEWER_SOURCES})
# The viewer links the Vulkan loader itself (ImGui's backend calls its prototypes); hatch only
# receives its vkGetInstanceProcAddr.
target_link_libraries(hatch-viewer PRIVATE hatch_render_scene hatch::hatch hatch::tam hatch::bake
                      hatch_samples_common hatch_viewer_imgui Vulkan::Vulkan)
hatch_warnings(hatch-viewer)
# The presets (thesis figures) are the scene files of docs/figures/thesis; $HATCH_PRESET_DIR
# overrides the folder.
target_compile_definitions(hatch-viewer PRIVATE
  HATCH_VIEWER_PRESET_DIR="${PROJECT_SOURCE_DIR}/docs/figures/thesis")
