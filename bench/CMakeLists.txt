# Benchmarks (Google Benchmark): build/bin/locogen_bench and build/bin/locogen_optimize_bench. See
# bench/README.md. Not built by default: `cmake --build build --target bench` builds both.
add_custom_target(bench)

# Gait design (the runtime's optimizer on the compiled kernels; no generator needed).
if(TARGET locogen_gait_optimization)
  add_executable(locogen_optimize_bench optimize_bench.cpp)
  target_link_libraries(locogen_optimize_bench PRIVATE locogen::gait_optimization locogen::builtin_models
                        benchmark::benchmark)
  locogen_target_warnings(locogen_optimize_bench)
  add_dependencies(bench locogen_optimize_bench)
endif()

# The Naive and Evalf baselines need the generator (GiNaC): the suite is built only with it.
if(NOT TARGET locogen_gen OR NOT TARGET locogen_core)
  message(STATUS "locogen_bench: needs the generator (LOCOGEN_BUILD_GENERATOR=ON); not built")
  return()
endif()
find_package(OpenMP COMPONENTS CXX)

# The naive baseline: the unsimplified expressions printed by GiNaC's C printer (naive_emitter.h),
# written by the bench's own tool and, for the evalf baseline, built into the benchmark.
add_library(locogen_naive STATIC naive_emitter.cpp)
target_include_directories(locogen_naive PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(locogen_naive PUBLIC locogen_core)
locogen_target_warnings(locogen_naive)
add_executable(locogen_naive_gen naive_main.cpp)
target_link_libraries(locogen_naive_gen PRIVATE locogen_naive CLI11::CLI11)
locogen_target_warnings(locogen_naive_gen)
set(naive_header ${CMAKE_CURRENT_BINARY_DIR}/naive_three_link_snake.h)
add_custom_command(OUTPUT ${naive_header}
  COMMAND $<TARGET_FILE:locogen_naive_gen> ${PROJECT_SOURCE_DIR}/models/three_link_snake.yaml
          --out ${naive_header} --display-path models/three_link_snake.yaml
  DEPENDS locogen_naive_gen ${PROJECT_SOURCE_DIR}/models/three_link_snake.yaml
  COMMENT "locogen: naive (GiNaC-printed, unsimplified) expressions of three_link_snake"
  VERBATIM)

add_executable(locogen_bench
  bench_main.cpp ratio_reporter.cpp floor.cpp naive_kernels.cpp evalf_baseline.cpp mixed_bench.cpp ${naive_header})
# The numeric baselines, and the tests' independent reference implementation (the baseline of the
# systems with momentum): the tests' libraries when the tests are built (each compiled once, with
# the same flags), compiled here otherwise.
if(TARGET locogen_numeric_baselines)
  target_link_libraries(locogen_bench PRIVATE locogen_numeric_baselines)
else()
  target_sources(locogen_bench PRIVATE numeric_baselines.cpp)
endif()
if(TARGET locogen_reference)
  target_link_libraries(locogen_bench PRIVATE locogen_reference)
else()
  target_sources(locogen_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/reference/reference.cpp
                                       ${PROJECT_SOURCE_DIR}/tests/reference/reference_dynamics.cpp)
endif()
# ${PROJECT_SOURCE_DIR}/tests: the numeric baselines differentiate with reference/dual.h; the mixed
# benchmarks use the reference and the models' hand-written chains (kernels/model_chains.h).
target_include_directories(locogen_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}
                           ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(locogen_bench PRIVATE locogen::three_link_snake locogen::builtin_models locogen_naive
                      benchmark::benchmark)
if(OpenMP_CXX_FOUND)
  target_link_libraries(locogen_bench PRIVATE OpenMP::OpenMP_CXX)
endif()
locogen_target_warnings(locogen_bench)
add_dependencies(bench locogen_bench)
# The printed GiNaC expressions are not ours to keep warning-free.
set_source_files_properties(naive_kernels.cpp PROPERTIES COMPILE_OPTIONS "-w")

# Recorded in the benchmark context (and bench/README.md): the flags every variant is compiled
# with. The generated kernels (model library) get the same build-type flags.
string(TOUPPER "${CMAKE_BUILD_TYPE}" bench_config)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${bench_config}}" bench_flags)
target_compile_definitions(locogen_bench PRIVATE
  "LOCOGEN_BENCH_COMPILER=\"${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}\""
  "LOCOGEN_BENCH_FLAGS=\"${bench_flags} (build type ${CMAKE_BUILD_TYPE})\"")
