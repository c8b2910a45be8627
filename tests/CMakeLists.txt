find_package(GTest REQUIRED)
include(GoogleTest)

# Shared test support: the validation-checked Vulkan context and helpers.
file(GLOB HATCH_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(hatch_test_support STATIC ${HATCH_TEST_SUPPORT})
target_include_directories(hatch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO) # image_compare reads/writes PNGs
target_link_libraries(hatch_test_support PUBLIC hatch_bake hatch_context hatch_form GTest::gtest
                                         PRIVATE PkgConfig::OIIO)
# White-box tests (stroke_raster_test, texture_layout_test) include private headers.
target_include_directories(hatch_test_support PUBLIC ${PROJECT_SOURCE_DIR}/bake/src
                                                     ${PROJECT_SOURCE_DIR}/shaders/bake
                                                     ${PROJECT_SOURCE_DIR}/engine/src)
target_compile_definitions(hatch_test_support PUBLIC
  HATCH_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  HATCH_BINARY_DIR="${PROJECT_BINARY_DIR}")

# One executable per *_test.cpp file.
file(GLOB HATCH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${HATCH_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^mapping_quality_" AND NOT TARGET hatch_mapping_quality)
    continue() # the tool is built with the samples
  endif()
  if(name STREQUAL "gif_encoder_test" AND NOT TARGET hatch_render_scene)
    continue() # the encoder is hatch-render's, built with the samples
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hatch_test_support GTest::gtest_main)
  if(name STREQUAL "gif_encoder_test")
    target_link_libraries(${name} PRIVATE hatch_render_scene PkgConfig::OIIO)
  endif()
  hatch_warnings(${name})
  if(name MATCHES "^(render_cli|render_import_cli|hostile_cli|viewer_controls)_test$" AND TARGET hatch-render)
    add_dependencies(${name} hatch-render)
  endif()
  if(name MATCHES "^(assets|assets_import|hostile_assets)_test$")
    target_link_libraries(${name} PRIVATE hatch_assets)
  endif()
  if(name MATCHES "^(hostile_assets|message_text)_test$")
    # White box: the model pre-scan; the samples' message escaping.
    target_link_libraries(${name} PRIVATE hatch_samples_common)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/samples/assets/src)
  endif()
  if(name STREQUAL "assets_skin_convert_test")
    # White box: the model loader's private convertSkin on assimp meshes built by hand.
    find_package(assimp REQUIRED CONFIG)
    target_link_libraries(${name} PRIVATE hatch_assets assimp::assimp)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/samples/assets/src)
  endif()
  if(name MATCHES "^mapping_quality_")
    find_package(nlohmann_json REQUIRED CONFIG) # the CLI test reads the JSON table
    target_link_libraries(${name} PRIVATE hatch_mapping_quality nlohmann_json::nlohmann_json)
    if(TARGET hatch-mapping-quality)
      add_dependencies(${name} hatch-mapping-quality)
      target_compile_definitions(${name} PRIVATE
        HATCH_MAPPING_QUALITY_EXE="$<TARGET_FILE:hatch-mapping-quality>")
    endif()
  endif()
  if(name STREQUAL "render_scene_test" AND TARGET hatch-render)
    add_dependencies(${name} hatch-render)
  endif()
  if(name MATCHES "^(cli|hostile_cli)_test$" AND TARGET hatch-bake)
    add_dependencies(${name} hatch-bake)
    target_compile_definitions(${name} PRIVATE HATCH_BAKE_EXE="$<TARGET_FILE:hatch-bake>")
  endif()
  gtest_discover_tests(${name}
    PROPERTIES ENVIRONMENT "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json"
    DISCOVERY_TIMEOUT 60)
endforeach()

