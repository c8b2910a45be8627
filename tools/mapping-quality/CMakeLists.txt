# hatch-mapping-quality: renders models at one constant tone with each texture mapping and
# measures the strokes on screen (docs/real_models.md). The measures are a library
# (hatch_mapping_quality) so the tests check the estimator itself; main() and the command line
# are the program.
find_package(nlohmann_json REQUIRED CONFIG)

file(GLOB HATCH_MAPPING_QUALITY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hatch_mapping_quality STATIC ${HATCH_MAPPING_QUALITY_SOURCES})
target_include_directories(hatch_mapping_quality PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                                 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hatch_mapping_quality PUBLIC hatch::hatch hatch::bake hatch::context
                                                   hatch_assets hatch::form)
hatch_warnings(hatch_mapping_quality)

add_executable(hatch-mapping-quality cli/main.cpp cli/quality_options.cpp cli/quality_report.cpp)
target_include_directories(hatch-mapping-quality PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli)
target_link_libraries(hatch-mapping-quality PRIVATE hatch_mapping_quality hatch_samples_common
                                                    nlohmann_json::nlohmann_json)
hatch_warnings(hatch-mapping-quality)
