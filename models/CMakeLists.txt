# The built-in models: compiled from their committed snapshots in generated/ (or derived at build
# time with LOCOGEN_USE_COMMITTED_KERNELS=OFF) and listed in the registry locogen::builtin_models.
# The snapshot.<model> tests regenerate them and compare (cmake/LocogenGenerate.cmake).
set(LOCOGEN_BUILTIN_MODELS three_link_snake three_link_snake_paper offset_wheel_snake five_link_snake
    two_wheel_snake roller_racer snakeboard chaplygin_sleigh floating_snake
    CACHE INTERNAL "")
set(registry_decls "")
set(registry_entries "")
set(registry_includes "")
foreach(model ${LOCOGEN_BUILTIN_MODELS})
  locogen_add_model(${model} SPEC ${model}.yaml SNAPSHOT_DIR ${PROJECT_SOURCE_DIR}/generated)
  string(APPEND registry_includes "#include \"${model}/${model}_kernels.h\"\n")
  string(APPEND registry_entries "    &locogen::models::${model}::Info(),\n")
endforeach()
configure_file(builtin_models.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp @ONLY)

# The models' documents: the committed ones, or the build's where the build derives the models.
set(LOCOGEN_BUILTIN_TEX_DIR ${PROJECT_SOURCE_DIR}/generated CACHE INTERNAL "")
if(NOT LOCOGEN_USE_COMMITTED_KERNELS)
  set(LOCOGEN_BUILTIN_TEX_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated CACHE INTERNAL "")
endif()
# ... compiled in (BuiltinDocument), so that the CLI and the report print a built-in model's
# document without deriving it again.
set(documents "")
set(document_files "")
foreach(model ${LOCOGEN_BUILTIN_MODELS})
  list(APPEND documents "${model}=${LOCOGEN_BUILTIN_TEX_DIR}/${model}/${model}.tex")
  list(APPEND document_files ${LOCOGEN_BUILTIN_TEX_DIR}/${model}/${model}.tex)
endforeach()
string(REPLACE ";" "|" documents "${documents}")
add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_documents.cpp
  COMMAND ${CMAKE_COMMAND} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/builtin_documents.cpp "-DDOCUMENTS=${documents}"
          -P ${PROJECT_SOURCE_DIR}/cmake/LocogenEmbedDocuments.cmake
  DEPENDS ${document_files} ${PROJECT_SOURCE_DIR}/cmake/LocogenEmbedDocuments.cmake
  COMMENT "Embedding the built-in models' LaTeX documents" VERBATIM)

add_library(locogen_builtin_models STATIC ${CMAKE_CURRENT_BINARY_DIR}/builtin_models.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/builtin_documents.cpp)
add_library(locogen::builtin_models ALIAS locogen_builtin_models)
target_include_directories(locogen_builtin_models PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
foreach(model ${LOCOGEN_BUILTIN_MODELS})
  target_link_libraries(locogen_builtin_models PUBLIC locogen_model_${model})
endforeach()
locogen_target_warnings(locogen_builtin_models)
locogen_target_sanitizers(locogen_builtin_models)

if(LOCOGEN_BUILD_TESTS AND TARGET locogen::gen)
  find_program(LOCOGEN_PDFLATEX pdflatex)
  if(NOT LOCOGEN_PDFLATEX)
    message(WARNING "pdflatex not found: the latex.* tests are not added (install texlive-latex-base)")
  endif()
  foreach(model ${LOCOGEN_BUILTIN_MODELS})
    locogen_add_snapshot_test(${model} SNAPSHOT_DIR ${PROJECT_SOURCE_DIR}/generated)
    if(LOCOGEN_PDFLATEX)
      add_test(NAME latex.${model}
        COMMAND ${CMAKE_COMMAND} -DPDFLATEX=${LOCOGEN_PDFLATEX}
                -DTEX=${LOCOGEN_BUILTIN_TEX_DIR}/${model}/${model}.tex
                -DWORK=${CMAKE_CURRENT_BINARY_DIR}/latex/${model}
                -P ${PROJECT_SOURCE_DIR}/cmake/LocogenLatex.cmake)
      set_tests_properties(latex.${model} PROPERTIES LABELS pdflatex)
    endif()
  endforeach()
endif()
