# locogen_target_sanitizers(target): instruments runtime, kernels and tests with LOCOGEN_SANITIZE
# (e.g. "address,undefined"). The generator stays uninstrumented (CLN leaks at start-up).
function(locogen_target_sanitizers target)
  if(LOCOGEN_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${LOCOGEN_SANITIZE} -fno-omit-frame-pointer
                           -fno-sanitize-recover=all -fno-sanitize=float-divide-by-zero)
    target_link_options(${target} PRIVATE -fsanitize=${LOCOGEN_SANITIZE})
  endif()
endfunction()
