# cmake -DNM=<nm> "-DLIBS=a.a;b.a" -P LocogenNoGinac.cmake
# Fails if any of the libraries references a GiNaC or CLN symbol.
foreach(lib ${LIBS})
  execute_process(COMMAND ${NM} -C --undefined-only ${lib} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${lib}")
  endif()
  if(syms MATCHES "GiNaC::|cln::")
    string(REGEX MATCH "[^\n]*(GiNaC::|cln::)[^\n]*" first "${syms}")
    message(FATAL_ERROR "${lib} needs GiNaC/CLN: ${first}")
  endif()
endforeach()
message(STATUS "no GiNaC or CLN symbols in: ${LIBS}")
