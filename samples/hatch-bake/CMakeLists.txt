# hatch-bake: the command-line TAM baker (flags = TamSpec fields, outputs KTX2, PNG, reports).
file(GLOB HATCH_BAKE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hatch-bake ${HATCH_BAKE_CLI_SOURCES})
target_link_libraries(hatch-bake PRIVATE hatch_samples_common hatch::bake hatch::context)
hatch_warnings(hatch-bake)

if(HATCH_INSTALL)
  include(GNUInstallDirs)
  install(TARGETS hatch-bake RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
