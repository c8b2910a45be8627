# hatch-render: the headless command-line renderer (meshes, models and scene files hatched with a
# TAM, to PNG and GIF).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

# Everything but main() is a library, so hatch-bench-render measures exactly the scenes that
# hatch-render draws (scene files, models, the same upload). One folder per concern:
#   cli/         the command line: flags, options, defaults, value parsers, input checks
#   scene_file/  the JSON scene format
#   scene/       objects as meshes, textures, materials and poses; camera and lights per frame
#   tam/         the TAM: a --tam file, or a bake (cached)
#   frames/      the device work: context, renderer, the frames drawn
#   output/      the PNGs and the GIF, written as one set
set(HATCH_RENDER_FOLDERS cli scene_file scene tam frames output)
set(HATCH_RENDER_CLI_SOURCES)
foreach(folder ${HATCH_RENDER_FOLDERS})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  list(APPEND HATCH_RENDER_CLI_SOURCES ${sources})
endforeach()
find_package(nlohmann_json REQUIRED CONFIG)
add_library(hatch_render_scene STATIC ${HATCH_RENDER_CLI_SOURCES})
list(TRANSFORM HATCH_RENDER_FOLDERS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
target_include_directories(hatch_render_scene PUBLIC ${HATCH_RENDER_FOLDERS})
target_link_libraries(hatch_render_scene PUBLIC hatch_samples_common hatch_assets hatch::bake
                                                hatch::context hatch::form PkgConfig::OIIO
                                         PRIVATE nlohmann_json::nlohmann_json)
hatch_warnings(hatch_render_scene)
add_executable(hatch-render main.cpp)
target_link_libraries(hatch-render PRIVATE hatch_render_scene)
hatch_warnings(hatch-render)

if(HATCH_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS hatch-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
