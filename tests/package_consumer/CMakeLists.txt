# A tiny external project built against an installed hatch with find_package (run by the
# Package.FindPackageConsumer test).
cmake_minimum_required(VERSION 3.25)
project(hatch_package_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(hatch 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE hatch::bake hatch::context)
