# The `locogen` CLI (GPL-2.0-or-later: it links the generator for `derive` and `--spec`): its
# commands and their wiring (cli_main.h) as a library, which the CLI tests link too; main.cpp calls it.
add_library(locogen_cli_commands STATIC src/cli_main.cpp src/model_handle.cpp src/gait_file.cpp src/json_output.cpp
  # one file per command (commands/commands.h)
  src/commands/support.cpp src/commands/models.cpp src/commands/eval.cpp src/commands/eval_batch.cpp
  src/commands/simulate.cpp src/commands/report.cpp src/commands/draw.cpp src/commands/optimize_gait.cpp
  src/commands/latex.cpp
  # `locogen report` (report.h): the steps in report/report.cpp, one file per job.
  src/report/report.cpp src/report/report_data.cpp src/report/out_dir.cpp src/report/process.cpp
  src/report/text.cpp src/report/plane_sampling.cpp src/report/contour.cpp src/report/gnuplot.cpp
  src/report/plane_plots.cpp src/report/motion_plots.cpp src/report/robot_drawing.cpp src/report/summary.cpp
  src/report/optimization_plots.cpp src/report/formulas.cpp src/report/html.cpp)
target_include_directories(locogen_cli_commands PUBLIC src)
target_link_libraries(locogen_cli_commands PUBLIC locogen_driver locogen::builtin_models locogen::gait_optimization
                      CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)
locogen_target_warnings(locogen_cli_commands)
locogen_target_sanitizers(locogen_cli_commands)

add_executable(locogen src/main.cpp)
target_link_libraries(locogen PRIVATE locogen_cli_commands)
locogen_target_warnings(locogen)
locogen_target_sanitizers(locogen)

# The README's main job (cmake --build build --target main_job).
add_custom_target(main_job
  COMMAND ${CMAKE_COMMAND} -DLOCOGEN=$<TARGET_FILE:locogen> -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DOUT=${PROJECT_SOURCE_DIR}/out -P ${PROJECT_SOURCE_DIR}/cmake/LocogenMainJob.cmake
  DEPENDS locogen USES_TERMINAL VERBATIM)
