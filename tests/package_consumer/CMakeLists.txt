# A tiny external project built against an installed hatch with find_package (run by the
# Package.FindPackageConsumer test).
cmake_minimum_required(VERSION 3.25)
project(hatch_package_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hatch 0.2 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hatch::bake hatch::context)
# A program that only renders: the renderer and the light TAM library, nothing else.
add_executable(render_consumer render_consumer.cpp)
target_link_libraries(render_consumer PRIVATE hatch::hatch hatch::tam)
# The form library (cross fields, stroke mappings), which brings Eigen3 through the package.
add_executable(form_consumer form_consumer.cpp)
target_link_libraries(form_consumer PRIVATE hatch::form)
