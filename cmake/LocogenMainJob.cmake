# cmake -DLOCOGEN=<cli> -DSOURCE_DIR=<repo> -DOUT=<dir> -P LocogenMainJob.cmake
# The README's main job: derive the paper's snake, print the summary, write its kernels and
# LaTeX under OUT, and compile the LaTeX to PDF when pdflatex is installed.
set(model three_link_snake)
execute_process(COMMAND ${LOCOGEN} derive models/${model}.yaml --out ${OUT}/${model}
                WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "locogen derive failed (${rc})")
endif()
find_program(PDFLATEX pdflatex)
if(PDFLATEX)
  execute_process(COMMAND ${PDFLATEX} -interaction=nonstopmode -halt-on-error ${model}.tex
                  WORKING_DIRECTORY ${OUT}/${model} RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "pdflatex failed on ${OUT}/${model}/${model}.tex")
  endif()
  message(STATUS "wrote ${OUT}/${model}/${model}.pdf")
endif()
