# cmake -DTOOL=<locogen_gen> -DSPEC=<spec> -DDISPLAY=<path> -DMODEL=<m> -DRUNS=<n> -DWORK=<dir>
#       -P LocogenDeterminism.cmake
# Regenerates the model RUNS times in fresh processes (so GiNaC's address-seeded hashing differs)
# and requires byte-identical output.
file(REMOVE_RECURSE ${WORK})
set(files ${MODEL}_kernels.h ${MODEL}_kernels-inl.h ${MODEL}_kernels.cpp ${MODEL}.tex)
foreach(run RANGE 1 ${RUNS})
  execute_process(COMMAND ${TOOL} derive ${SPEC} --out ${WORK}/run${run} --display-path ${DISPLAY}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "generator failed (run ${run}): ${err}")
  endif()
  if(run GREATER 1)
    foreach(f ${files})
      execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/run1/${f} ${WORK}/run${run}/${f}
                      RESULT_VARIABLE differ)
      if(differ)
        execute_process(COMMAND diff -u ${WORK}/run1/${f} ${WORK}/run${run}/${f} OUTPUT_VARIABLE d)
        message(FATAL_ERROR "non-deterministic output: ${f} differs between run 1 and run ${run}\n${d}")
      endif()
    endforeach()
  endif()
endforeach()
message(STATUS "${RUNS} runs, byte-identical")
