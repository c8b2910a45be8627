# hatch::form: the surface's form for stroke mappings — a smooth principal-curvature cross
# field and the field-aligned lapped-patch parameterisation drawn by TextureMapping::Field.
# CPU only, no Vulkan calls; Eigen (MPL2, header-only) for the sparse solves.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
file(GLOB HATCH_FORM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hatch_form STATIC ${HATCH_FORM_SOURCES})
add_library(hatch::form ALIAS hatch_form)
target_include_directories(hatch_form PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hatch_form PUBLIC hatch PRIVATE Eigen3::Eigen)
set_target_properties(hatch_form PROPERTIES POSITION_INDEPENDENT_CODE ON)
hatch_warnings(hatch_form)
