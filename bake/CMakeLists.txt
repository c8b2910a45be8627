pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(PNG REQUIRED) # PNG reading with our own error handlers (png_read.cpp)

# hatch::tam, the light part: the TAM spec and its text form, the Tam type, KTX2 files and the
# atomic file I/O they use. No GPU baker, no OpenImageIO: what a program that only renders
# baked TAMs links (with hatch::hatch).
set(HATCH_TAM_SOURCES tam_spec.cpp spec_text.cpp tam.cpp ktx2_reader.cpp ktx2_writer.cpp
    atomic_file.cpp file_set.cpp tam_file.cpp)
list(TRANSFORM HATCH_TAM_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/src/)
add_library(hatch_tam STATIC ${HATCH_TAM_SOURCES})
add_library(hatch::tam ALIAS hatch_tam)
target_include_directories(hatch_tam PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hatch_tam PUBLIC hatch)
set_target_properties(hatch_tam PROPERTIES POSITION_INDEPENDENT_CODE ON)
hatch_warnings(hatch_tam)

# hatch::bake: the GPU baker, the CPU reference baker, contact sheets, reports, metrics.
file(GLOB HATCH_BAKE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM HATCH_BAKE_SOURCES ${HATCH_TAM_SOURCES})
add_library(hatch_bake STATIC ${HATCH_BAKE_SOURCES})
add_library(hatch::bake ALIAS hatch_bake)
target_include_directories(hatch_bake
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${PROJECT_SOURCE_DIR}/shaders/bake)
target_compile_definitions(hatch_bake PRIVATE VK_NO_PROTOTYPES) # entry points: the dispatch table
target_link_libraries(hatch_bake PUBLIC hatch_tam PRIVATE $<BUILD_INTERFACE:hatch_bake_shaders> PkgConfig::OIIO
                      PNG::PNG Threads::Threads)
set_target_properties(hatch_bake PROPERTIES POSITION_INDEPENDENT_CODE ON)
hatch_warnings(hatch_bake)
