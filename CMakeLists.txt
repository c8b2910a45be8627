cmake_minimum_required(VERSION 3.25)
project(hatch VERSION 0.2.0 LANGUAGES CXX)

option(HATCH_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(HATCH_BUILD_SAMPLES "Build the sample programs" ${PROJECT_IS_TOP_LEVEL})
option(HATCH_INSTALL "Generate install rules" ${PROJECT_IS_TOP_LEVEL})
option(HATCH_WERROR "Treat compiler warnings as errors" OFF)
option(HATCH_BUILD_FUZZERS "Build the libFuzzer targets (clang; preset fuzz)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(HatchWarnings)
include(HatchShaders)

find_package(Vulkan REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(bake)
add_subdirectory(form)

if(HATCH_INSTALL)
  include(HatchInstall)
endif()

if(HATCH_BUILD_SAMPLES)
  add_subdirectory(samples)
  add_subdirectory(tools/mapping-quality) # needs the samples' model loader and CLI plumbing
endif()

if(HATCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(HATCH_BUILD_FUZZERS)
  if(NOT HATCH_BUILD_SAMPLES)
    message(FATAL_ERROR "HATCH_BUILD_FUZZERS needs HATCH_BUILD_SAMPLES (the CLI readers)")
  endif()
  add_subdirectory(fuzz)
endif()

if(HATCH_BUILD_SAMPLES) # figure programs for docs/
  add_subdirectory(tools/figures)
endif()
