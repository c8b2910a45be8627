add_executable(hatch-bench-render main.cpp single_slot_area.cpp skinned_copy.cpp)
target_link_libraries(hatch-bench-render PRIVATE hatch_render_scene hatch::bake hatch::context
                      hatch_samples_common)
target_compile_definitions(hatch-bench-render PRIVATE
  HATCH_SAMPLE_SCENE="${PROJECT_SOURCE_DIR}/scenes/sample.json")
hatch_warnings(hatch-bench-render)
