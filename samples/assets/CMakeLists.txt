# hatch_assets: model files (glTF 2.0, OBJ, Collada, DirectX .X, ... through assimp) and their
# base-colour textures (through OpenImageIO) as hatch::MeshData parts, for the sample programs
# and tests. Outside the library proper: hatch::hatch never links it.
find_package(assimp REQUIRED CONFIG)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json REQUIRED CONFIG) # the glTF pre-scan (model_prescan_gltf.cpp)

file(GLOB HATCH_ASSETS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hatch_assets STATIC ${HATCH_ASSETS_SOURCES})
target_include_directories(hatch_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                        PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hatch_assets PUBLIC hatch::hatch PRIVATE hatch::bake assimp::assimp PkgConfig::OIIO
                                           nlohmann_json::nlohmann_json)
hatch_warnings(hatch_assets)
