# Gait design (issue 13): the optimizer on the compiled kernels, the derivative kernels against CLN,
# and the CLI (optimize-gait against an independent simulate of the gait file it writes; bad input).
if(NOT TARGET locogen_gait_optimization)
  return()
endif()

# NLopt directly too: the order-1 check refines a brute-force grid with derivative-free COBYLA.
locogen_gtest(gait_optimization_test SOURCES gait_optimization_test.cpp PREFIX "optimize."
              LIBS locogen::gait_optimization locogen::builtin_models NLopt::nlopt)

if(LOCOGEN_BUILD_GENERATOR AND NOT LOCOGEN_SANITIZE)
  # Links the generator (GiNaC/CLN) and is not instrumented itself (as tests/accuracy): a sanitizer
  # build does not build it.
  add_executable(jacobian_cln_test jacobian_cln_test.cpp)
  target_link_libraries(jacobian_cln_test PRIVATE locogen_core locogen::builtin_models GTest::gtest_main)
  target_compile_definitions(jacobian_cln_test PRIVATE LOCOGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  locogen_target_warnings(jacobian_cln_test)
  gtest_discover_tests(jacobian_cln_test TEST_PREFIX "optimize." DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 LABELS quick)
endif()

if(NOT TARGET locogen)
  return()
endif()
locogen_gtest(optimization_plots_test SOURCES optimization_plots_test.cpp PREFIX "optimize." LIBS locogen_cli_commands)

# The paper's snake, efficiency along x, mass metric, order 2, 8 starts (the issue's acceptance run),
# and the report of its gait file and JSON.
add_test(NAME optimize.cli.paper_snake_vs_simulate
  COMMAND ${CMAKE_COMMAND} -DLOCOGEN=$<TARGET_FILE:locogen> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out
          -DMODEL=three_link_snake -DORDER=2 -DSTARTS=8 -DREPORT=ON
          -P ${CMAKE_CURRENT_SOURCE_DIR}/optimize_vs_simulate.cmake)
# The five-link snake (four shape variables, every pair's height function): a feasible gait that
# simulate reproduces; SLSQP stalls next to its singular set (docs/gait-optimization.md).
add_test(NAME optimize.cli.five_link_vs_simulate
  COMMAND ${CMAKE_COMMAND} -DLOCOGEN=$<TARGET_FILE:locogen> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/out
          -DMODEL=five_link_snake -DORDER=1 -DSTARTS=2 -DSTEPS=200 -DCONVERGED=OFF
          -P ${CMAKE_CURRENT_SOURCE_DIR}/optimize_vs_simulate.cmake)
add_test(NAME optimize.cli.seed COMMAND ${CMAKE_COMMAND} -DLOCOGEN=$<TARGET_FILE:locogen>
                                        -P ${CMAKE_CURRENT_SOURCE_DIR}/seed_determinism.cmake)
add_test(NAME optimize.cli.sweep_report COMMAND ${CMAKE_COMMAND} -DLOCOGEN=$<TARGET_FILE:locogen>
         -DWORK=${CMAKE_CURRENT_BINARY_DIR}/sweep -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep_report.cmake)
set_tests_properties(optimize.cli.paper_snake_vs_simulate optimize.cli.five_link_vs_simulate optimize.cli.seed
                     optimize.cli.sweep_report PROPERTIES TIMEOUT 300 LABELS "cli;slow")
# The optimizer's CLI contract (contract.yaml), in process (tests/cli/contract_test.cpp).
locogen_cli_contract(optimize ${CMAKE_CURRENT_SOURCE_DIR}/contract.yaml SHARDS 2)
