# Tests: GoogleTest executables, one per directory, plus CLI-level diagnostics tests.
include(GoogleTest)

# ---- spec parser (links only the parser library) ---------------------------------------------
add_executable(spec_parser_test generator/spec_parser_test.cpp)
target_link_libraries(spec_parser_test PRIVATE locogen_spec GTest::gtest_main)
target_compile_definitions(spec_parser_test PRIVATE
  LOCOGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
locogen_target_warnings(spec_parser_test)
gtest_discover_tests(spec_parser_test DISCOVERY_TIMEOUT 60)

# ---- bad specs: each tests/specs/bad/NAME.yaml starts with a line "# expect: REGEX" ------------
# The test runs `locogen_gen derive` on it and requires exit code 2 and the diagnostic.
file(GLOB bad_specs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/specs/bad/*.yaml)
foreach(spec ${bad_specs})
  get_filename_component(name ${spec} NAME_WE)
  file(STRINGS ${spec} expect_line LIMIT_COUNT 1 REGEX "^# expect: ")
  string(REGEX REPLACE "^# expect: " "" expect "${expect_line}")
  add_test(NAME badspec.${name}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:locogen_gen> -DSPEC=tests/specs/bad/${name}.yaml
            -DEXPECT=${expect} -DEXIT_CODE=2 -P ${PROJECT_SOURCE_DIR}/cmake/LocogenExpectError.cmake
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
endforeach()

# ---- reference self-tests ------------------------------------------------------------------------
add_library(locogen_reference STATIC reference/reference.cpp)
target_include_directories(locogen_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(locogen_reference PUBLIC Eigen3::Eigen)
locogen_target_warnings(locogen_reference)
locogen_target_sanitizers(locogen_reference)
add_executable(reference_test reference/reference_test.cpp)
target_link_libraries(reference_test PRIVATE locogen_reference GTest::gtest_main)
locogen_target_warnings(reference_test)
locogen_target_sanitizers(reference_test)
gtest_discover_tests(reference_test DISCOVERY_TIMEOUT 60)

# ---- compiled kernels (runtime + generated code only, no GiNaC) ------------------------------
add_executable(kernels_test kernels/kinematics_test.cpp)
target_link_libraries(kernels_test PRIVATE locogen::builtin_models locogen_reference GTest::gtest_main)
locogen_target_warnings(kernels_test)
locogen_target_sanitizers(kernels_test)
gtest_discover_tests(kernels_test DISCOVERY_TIMEOUT 60)

add_executable(no_alloc_test kernels/no_alloc_test.cpp)
target_link_libraries(no_alloc_test PRIVATE locogen::builtin_models GTest::gtest_main)
locogen_target_warnings(no_alloc_test)
gtest_discover_tests(no_alloc_test DISCOVERY_TIMEOUT 60)

# ---- generator (GiNaC) -----------------------------------------------------------------------
if(LOCOGEN_BUILD_GENERATOR)
  add_executable(generator_test generator/derivation_test.cpp generator/emit_test.cpp)
  target_link_libraries(generator_test PRIVATE locogen_core locogen::builtin_models GTest::gtest_main)
  target_compile_definitions(generator_test PRIVATE LOCOGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  locogen_target_warnings(generator_test)
  gtest_discover_tests(generator_test DISCOVERY_TIMEOUT 120)
endif()
