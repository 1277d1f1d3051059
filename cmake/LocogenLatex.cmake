# cmake -DPDFLATEX=<pdflatex> -DTEX=<file.tex> -DWORK=<dir> -P LocogenLatex.cmake
# Compiles a generated LaTeX document; fails with the first error lines of the log.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
get_filename_component(name ${TEX} NAME_WE)
file(COPY ${TEX} DESTINATION ${WORK})
execute_process(COMMAND ${PDFLATEX} -interaction=nonstopmode -halt-on-error ${name}.tex
                WORKING_DIRECTORY ${WORK} RESULT_VARIABLE rc OUTPUT_VARIABLE log ERROR_VARIABLE log)
if(NOT rc EQUAL 0 OR NOT EXISTS ${WORK}/${name}.pdf)
  string(REGEX MATCH "\n![^\n]*\n[^\n]*\n[^\n]*" first_error "${log}")
  message(FATAL_ERROR "pdflatex failed on ${TEX}:${first_error}")
endif()
