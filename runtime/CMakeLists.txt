# locogen_runtime: what controllers link. Eigen (and, inside, header-only Boost.Odeint); no GiNaC or
# CLN. MIT licensed (runtime/LICENSE).
add_library(locogen_runtime STATIC src/model.cpp src/linalg.cpp src/expression.cpp src/expression_eval.cpp src/gait.cpp
            src/simulate.cpp src/simulate_kinematic.cpp src/simulate_momentum.cpp src/simulate_dynamic.cpp
            src/text.cpp)
add_library(locogen::runtime ALIAS locogen_runtime)
target_include_directories(locogen_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(locogen_runtime PUBLIC Eigen3::Eigen)
# Boost.Odeint (header-only) for the torque-driven simulator; used in src/ only, so the installed
# package does not depend on Boost.
target_link_libraries(locogen_runtime PRIVATE $<BUILD_INTERFACE:Boost::headers>)
target_compile_features(locogen_runtime PUBLIC cxx_std_20)
set_target_properties(locogen_runtime PROPERTIES POSITION_INDEPENDENT_CODE ON EXPORT_NAME runtime)
locogen_target_warnings(locogen_runtime)
locogen_target_sanitizers(locogen_runtime)

# locogen_gait_optimization: gait design on the runtime (gait_optimization.h), with NLopt (SLSQP)
# and OpenMP over the starts; a library of its own so that the runtime stays Eigen-only.
add_library(locogen_gait_optimization STATIC src/gait_optimization/gait_reconstruction.cpp
            src/gait_optimization/gait_constraints.cpp src/gait_optimization/gait_optimization.cpp)
add_library(locogen::gait_optimization ALIAS locogen_gait_optimization)
target_link_libraries(locogen_gait_optimization PUBLIC locogen_runtime PRIVATE NLopt::nlopt)
if(OpenMP_CXX_FOUND)
  target_link_libraries(locogen_gait_optimization PRIVATE OpenMP::OpenMP_CXX)  # link-only for users
endif()
set_target_properties(locogen_gait_optimization PROPERTIES POSITION_INDEPENDENT_CODE ON)
locogen_target_warnings(locogen_gait_optimization)
locogen_target_sanitizers(locogen_gait_optimization)
