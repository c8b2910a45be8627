# hatch-engine-integration: a stand-in host engine. It owns the instance, the device, the
# queue, the frame's images and its own graphics pipelines, and records hatch into its own
# rendering pass between geometry of its own (or, with --separate-passes, hands its attachments
# to hatch::Renderer::draw() after its pass). It uses only the public API (hatch::hatch
# and hatch::bake), never hatch::context.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(glm CONFIG REQUIRED)

# The host's own shaders, compiled at build time like the library's.
hatch_embed_shaders(hatch_engine_integration_shaders
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/shaders/background.vert
          ${CMAKE_CURRENT_SOURCE_DIR}/shaders/background.frag
          ${CMAKE_CURRENT_SOURCE_DIR}/shaders/host_quad.vert
          ${CMAKE_CURRENT_SOURCE_DIR}/shaders/host_quad.frag)

file(GLOB HATCH_ENGINE_INTEGRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hatch-engine-integration ${HATCH_ENGINE_INTEGRATION_SOURCES})
# The host links the Vulkan loader itself; hatch only receives its vkGetInstanceProcAddr.
target_link_libraries(hatch-engine-integration PRIVATE hatch::hatch hatch::bake Vulkan::Vulkan
                      glm::glm PkgConfig::OIIO hatch_engine_integration_shaders)
# Vulkan clip space: depth 0…1.
target_compile_definitions(hatch-engine-integration PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE
                           GLM_FORCE_RADIANS)
hatch_warnings(hatch-engine-integration)
