# hatch-render: the headless command-line renderer (meshes, models and scene files hatched with a
# TAM, to PNG and GIF).
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)

file(GLOB HATCH_RENDER_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hatch-render ${HATCH_RENDER_CLI_SOURCES})
find_package(nlohmann_json REQUIRED CONFIG)
target_link_libraries(hatch-render PRIVATE hatch_samples_common hatch_assets hatch::bake hatch::context
                                           PkgConfig::OIIO nlohmann_json::nlohmann_json)
hatch_warnings(hatch-render)

if(HATCH_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS hatch-render RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
