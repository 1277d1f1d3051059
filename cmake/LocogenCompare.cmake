# cmake -DACTUAL=<built file> -DEXPECTED=<committed snapshot> -P LocogenCompare.cmake
# Fails with a unified diff and the update command when the committed snapshot is stale.
if(NOT EXISTS ${EXPECTED})
  message(FATAL_ERROR "missing snapshot ${EXPECTED}\nrun: cmake --build build --target update_generated")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${ACTUAL} ${EXPECTED} RESULT_VARIABLE differ)
if(differ)
  execute_process(COMMAND diff -u ${EXPECTED} ${ACTUAL} OUTPUT_VARIABLE d ERROR_VARIABLE d)
  message(FATAL_ERROR "stale snapshot: ${EXPECTED} differs from the generator's output ${ACTUAL}\n"
                      "${d}\nrun: cmake --build build --target update_generated")
endif()
