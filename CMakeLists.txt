cmake_minimum_required(VERSION 3.25)
project(locogen VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Symbolic-to-code generator for the geometric mechanics of nonholonomic locomotion")

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(LOCOGEN_BUILD_GENERATOR "Build the GiNaC generator and the CLI" ON)
option(LOCOGEN_USE_COMMITTED_KERNELS "Compile the built-in models from generated/ (the snapshot.* tests regenerate and compare); OFF: derive them during the build" ON)
option(LOCOGEN_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(LOCOGEN_BUILD_BENCH "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(LOCOGEN_WERROR "Treat warnings as errors" ${PROJECT_IS_TOP_LEVEL})
set(LOCOGEN_SANITIZE "" CACHE STRING "Sanitizers for runtime, kernels and tests, e.g. address,undefined")

if(LOCOGEN_BUILD_TESTS)
  enable_testing()
endif()

include(LocogenWarnings)
include(LocogenSanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED CONFIG)  # header-only: Boost.Odeint in the runtime's simulator
# Gait design (runtime/src/gait_optimization/, `locogen optimize-gait`): NLopt's SLSQP, starts in parallel.
find_package(NLopt 2.6 REQUIRED CONFIG)
find_package(OpenMP COMPONENTS CXX)
if(LOCOGEN_BUILD_GENERATOR)
  find_package(GiNaC 1.8 REQUIRED)
  find_package(yaml-cpp REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json 3.10 REQUIRED)
  find_package(Threads REQUIRED)  # the derive progress report
endif()

add_subdirectory(runtime)
if(LOCOGEN_BUILD_GENERATOR)
  add_subdirectory(generator)
  locogen_sanitizer_leak_suppressions(locogen_spec)  # every program that links GiNaC/CLN
endif()
include(LocogenGenerate)
add_subdirectory(models)
if(LOCOGEN_BUILD_GENERATOR)
  add_subdirectory(cli)
endif()

if(LOCOGEN_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
# The benchmarks are not part of `all`: `cmake --build build --target bench` (CI's benchmark stage).
if(LOCOGEN_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench EXCLUDE_FROM_ALL)
  endif()
endif()

include(LocogenInstall)
