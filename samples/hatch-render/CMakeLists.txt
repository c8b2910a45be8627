# hatch-render: the headless command-line renderer (meshes, models and scene files hatched with a
# TAM, to PNG and GIF).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Everything but main() is a library, so hatch-bench-render measures exactly the scenes that
# hatch-render draws (scene files, models, the same upload).
file(GLOB HATCH_RENDER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM HATCH_RENDER_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
find_package(nlohmann_json REQUIRED CONFIG)
add_library(hatch_render_scene STATIC ${HATCH_RENDER_CLI_SOURCES})
target_include_directories(hatch_render_scene PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(hatch_render_scene PUBLIC hatch_samples_common hatch_assets hatch::bake
                                                hatch::context PkgConfig::OIIO
                                         PRIVATE nlohmann_json::nlohmann_json)
hatch_warnings(hatch_render_scene)
add_executable(hatch-render main.cpp)
target_link_libraries(hatch-render PRIVATE hatch_render_scene)
hatch_warnings(hatch-render)

if(HATCH_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS hatch-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
