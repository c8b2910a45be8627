# libFuzzer targets (HATCH_BUILD_FUZZERS, preset "fuzz": clang with ASan + UBSan). Each reads
# untrusted bytes through one reader; scripts/fuzz.sh makes their seed corpora and runs each
# for a bounded time (docs/security.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HATCH_BUILD_FUZZERS needs clang (libFuzzer): use the fuzz preset")
endif()

function(hatch_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  hatch_warnings(${name})
endfunction()

hatch_fuzzer(fuzz_ktx2 hatch::bake)
hatch_fuzzer(fuzz_spec_text hatch::bake)
hatch_fuzzer(fuzz_stroke_image hatch::bake)
hatch_fuzzer(fuzz_scene_json hatch_render_scene)
hatch_fuzzer(fuzz_light_value hatch_render_scene)
hatch_fuzzer(fuzz_model_prescan hatch_assets)
target_include_directories(fuzz_model_prescan PRIVATE ${PROJECT_SOURCE_DIR}/samples/assets/src)
