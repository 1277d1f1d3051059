# The generator (GPL-2.0-or-later, as GiNaC): spec parsing, symbolic derivation, emitters.
# locogen_spec: spec parsing and diagnostics only (small; the parser tests link just this). Its YAML
# loader (locogen/spec/source_text.h) also serves the gait reader.
add_library(locogen_spec STATIC src/core/diagnostics.cpp
  src/spec/source_text.cpp src/spec/names.cpp src/spec/expression_scan.cpp src/spec/expression.cpp
  src/spec/spec_reader.cpp src/spec/spec_parser.cpp src/spec/shape_variables.cpp src/spec/lagrangian.cpp)
target_include_directories(locogen_spec PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(locogen_spec PUBLIC GiNaC::GiNaC yaml-cpp locogen::runtime PRIVATE Eigen3::Eigen)
locogen_target_warnings(locogen_spec)

# locogen_core: the derivation stages and emitters.
# One line a folder; the stages in pipeline order (docs/architecture.md).
add_library(locogen_core STATIC
  src/core/sha256.cpp src/core/output_sink.cpp
  src/catalogue/catalogue.cpp
  src/ir/expr.cpp src/ir/text.cpp
  src/symbolic/context.cpp src/symbolic/half_angle.cpp
  src/plan/plan.cpp
  src/catalogue/quantity.cpp
  src/kinematics/kinematics.cpp
  src/constraints/constraints.cpp src/constraints/zero_set.cpp
  src/inertia/inertia.cpp
  src/connection/connection.cpp
  src/brackets/brackets.cpp
  src/dynamics/ldl.cpp src/dynamics/dynamics.cpp
  src/pipeline/derived_model.cpp
  src/emit/straight_line.cpp src/emit/kernel_body.cpp src/emit/cpp_emitter.cpp src/emit/latex_emitter.cpp
  # the LaTeX document's printer (emit/latex_emitter.h): forms, closed forms, layout, quantities
  src/emit/latex/form.cpp src/emit/latex/form_break.cpp src/emit/latex/ir_form.cpp src/emit/latex/readable.cpp
  src/emit/latex/readable_ring.cpp src/emit/latex/readable_trig.cpp src/emit/latex/layout.cpp src/emit/latex/printer.cpp
  src/emit/latex/relations.cpp src/emit/latex/paper_appendix.cpp src/emit/latex/escape.cpp
  src/driver/pipeline.cpp
  src/eval/evaluator.cpp)
target_include_directories(locogen_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(locogen_core PUBLIC locogen_spec GiNaC::GiNaC locogen::runtime)
locogen_target_warnings(locogen_core)

# locogen_driver: the commands both executables offer (`derive`), with their options and exit codes.
add_library(locogen_driver STATIC src/driver/derive_command.cpp)
target_link_libraries(locogen_driver PUBLIC locogen_core CLI11::CLI11 PRIVATE Threads::Threads)
locogen_target_warnings(locogen_driver)

# locogen_gen: the build-time tool behind locogen_add_model (derive only, no built-in models).
add_executable(locogen_gen src/gen_main.cpp)
target_link_libraries(locogen_gen PRIVATE locogen_driver)
locogen_target_warnings(locogen_gen)
add_executable(locogen::gen ALIAS locogen_gen)
