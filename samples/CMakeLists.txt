add_subdirectory(hatch-bake)
add_subdirectory(bench-bake)
add_subdirectory(bench-render)
add_subdirectory(hatch-render)
