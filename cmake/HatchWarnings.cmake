# hatch_warnings(target): the project's warning set; -Werror when HATCH_WERROR is on.
function(hatch_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion
                                           # Vulkan structs are written {sType} and filled field by field
                                           -Wno-missing-field-initializers)
  if(HATCH_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
