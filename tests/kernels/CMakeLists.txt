# The compiled kernels (runtime + generated code only, no GiNaC) against the reference.
locogen_gtest(kernels_test SOURCES kinematics_test.cpp brackets_test.cpp simulate_test.cpp dynamics_test.cpp
              LIBS locogen::builtin_models locogen_reference)
locogen_gtest(no_alloc_test SOURCES no_alloc_test.cpp LIBS locogen::builtin_models)
