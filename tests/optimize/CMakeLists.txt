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
set(snake --model three_link_snake --objective efficiency --direction x)
locogen_cli_test(optimize.cli.initial 0 STDOUT "\"converged\":true"
                 ARGS optimize-gait ${snake} --order 1 --starts 1 --steps 100
                      --initial "alpha1 = 0.8 + 0.3*cos(t)<SEMI> alpha2 = -0.5 + 0.3*sin(t)")
# Never a non-finite value: DumpJson prints NaN and inf as null, and no value may read nan or inf
# (the class [][:,] holds the characters a JSON value follows; its brackets balance, as CMake's
# list handling needs).
locogen_cli_test(optimize.cli.work_bound 0 STDOUT "\"converged\":false.*\"status\":\"evaluation limit reached\""
                 NOT_STDOUT "[][:,](null|-?nan|-?inf)"
                 ARGS optimize-gait ${snake} --order 2 --starts 1 --steps 100 --max-evaluations 2)
# "evaluations" is what --max-evaluations bounds (NLopt's count per start), the objective
# evaluations with gradient beside it.
locogen_cli_test(optimize.cli.evaluations_are_the_bound 0 STDOUT "\"evaluations\":2,\"objective_evaluations\":[0-2],"
                 ARGS optimize-gait ${snake} --order 2 --starts 1 --steps 100 --max-evaluations 2)
# A --spec model: derived in-process and evaluated in CLN (one start after the other).
locogen_cli_test(optimize.cli.spec 0 STDOUT "\"model\":\"three_link_snake\".*\"starts\":2"
                 ARGS optimize-gait --spec models/three_link_snake.yaml --objective efficiency --direction x
                      --order 1 --starts 2 --steps 20 --max-evaluations 3)
locogen_cli_test(optimize.cli.massless_identity 0 STDOUT "\"model\":\"massless_snake\",.*\"metric\":\"identity\""
                 ARGS optimize-gait --spec tests/specs/good/massless.yaml --objective efficiency --direction x
                      --metric identity --order 1 --starts 1 --steps 20 --max-evaluations 3)
# An infeasible initial gait is only a start: another start's optimum, with a warning.
locogen_cli_test(optimize.cli.infeasible_initial_warning 0 STDOUT "\"converged\":true"
                 STDERR "warning: the initial gait is infeasible \\(its normalized determinant falls to 0 < --min-det 0.05"
                 ARGS optimize-gait ${snake} --order 1 --starts 3 --steps 100
                      --initial "alpha1 = sin(t)<SEMI> alpha2 = sin(t)")

# Bad input: exit 2 with `locogen: error:` and the reason, never NaN. Gait and spec files report
# FILE:LINE:COL: error: as simulate does.
function(optimize_bad name stderr)
  locogen_cli_test(optimize.cli.${name} 2 STDERR "${stderr}" ARGS optimize-gait ${ARGN})
endfunction()
set(e "^locogen: error: ")
optimize_bad(infeasible "${e}no feasible gait found for --bound 2.5: .*no random gait"
             ${snake} --starts 2 --steps 20 --min-det 0.9 --max-evaluations 20)
optimize_bad(infeasible_initial "${e}no feasible gait found.*the initial gait is infeasible: its normalized determinant"
             ${snake} --starts 1 --steps 20 --min-det 0.9 --max-evaluations 20
             --initial "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)")
optimize_bad(momentum "${e}model snakeboard is a mixed system .*needs three wheel constraints"
             --model snakeboard --objective displacement --direction x)
optimize_bad(no_shape "${e}model chaplygin_sleigh has 0 shape variable.s.: a gait needs at least two"
             --model chaplygin_sleigh --objective displacement --direction x)
optimize_bad(massless "${e}model massless_snake has no mass-matrix \\(no link masses\\): use --metric identity"
             --spec tests/specs/good/massless.yaml --objective efficiency --direction x)
