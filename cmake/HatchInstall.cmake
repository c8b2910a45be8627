# install(EXPORT) of the libraries: find_package(hatch) gives hatch::hatch, hatch::tam,
# hatch::bake, hatch::context (the headless context / offscreen helper) and hatch::form (the
# surface's cross field and field-aligned stroke mapping; needs Eigen3).
include(CMakePackageConfigHelpers)

set_target_properties(hatch PROPERTIES EXPORT_NAME hatch)
set_target_properties(hatch_bake PROPERTIES EXPORT_NAME bake)
set_target_properties(hatch_tam PROPERTIES EXPORT_NAME tam)
set_target_properties(hatch_context PROPERTIES EXPORT_NAME context)
set_target_properties(hatch_form PROPERTIES EXPORT_NAME form)

install(TARGETS hatch hatch_tam hatch_bake hatch_context hatch_form EXPORT hatchTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/engine/include/hatch
                  ${PROJECT_SOURCE_DIR}/bake/include/hatch
                  ${PROJECT_SOURCE_DIR}/engine/context/include/hatch
                  ${PROJECT_SOURCE_DIR}/form/include/hatch
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT hatchTargets NAMESPACE hatch::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hatch)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/hatchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/hatchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hatch)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/hatchConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/hatchConfig.cmake ${PROJECT_BINARY_DIR}/hatchConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/hatch)
