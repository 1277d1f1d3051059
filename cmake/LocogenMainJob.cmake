# cmake -DLOCOGEN=<cli> -DSOURCE_DIR=<repo> -DOUT=<dir> -P LocogenMainJob.cmake
# The README's main job, for the paper's snake (models/three_link_snake.yaml):
#  1. derive it: print the summary, write the kernels and the LaTeX to OUT/three_link_snake/;
#  2. report: every formula (LaTeX, compiled to PDF when pdflatex is installed), the plots
#     (connection fields, height functions with the singular set and the gait, the trajectory)
#     and index.html in OUT/three_link_snake/report/, for the stand-in gait below.
# The paper's serpentine gait, eq. (16), is missing from its text. The stand-in is the
# quarter-period phase-shifted pair  alpha1 = 0.5 sin t,  alpha2 = 0.5 sin(t - pi/2): it crosses
# the singular set alpha1 = alpha2 twice per period, in the removable direction.
set(model three_link_snake)
set(gait "alpha1 = 0.5*sin(t); alpha2 = 0.5*sin(t - pi/2)")
execute_process(COMMAND ${LOCOGEN} derive models/${model}.yaml --out ${OUT}/${model}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "locogen derive failed (${rc})")
endif()
execute_process(COMMAND ${LOCOGEN} simulate --model ${model} --gait "${gait}"
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_VARIABLE sim)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "locogen simulate failed (${rc})")
endif()
message(STATUS "stand-in gait '${gait}', one period:\n${sim}")
execute_process(COMMAND ${LOCOGEN} report --model ${model} --gait "${gait}" --out ${OUT}/${model}/report
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "locogen report failed (${rc})")
endif()
message(STATUS "report: ${OUT}/${model}/report/index.html")
