# Programs that render the figures of docs/ with the project's own code (not installed).
add_executable(hatch-figure-column-skipping column_skipping.cpp)
target_link_libraries(hatch-figure-column-skipping PRIVATE hatch::bake hatch::context)
hatch_warnings(hatch-figure-column-skipping)