optimize_bad(unknown_model "${e}unknown model 'nosuch'" --model nosuch --objective displacement --direction x)
optimize_bad(no_model "${e}give exactly one of --model NAME or --spec SPEC" --objective displacement --direction x)
optimize_bad(objective "${e}--objective must be displacement or efficiency"
             --model three_link_snake --objective speed --direction x)
optimize_bad(direction "${e}--direction must be x, y or theta"
             --model three_link_snake --objective displacement --direction z)
optimize_bad(metric "${e}--metric must be mass or identity" ${snake} --metric riemann)
optimize_bad(min_det "${e}--min-det must be in" ${snake} --min-det 1.5)
optimize_bad(min_det_zero "${e}--min-det must be in" ${snake} --min-det 0)
optimize_bad(order "${e}--order must be in 1..16" ${snake} --order 0)
optimize_bad(bound "${e}--bound: 'nan' is not a finite number" ${snake} --bound nan)
optimize_bad(bound_range "${e}--bound must be in" ${snake} --bound -1)
optimize_bad(starts "${e}--starts must be in 1..1000" ${snake} --starts 0)
optimize_bad(steps "${e}--steps must be in 1..1000000" ${snake} --steps 0)
optimize_bad(max_evaluations "${e}--max-evaluations must be in" ${snake} --max-evaluations 0)
optimize_bad(seed_negative "${e}--seed: '-1' is not a whole number" ${snake} --seed -1)
optimize_bad(param "${e}unknown parameter 'nosuch'" ${snake} --param nosuch=1)
optimize_bad(param_value "${e}invalid parameters: parameter 'L' must be > 0" ${snake} --param L=-1)
optimize_bad(sweep "${e}--sweep-bound: every bound must be in" ${snake} --sweep-bound 1,-2)
optimize_bad(sweep_nan "${e}--sweep-bound: 'nan' is not a finite number" ${snake} --sweep-bound 1,nan)
optimize_bad(out_dir "${e}--out: directory /nonexistent-locogen-dir does not exist"
             ${snake} --out /nonexistent-locogen-dir/g.yaml)
optimize_bad(out_empty "${e}--out: .*empty" ${snake} --out <EMPTY>)
optimize_bad(sweep_empty "${e}--sweep-bound: .*empty" ${snake} --sweep-bound <EMPTY>)
# A sweep writes FILE-1.yaml, ...: a file of the user's of that name stays (exit 2 before any work)
# unless --force.
locogen_cli_scenario(optimize.cli.sweep_file_exists 2 STDERR "${e}--out: the sweep writes .*sw-1.yaml .. .*sw-2.yaml, and .*sw-1.yaml exists.*--force"
                     USER_FILES sw-1.yaml UNCHANGED sw-1.yaml
                     ARGS optimize-gait ${snake} --sweep-bound 0.5,1 --out <WORK>/sw.yaml)
optimize_bad(initial_both "${e}give at most one of --initial and --initial-file"
             ${snake} --initial "alpha1 = 0<SEMI> alpha2 = 0" --initial-file g.yaml)
optimize_bad(initial_names "${e}--gait: unknown name 'beta'" ${snake} --initial "beta = sin(t)")
optimize_bad(initial_undefined "${e}the initial gait: the gait's derivative is undefined at t = 0 "
             ${snake} --initial "alpha1 = sqrt(sin(t))<SEMI> alpha2 = 0")
optimize_bad(initial_file "nonexistent-gait.yaml: error: cannot read gait file"
             ${snake} --initial-file nonexistent-gait.yaml)
# report --optimization: a file that is not an optimize-gait result.
locogen_cli_test(optimize.cli.report_bad_json 2
                 STDERR "${e}--optimization: .*CMakeLists.txt: not a locogen optimize-gait result: not a JSON object"
                 ARGS report --model three_link_snake --optimization tests/optimize/CMakeLists.txt
                      --out ${CMAKE_CURRENT_BINARY_DIR}/report_bad_json)
