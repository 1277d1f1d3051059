# Fuzz targets (libFuzzer, clang): wired by this file.
#
#   cmake -S . -B build/fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DLOCOGEN_BUILD_FUZZ=ON \
#         -DLOCOGEN_BUILD_BENCH=OFF -DCMAKE_BUILD_TYPE=RelWithDebInfo
#   cmake --build build/fuzz --target fuzz_targets
#   tests/fuzz/run.sh build/fuzz 60        # seconds per target; fails on any finding
#
# fuzz_spec_parser   generator/src/spec (ParseSpecText: YAML -> validated ModelSpec)
# fuzz_expression    runtime expression language (--gait / --torque assignments)
# fuzz_gait_file     gait files (--gait-file), YAML + expressions
#
# Our sources are compiled into each target with -fsanitize=fuzzer,address,undefined; GiNaC, CLN
# and yaml-cpp are the uninstrumented system libraries (libstdc++ ABI, which Debian's clang uses).
option(LOCOGEN_BUILD_FUZZ "Build the libFuzzer targets (needs clang and libclang-rt-<ver>-dev)" OFF)
if(NOT LOCOGEN_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LOCOGEN_BUILD_FUZZ=ON needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
if(NOT LOCOGEN_BUILD_GENERATOR)
  message(FATAL_ERROR "LOCOGEN_BUILD_FUZZ=ON needs LOCOGEN_BUILD_GENERATOR=ON (GiNaC, yaml-cpp)")
endif()

set(LOCOGEN_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)

function(locogen_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "SOURCES;INCLUDES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${ARG_INCLUDES})
  target_compile_options(${name} PRIVATE ${LOCOGEN_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS})
  locogen_target_warnings(${name})
endfunction()

set(src ${PROJECT_SOURCE_DIR})
get_target_property(spec_sources locogen_spec SOURCES)  # relative to generator/
list(TRANSFORM spec_sources PREPEND ${src}/generator/)
set(expression_sources ${src}/runtime/src/expression.cpp ${src}/runtime/src/expression_eval.cpp ${src}/runtime/src/gait.cpp ${src}/runtime/src/text.cpp)
locogen_fuzz_target(fuzz_spec_parser
  SOURCES fuzz_spec_parser.cpp ${spec_sources} ${src}/runtime/src/text.cpp
  INCLUDES ${src}/generator/include ${src}/runtime/include
  LIBS GiNaC::GiNaC yaml-cpp Eigen3::Eigen)
locogen_fuzz_target(fuzz_expression
  SOURCES fuzz_expression.cpp ${expression_sources}
  INCLUDES ${src}/runtime/include)
locogen_fuzz_target(fuzz_gait_file
  SOURCES fuzz_gait_file.cpp ${src}/cli/src/gait_file.cpp ${spec_sources} ${expression_sources}
  INCLUDES ${src}/generator/include ${src}/cli/src ${src}/runtime/include
  LIBS GiNaC::GiNaC yaml-cpp Eigen3::Eigen)
add_custom_target(fuzz_targets DEPENDS fuzz_spec_parser fuzz_expression fuzz_gait_file)

# ctest: every seed (the corpora of good, bad and unsupported specs, gaits, expression seeds) run
# once through its target under ASan/UBSan/LSan: a fast regression check of every input a fuzzer
# ever found (they are in the corpora). The bounded fuzzing itself is tests/fuzz/run.sh.
file(GLOB fuzz_spec_seeds CONFIGURE_DEPENDS ${src}/models/*.yaml ${src}/tests/specs/good/*.yaml
     ${src}/tests/specs/bad/*.yaml ${src}/tests/specs/unsupported/*.yaml)
file(GLOB fuzz_expression_seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/seeds/expression/*.txt)
file(GLOB fuzz_gait_seeds CONFIGURE_DEPENDS ${src}/tests/gaits/*.yaml ${src}/tests/gaits/bad/*.yaml)
foreach(target spec_parser expression gait_file)
  if(target STREQUAL "spec_parser")
    set(seeds ${fuzz_spec_seeds})
  elseif(target STREQUAL "expression")
    set(seeds ${fuzz_expression_seeds})
  else()
    set(seeds ${fuzz_gait_seeds})
  endif()
  add_test(NAME fuzz.seeds.${target} COMMAND fuzz_${target} ${seeds})
  set_tests_properties(fuzz.seeds.${target} PROPERTIES LABELS fuzz)
  set_tests_properties(fuzz.seeds.${target} PROPERTIES ENVIRONMENT
    "LSAN_OPTIONS=suppressions=${src}/tests/sanitizers/lsan.supp;ASAN_OPTIONS=detect_leaks=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
endforeach()
