# Tests: one CMakeLists.txt per test folder (added below), the helpers they share, and the labels
# that select tiers (docs/building.md):
#   quick              the edit loop (`ctest --preset quick`, under a minute): the in-process unit
#                      tests of every folder of generator/src and runtime/src
#   cli                the CLI's contract (tests/cli/contract.yaml, tests/optimize/contract.yaml,
#                      in process) and the few cases run as processes (the executable's wiring)
#   generator-process  tests that run locogen_gen or cmake as a process (snapshots, determinism)
#   accuracy           the kernels against 50-digit CLN values (tests/accuracy)
#   pdflatex           the LaTeX documents compiled (models/, tests/generator)
#   slow               the long end-to-end runs (the installed package, gait design through the CLI)
#   fuzz               the fuzz targets' seeds (the fuzz preset)
# The asan preset leaves out accuracy and generator-process (uninstrumented code only).
include(GoogleTest)

# locogen_gtest(NAME SOURCES src... [LIBS lib...] [LABEL label] [PREFIX prefix] [TIMEOUT s]
#               [DEFINITIONS def...] [UNINSTRUMENTED]): a GoogleTest executable and its discovered
# tests, with the project's warnings and sanitizers and LOCOGEN_SOURCE_DIR. UNINSTRUMENTED: the
# code the test exercises is the generator only (not instrumented by LOCOGEN_SANITIZE), so a
# sanitizer build does not build it (only its own test code would be instrumented). Test code is compiled with -O1 in
# optimized builds: it calls the kernels and libraries compiled with the build's own flags, and
# -O1 halves the compile time of the big test files without changing a floating-point result
# (no -ffast-math, no FMA contraction on x86-64 without -march).
function(locogen_gtest name)
  cmake_parse_arguments(ARG "UNINSTRUMENTED" "LABEL;PREFIX;TIMEOUT" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  if(ARG_UNINSTRUMENTED AND LOCOGEN_SANITIZE)
    return()
  endif()
  if(NOT ARG_LABEL)
    set(ARG_LABEL quick)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE LOCOGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${ARG_DEFINITIONS})
  target_compile_options(${name} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
  locogen_target_warnings(${name})
  locogen_target_sanitizers(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${ARG_PREFIX}" DISCOVERY_TIMEOUT 120
                       PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# The -D definitions of the output checks both scripts read, from the caller's ARG_* variables.
function(_locogen_output_checks out_var exit_code)
  set(defs -DEXIT_CODE=${exit_code})
  foreach(check STDOUT STDERR NOT_STDOUT)
    if(DEFINED ARG_${check})
      string(REGEX REPLACE "^NOT_(.*)" "\\1_NOT" var ${check})
      list(APPEND defs "-D${var}_REGEX=${ARG_${check}}")
    endif()
  endforeach()
  set(${out_var} ${defs} PARENT_SCOPE)
endfunction()

# locogen_cli_test(NAME EXIT_CODE [STDOUT re] [STDERR re] [NOT_STDOUT re] ARGS ...): runs the CLI
# from the source directory and checks exit code and output. The regexes must not contain
# square brackets (CMake list syntax); match them with '.'. In ARGS, <SEMI> is ';' and <EMPTY> an
# empty argument.
# Label: cli (the CLI's process-level contract), or generator-process when TOOL is another
# program (locogen_gen, cmake); LABELS replaces it (quick: the edit loop's few process-level cases).
function(locogen_cli_test name exit_code)
  cmake_parse_arguments(ARG "" "STDOUT;STDERR;NOT_STDOUT;TOOL" "ARGS;LABELS" ${ARGN})
  set(tool $<TARGET_FILE:locogen>)
  set(label cli)
  if(ARG_TOOL)
    set(tool ${ARG_TOOL})
    set(label generator-process)
  endif()
  if(ARG_LABELS)
    set(label ${ARG_LABELS})
  endif()
  _locogen_output_checks(defs ${exit_code})
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs}
                                -P ${PROJECT_SOURCE_DIR}/cmake/LocogenRunCheck.cmake ${tool} ${ARG_ARGS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "${label}")
endfunction()

# locogen_cli_contract(NAME FILE [SHARDS n]): the CLI contract FILE (its format: the top of
# tests/cli/contract.yaml) run in process by contract_test (tests/cli), split over n processes
# (GoogleTest sharding) that ctest runs in parallel: tests NAME.contract.0 ... , label cli.
function(locogen_cli_contract name file)
  cmake_parse_arguments(ARG "" "SHARDS" "" ${ARGN})
  if(NOT ARG_SHARDS)
    set(ARG_SHARDS 1)
  endif()
  math(EXPR last "${ARG_SHARDS} - 1")
  foreach(i RANGE ${last})
    add_test(NAME ${name}.contract.${i} COMMAND contract_test ${file})
    set_tests_properties(${name}.contract.${i} PROPERTIES LABELS cli TIMEOUT 900
                         ENVIRONMENT "GTEST_TOTAL_SHARDS=${ARG_SHARDS};GTEST_SHARD_INDEX=${i}")
  endforeach()
endfunction()

add_subdirectory(reference)
add_subdirectory(runtime)
add_subdirectory(kernels)
if(LOCOGEN_BUILD_GENERATOR)
  add_subdirectory(generator)
  add_subdirectory(cli)
endif()
add_subdirectory(optimize)
# The accuracy tests link the uninstrumented generator and are not run under the sanitizers: the
# asan preset does not build them.
option(LOCOGEN_BUILD_ACCURACY_TESTS "Build the accuracy tests against CLN (label accuracy)" ON)
if(LOCOGEN_BUILD_GENERATOR AND LOCOGEN_BUILD_ACCURACY_TESTS)
  add_subdirectory(accuracy)
endif()
add_subdirectory(fuzz)

# ---- the installed package, used out of tree (examples/custom_model) -------------------------
if(LOCOGEN_BUILD_GENERATOR)
  add_test(NAME example.custom_model
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/example -P ${PROJECT_SOURCE_DIR}/cmake/LocogenExample.cmake)
  set_tests_properties(example.custom_model PROPERTIES TIMEOUT 600 RUN_SERIAL TRUE LABELS slow)
endif()

# ---- in-tree examples -------------------------------------------------------------------------
add_subdirectory(${PROJECT_SOURCE_DIR}/examples/computed_torque ${CMAKE_CURRENT_BINARY_DIR}/computed_torque)
