# locogen_target_warnings(target): the project's warning set; -Werror when LOCOGEN_WERROR.
# Generated kernels get the same set: fix the emitter, never the warning.
function(locogen_target_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                         -Wsign-conversion -Wnon-virtual-dtor -Wold-style-cast)
  # GCC 12 reports bogus -Wrestrict on std::string concatenation at -O2/-O3 (GCC bug 105329).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
  if(LOCOGEN_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()
