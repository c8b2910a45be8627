pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED) # PNG reading with our own error handlers (png_read.cpp)

file(GLOB HATCH_BAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hatch_bake STATIC ${HATCH_BAKE_SOURCES})
add_library(hatch::bake ALIAS hatch_bake)
target_include_directories(hatch_bake
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/shaders/bake)
target_compile_definitions(hatch_bake PRIVATE VK_NO_PROTOTYPES) # entry points: the dispatch table
target_link_libraries(hatch_bake PUBLIC hatch PRIVATE $<BUILD_INTERFACE:hatch_bake_shaders> PkgConfig::OIIO
                      PNG::PNG Threads::Threads)
set_target_properties(hatch_bake PROPERTIES POSITION_INDEPENDENT_CODE ON)
hatch_warnings(hatch_bake)
