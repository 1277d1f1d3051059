# In-tree example (built with the tests): computed-torque tracking with the generated inverse
# dynamics. Run: build/bin/computed_torque
add_executable(computed_torque main.cpp)
target_link_libraries(computed_torque PRIVATE locogen::builtin_models)
locogen_target_warnings(computed_torque)
locogen_target_sanitizers(computed_torque)
add_test(NAME example.computed_torque COMMAND computed_torque)
set_tests_properties(example.computed_torque PROPERTIES LABELS quick)
