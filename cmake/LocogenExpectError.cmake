# cmake -DTOOL=... -DSPEC=... -DEXPECT=regex -DEXIT_CODE=n -P LocogenExpectError.cmake
# Runs `TOOL derive SPEC --out <tmp>` and checks the exit code and that stderr matches EXPECT.
set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/expect_error_out)
execute_process(COMMAND ${TOOL} derive ${SPEC} --out ${out_dir}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL ${EXIT_CODE})
  message(FATAL_ERROR "expected exit code ${EXIT_CODE}, got '${rc}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}':\n${err}")
endif()
if(err MATCHES "terminate called|Segmentation|Aborted|what\\(\\)")
  message(FATAL_ERROR "the tool crashed:\n${err}")
endif()
