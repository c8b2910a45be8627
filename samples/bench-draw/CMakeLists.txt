add_executable(hatch-bench-draw main.cpp many_items.cpp)
target_link_libraries(hatch-bench-draw PRIVATE hatch::bake hatch::context hatch_samples_common)
hatch_warnings(hatch-bench-draw)
