# One folder per part: vk/ (dispatch table, RAII handles, buffers, images, transfers), mesh/
# (procedural meshes, normals, skins), resources/ (the renderer's GPU meshes, textures, TAMs and
# per-frame buffers), render/ (pipelines, variants, uniforms, the Renderer itself).
file(GLOB_RECURSE HATCH_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hatch STATIC ${HATCH_ENGINE_SOURCES})
add_library(hatch::hatch ALIAS hatch)
target_include_directories(hatch PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# hatch::vk (internal/hatch/vk): the Vulkan helpers the libraries share. Not API: not installed,
# visible only inside this build tree (the baker, the context helper, tests and samples here).
target_include_directories(hatch PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
# The library never links the Vulkan loader: every entry point comes from the caller's
# vkGetInstanceProcAddr. VK_NO_PROTOTYPES is private, so a stray direct call fails to compile
# here while callers keep the loader's prototypes if they want them.
target_compile_definitions(hatch PRIVATE VK_NO_PROTOTYPES)
target_link_libraries(hatch PUBLIC Vulkan::Headers PRIVATE $<BUILD_INTERFACE:hatch_render_shaders>)
set_target_properties(hatch PROPERTIES POSITION_INDEPENDENT_CODE ON)
hatch_warnings(hatch)

# The headless context helper: one caller of the library, used by samples and tests. It is
# not part of the library proper (it creates an instance and device of its own).
file(GLOB HATCH_CONTEXT_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/context/src/*.cpp)
add_library(hatch_context STATIC ${HATCH_CONTEXT_SOURCES})
add_library(hatch::context ALIAS hatch_context)
target_include_directories(hatch_context PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/context/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hatch_context PUBLIC hatch PRIVATE Vulkan::Vulkan)
hatch_warnings(hatch_context)
