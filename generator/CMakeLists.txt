# The generator (GPL-2.0-or-later, as GiNaC): spec parsing, symbolic derivation, emitters.
# locogen_spec: spec parsing and diagnostics only (small; the parser tests link just this).
add_library(locogen_spec STATIC
  src/core/diagnostics.cpp
  src/spec/spec_parser.cpp)
target_include_directories(locogen_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(locogen_spec PUBLIC GiNaC::GiNaC PRIVATE yaml-cpp)
locogen_target_warnings(locogen_spec)

# locogen_core: the derivation stages and emitters.
add_library(locogen_core STATIC
  src/core/sha256.cpp
  src/core/output_sink.cpp
  src/ir/expr.cpp
  src/ir/text.cpp
  src/symbolic/context.cpp
  src/symbolic/half_angle.cpp
  src/kinematics/kinematics.cpp
  src/constraints/constraints.cpp
  src/connection/connection.cpp
  src/brackets/brackets.cpp
  src/dynamics/dynamics.cpp
  src/model/derived_model.cpp
  src/emit/cpp_emitter.cpp
  src/emit/latex_emitter.cpp
  src/emit/naive_emitter.cpp
  src/eval/evaluator.cpp
  src/model/pipeline.cpp)
target_include_directories(locogen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(locogen_core PUBLIC locogen_spec GiNaC::GiNaC locogen::runtime)
locogen_target_warnings(locogen_core)

# locogen_gen: the build-time tool behind locogen_add_model (derive only, no built-in models).
add_executable(locogen_gen src/gen_main.cpp)
target_link_libraries(locogen_gen PRIVATE locogen_core CLI11::CLI11)
locogen_target_warnings(locogen_gen)
add_executable(locogen::gen ALIAS locogen_gen)
