add_executable(hatch-bench-bake main.cpp)
target_link_libraries(hatch-bench-bake PRIVATE hatch::bake hatch::context)
hatch_warnings(hatch-bench-bake)
