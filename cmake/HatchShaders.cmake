# hatch_embed_shaders(target SOURCES a.comp b.comp INCLUDE_DIRS dir)
# Compiles GLSL to SPIR-V with glslangValidator at build time and embeds each module as a
# `const uint32_t hatch_spv_<name>[]` array in a generated header <hatch_spv/<name>.h>.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

function(hatch_embed_shaders target)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDE_DIRS" ${ARGN})
  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/hatch_spv)
  file(MAKE_DIRECTORY ${out_dir})
  set(include_flags "")
  set(depends "")
  foreach(dir ${ARG_INCLUDE_DIRS})
    list(APPEND include_flags -I${dir})
    file(GLOB headers CONFIGURE_DEPENDS ${dir}/*.h ${dir}/*.glsl)
    list(APPEND depends ${headers})
  endforeach()
  set(outputs "")
  foreach(src ${ARG_SOURCES})
    get_filename_component(name ${src} NAME)
    string(REPLACE "." "_" var ${name})
    set(out ${out_dir}/${var}.h)
    add_custom_command(
      OUTPUT ${out}
      COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.3 -Os ${include_flags}
              --vn hatch_spv_${var} -o ${out} ${src}
      DEPENDS ${src} ${depends}
      COMMENT "glslangValidator ${name}"
      VERBATIM)
    list(APPEND outputs ${out})
  endforeach()
  add_custom_target(${target}_spirv DEPENDS ${outputs})
  add_library(${target} INTERFACE)
  add_dependencies(${target} ${target}_spirv)
  target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>)
endfunction()