# Formatting is part of the suite: every C++ source must match .clang-format.
find_program(CLANG_FORMAT clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE HATCH_FORMATTED_SOURCES CONFIGURE_DEPENDS
    ${PROJECT_SOURCE_DIR}/engine/*.cpp ${PROJECT_SOURCE_DIR}/engine/*.hpp
    ${PROJECT_SOURCE_DIR}/bake/*.cpp ${PROJECT_SOURCE_DIR}/bake/*.hpp
    ${PROJECT_SOURCE_DIR}/form/*.cpp ${PROJECT_SOURCE_DIR}/form/*.hpp
    ${PROJECT_SOURCE_DIR}/samples/*.cpp ${PROJECT_SOURCE_DIR}/samples/*.hpp
    ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.hpp
    ${PROJECT_SOURCE_DIR}/tools/mapping-quality/*.cpp ${PROJECT_SOURCE_DIR}/tools/mapping-quality/*.hpp
    ${PROJECT_SOURCE_DIR}/shaders/*.h)
  add_test(NAME ClangFormat.SourcesAreFormatted
    COMMAND ${CLANG_FORMAT} --dry-run --Werror ${HATCH_FORMATTED_SOURCES})
endif()

# Packaging: install the build tree and build an external project with find_package(hatch).
if(HATCH_INSTALL)
  add_test(NAME Package.FindPackageConsumer
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test "-DCXX_FLAGS=${CMAKE_CXX_FLAGS}"
            -P ${PROJECT_SOURCE_DIR}/cmake/TestPackage.cmake)
endif()

# The stand-in host engine (samples/engine-integration), run end to end under validation.
if(TARGET engine_integration_test)
  if(NOT TARGET PkgConfig::OIIO)
    pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  endif()
  target_link_libraries(engine_integration_test PRIVATE PkgConfig::OIIO)
  if(TARGET hatch-engine-integration)
    add_dependencies(engine_integration_test hatch-engine-integration)
    target_compile_definitions(engine_integration_test PRIVATE
      HATCH_ENGINE_INTEGRATION_EXE="$<TARGET_FILE:hatch-engine-integration>")
  endif()
endif()

# Every C++ block of the embedding and rendering docs is compiled (an object library in the
# build), and the test rebuilds it, so a documented example that stops compiling fails CI.
include(HatchDocSnippets)
hatch_doc_snippets(TARGET doc_snippets
  DOCS ${PROJECT_SOURCE_DIR}/docs/embedding.md ${PROJECT_SOURCE_DIR}/docs/rendering.md)
add_test(NAME Docs.CodeBlocksCompile
  COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target doc_snippets)

# A drag source for the XDND protocol (tests/xdnd_drop): ViewerInput drops files on the
# viewer's window with it. Built where Xlib is (libx11-dev).
find_package(X11 QUIET)
if(X11_FOUND AND TARGET viewer_input_test)
  add_executable(hatch-test-xdnd-drop ${CMAKE_CURRENT_SOURCE_DIR}/xdnd_drop/xdnd_drop.cpp)
  target_link_libraries(hatch-test-xdnd-drop PRIVATE X11::X11)
  hatch_warnings(hatch-test-xdnd-drop)
  add_dependencies(viewer_input_test hatch-test-xdnd-drop)
  target_compile_definitions(viewer_input_test PRIVATE
    HATCH_XDND_DROP_EXE="$<TARGET_FILE:hatch-test-xdnd-drop>")
endif()

# hatch-viewer end to end under xvfb-run (skipped where xvfb-run or the viewer is missing).
foreach(viewer_suite viewer_test viewer_controls_test viewer_input_test)
  if(TARGET ${viewer_suite})
    if(NOT TARGET PkgConfig::OIIO)
      pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
    endif()
    target_link_libraries(${viewer_suite} PRIVATE PkgConfig::OIIO)
    if(TARGET hatch-viewer)
      add_dependencies(${viewer_suite} hatch-viewer)
      target_compile_definitions(${viewer_suite} PRIVATE
        HATCH_VIEWER_EXE="$<TARGET_FILE:hatch-viewer>")
    endif()
  endif()
endforeach()

# The fault-injection Vulkan layer (tests/fault_layer) and the end-to-end fault tests that run
# hatch-bake and hatch-render under it.
add_library(hatch_fault_layer MODULE ${CMAKE_CURRENT_SOURCE_DIR}/fault_layer/fault_layer.cpp)
target_include_directories(hatch_fault_layer PRIVATE ${Vulkan_INCLUDE_DIRS})
set_target_properties(hatch_fault_layer PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                   OUTPUT_NAME VkLayer_hatch_fault_injection)
hatch_warnings(hatch_fault_layer)
set(HATCH_FAULT_LAYER_DIR ${CMAKE_CURRENT_BINARY_DIR}/fault_layer)
file(GENERATE OUTPUT ${HATCH_FAULT_LAYER_DIR}/VkLayer_hatch_fault_injection.json CONTENT
"{
  \"file_format_version\": \"1.1.2\",
  \"layer\": {
    \"name\": \"VK_LAYER_HATCH_fault_injection\",
    \"type\": \"GLOBAL\",
    \"library_path\": \"$<TARGET_FILE:hatch_fault_layer>\",
    \"api_version\": \"1.3.0\",
    \"implementation_version\": \"1\",
    \"description\": \"hatch tests: out-of-memory and device-lost faults at the Nth call\"
  }
}
")
if(TARGET vulkan_fault_cli_test)
  add_dependencies(vulkan_fault_cli_test hatch_fault_layer)
  if(TARGET hatch-bake)
    add_dependencies(vulkan_fault_cli_test hatch-bake hatch-render)
    target_compile_definitions(vulkan_fault_cli_test PRIVATE
      HATCH_BAKE_EXE="$<TARGET_FILE:hatch-bake>" HATCH_FAULT_LAYER_DIR="${HATCH_FAULT_LAYER_DIR}")
  endif()
endif()

# hatch-viewer's scene files, scripts, presets and animation (viewer_script_test): the scene
# writer and hatch-render's reader in-process, the viewer and hatch-render under xvfb-run.
if(TARGET viewer_script_test)
  if(NOT TARGET PkgConfig::OIIO)
    pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
  endif()
  target_sources(viewer_script_test PRIVATE
    ${PROJECT_SOURCE_DIR}/samples/hatch-viewer/viewer_presets.cpp)
  target_include_directories(viewer_script_test PRIVATE ${PROJECT_SOURCE_DIR}/samples/hatch-viewer)
  target_compile_definitions(viewer_script_test PRIVATE
    HATCH_VIEWER_PRESET_DIR="${PROJECT_SOURCE_DIR}/docs/figures/thesis")
  target_link_libraries(viewer_script_test PRIVATE PkgConfig::OIIO hatch_render_scene)
  if(TARGET hatch-render)
    add_dependencies(viewer_script_test hatch-render)
  endif()
  if(TARGET hatch-viewer)
    add_dependencies(viewer_script_test hatch-viewer)
    target_compile_definitions(viewer_script_test PRIVATE
      HATCH_VIEWER_EXE="$<TARGET_FILE:hatch-viewer>")
  endif()
endif()
# GPU-assisted validation (shader instrumentation by the validation layer) on lavapipe: the
# renderer's suites again under it, and the check that the layer really instrumented the device.
# Suites that bake on the GPU are not among them: the layer's instrumented copy of the bake's
# control shader is invalid SPIR-V ("Invalid back or cross-edge in the CFG") and lavapipe
# refuses it (docs/testing.md, "GPU-assisted validation").
set(HATCH_GPU_ASSISTED_SUITES gpu_assisted_test renderer_test renderer_frames_test
                              renderer_cutout_test renderer_vertex_colors_test render_golden_test
                              skinning_test)
foreach(suite ${HATCH_GPU_ASSISTED_SUITES})
  if(TARGET ${suite})
    add_test(NAME GpuAssistedValidation.${suite} COMMAND ${suite})
    set_tests_properties(GpuAssistedValidation.${suite} PROPERTIES ENVIRONMENT
      "VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json;HATCH_GPU_ASSISTED_VALIDATION=1")
  endif()
endforeach()
