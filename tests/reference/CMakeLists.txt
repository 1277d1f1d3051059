# The tests' independent reference implementation (full-coordinate numerics: constraint solves,
# Lagrange-multiplier dynamics) and its self-tests. A library of its own: the kernels, generator
# and CLI tests and the benchmark (its baseline for the systems with momentum) link it, compiled
# once with the build's flags.
add_library(locogen_reference STATIC reference.cpp reference_dynamics.cpp)
target_include_directories(locogen_reference PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(locogen_reference PUBLIC Eigen3::Eigen)
locogen_target_warnings(locogen_reference)
locogen_target_sanitizers(locogen_reference)
locogen_gtest(reference_test SOURCES reference_test.cpp reference_mixed_test.cpp LIBS locogen_reference)
