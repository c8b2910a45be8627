# hatch_samples_common: the command-line plumbing shared by hatch-bake and hatch-render
# (failures and exit codes, flag splitting, --help formatting, main's error reporting, the
# headless context), and the benchmarks' GPU frame timer.
file(GLOB HATCH_SAMPLES_COMMON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(hatch_samples_common STATIC ${HATCH_SAMPLES_COMMON_SOURCES})
target_include_directories(hatch_samples_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(hatch_samples_common PUBLIC hatch::context hatch::hatch)
hatch_warnings(hatch_samples_common)
