# The runtime (Eigen only).
locogen_gtest(runtime_test SOURCES se2_test.cpp LIBS locogen::runtime)
locogen_gtest(expression_test SOURCES expression_test.cpp LIBS locogen::runtime)
locogen_gtest(gait_test SOURCES gait_test.cpp LIBS locogen::runtime)  # counts allocations: its own binary

# The runtime and the generated kernels must link without GiNaC or CLN.
add_test(NAME runtime.no_ginac_symbols
  COMMAND ${CMAKE_COMMAND} -DNM=${CMAKE_NM} "-DLIBS=$<TARGET_FILE:locogen_runtime>;$<TARGET_FILE:locogen_model_three_link_snake>;$<TARGET_FILE:locogen_builtin_models>"
          -P ${PROJECT_SOURCE_DIR}/cmake/LocogenNoGinac.cmake)
set_tests_properties(runtime.no_ginac_symbols PROPERTIES LABELS quick)
