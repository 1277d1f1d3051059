# Accuracy of the compiled kernels against the IR evaluated in CLN at 50 digits
# (docs/accuracy.md). Links the generator (GiNaC/CLN), so it is not instrumented by
# LOCOGEN_SANITIZE; it only runs when the generator is built. The benchmarks' numeric baselines
# (what a user writes without locogen) are compiled in to compare their accuracy on the same points.
# The baselines are a library of their own, compiled once for this test and the benchmark
# (bench/CMakeLists.txt links it when the tests are built).
add_library(locogen_numeric_baselines STATIC ${PROJECT_SOURCE_DIR}/bench/numeric_baselines.cpp)
target_include_directories(locogen_numeric_baselines PUBLIC ${PROJECT_SOURCE_DIR}/bench ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(locogen_numeric_baselines PUBLIC locogen::three_link_snake Eigen3::Eigen)
locogen_target_warnings(locogen_numeric_baselines)
add_executable(accuracy_test accuracy_test.cpp)
target_link_libraries(accuracy_test PRIVATE locogen_numeric_baselines locogen_core locogen::builtin_models
                      GTest::gtest_main)
target_compile_definitions(accuracy_test PRIVATE LOCOGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
locogen_target_warnings(accuracy_test)
# The kernels of the built-in models are instrumented in sanitizer builds: link the runtime.
if(LOCOGEN_SANITIZE)
  target_link_options(accuracy_test PRIVATE -fsanitize=${LOCOGEN_SANITIZE})
endif()
gtest_discover_tests(accuracy_test TEST_PREFIX "accuracy." DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS accuracy)
