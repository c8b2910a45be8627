add_executable(hatch-bench-gif main.cpp)
target_link_libraries(hatch-bench-gif PRIVATE hatch_render_scene) # and OpenImageIO through it
target_compile_definitions(hatch-bench-gif PRIVATE
  HATCH_BENCH_GIF_DEFAULT="${PROJECT_SOURCE_DIR}/docs/images/viewer_rebake.gif")
hatch_warnings(hatch-bench-gif)
