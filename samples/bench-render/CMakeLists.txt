add_executable(hatch-bench-render main.cpp)
target_link_libraries(hatch-bench-render PRIVATE hatch::bake hatch::context)
hatch_warnings(hatch-bench-render)
