# The generator (GiNaC): the spec parser (links only the parser library), the derivation stages,
# the emitters and the LaTeX document.
locogen_gtest(spec_parser_test SOURCES spec_parser_test.cpp spec_error_test.cpp spec_shape_test.cpp LIBS locogen_spec
              UNINSTRUMENTED)  # under the sanitizers: the fuzz targets instrument the parser
locogen_gtest(generator_test
  SOURCES derivation_test.cpp emit_test.cpp catalogue_test.cpp plan_test.cpp kinematics_test.cpp constraints_test.cpp
          inertia_test.cpp connection_test.cpp brackets_test.cpp dynamics_test.cpp snakeboard_test.cpp
          long_chain_test.cpp spec_corpus_test.cpp citations_test.cpp reduced_basis_test.cpp zero_set_test.cpp ir_test.cpp symbolic_test.cpp spec_inputs_test.cpp
          stage_support.cpp
  LIBS locogen_core locogen::builtin_models locogen_reference)
locogen_gtest(sha256_test SOURCES sha256_test.cpp LIBS locogen_core UNINSTRUMENTED)

# The LaTeX document against the kernels (twins parsed back), and its printer's pieces.
find_program(LOCOGEN_PDFLATEX pdflatex)
locogen_gtest(latex_test SOURCES latex_test.cpp latex_relation_twins.cpp LIBS locogen_core UNINSTRUMENTED
              DEFINITIONS LOCOGEN_PDFLATEX="$<$<BOOL:${LOCOGEN_PDFLATEX}>:${LOCOGEN_PDFLATEX}>"
                          LOCOGEN_TEST_WORK="${CMAKE_CURRENT_BINARY_DIR}/latex_quantities")

# Layout: every shipped model's document and a 6-link chain's compile with pdflatex, nothing
# runs off the page, nothing is withheld; the paper's snake in at most 8 pages.
if(LOCOGEN_PDFLATEX)
  foreach(model ${LOCOGEN_BUILTIN_MODELS})
    set(pages "")
    if(model STREQUAL "three_link_snake")
      set(pages -DMAX_PAGES=8)
    endif()
    add_test(NAME latex.layout.${model}
      COMMAND ${CMAKE_COMMAND} -DPDFLATEX=${LOCOGEN_PDFLATEX} ${pages}
              -DTEX=${LOCOGEN_BUILTIN_TEX_DIR}/${model}/${model}.tex
              -DWORK=${CMAKE_CURRENT_BINARY_DIR}/latex_layout/${model}
              -P ${CMAKE_CURRENT_SOURCE_DIR}/latex_layout.cmake)
    set_tests_properties(latex.layout.${model} PROPERTIES LABELS pdflatex)
  endforeach()
  add_test(NAME latex.layout.chain6
    COMMAND ${CMAKE_COMMAND} -DPDFLATEX=${LOCOGEN_PDFLATEX} -DGEN=$<TARGET_FILE:locogen_gen>
            -DSPEC=${CMAKE_CURRENT_SOURCE_DIR}/latex_chain6.yaml
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/latex_layout/chain6
            -P ${CMAKE_CURRENT_SOURCE_DIR}/latex_layout.cmake)
  set_tests_properties(latex.layout.chain6 PROPERTIES LABELS "pdflatex;generator-process")
endif()
