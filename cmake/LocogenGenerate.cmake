# locogen_add_model(<model> SPEC <spec.yaml> [SNAPSHOT_DIR <dir>])
# (<model> must be the spec's `model:` name; checked at configure time.)
#
# Compiles the model's kernels into the static library locogen_model_<model>, alias
# locogen::<model>; include them as <model>/<model>_kernels.h. One scalar type per translation
# unit (<model>_kernels.cpp: double and the registry entry; <model>_kernels_float.cpp: float).
# With SNAPSHOT_DIR and LOCOGEN_USE_COMMITTED_KERNELS=ON (the default for the built-in models) the
# committed snapshot SNAPSHOT_DIR/<model>/ is compiled, no generator runs during the build
# (SymForce's split: its CMake compiles the committed gen/ tree), after checking that the snapshot
# was generated from this very spec (its Spec-SHA256 line). Otherwise (a user's model, or
# LOCOGEN_USE_COMMITTED_KERNELS=OFF) the generator derives SPEC at build time, re-running when the
# spec or the generator changes.
#
# locogen_add_snapshot_test(<model> SNAPSHOT_DIR <dir>): adds the ctest test snapshot.<model>
# (label generator-process): the generator derives the model RUNS times in fresh processes into a
# temporary directory; the first run must equal the committed snapshot file by file (stale
# snapshot), the later runs the first (non-determinism). Adds the model to the `update_generated`
# target, which derives it into SNAPSHOT_DIR.
include_guard(GLOBAL)

set(_LOCOGEN_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "")

function(_locogen_files model dir out_var)
  set(${out_var} ${dir}/${model}/${model}_kernels.h ${dir}/${model}/${model}_kernels-inl.h
                 ${dir}/${model}/${model}_kernels.cpp ${dir}/${model}/${model}_kernels_float.cpp
                 ${dir}/${model}/${model}.tex PARENT_SCOPE)
endfunction()

# The first line of FILE that matches REGEX, rewritten by string(REGEX REPLACE REGEX REPLACEMENT);
# _LOCOGEN_NO_MATCH if no line matches.
function(_locogen_first_match file regex replacement out_var)
  file(STRINGS ${file} lines REGEX "${regex}")
  if(NOT lines)
    set(${out_var} _LOCOGEN_NO_MATCH PARENT_SCOPE)
    return()
  endif()
  list(GET lines 0 line)
  string(REGEX REPLACE "${regex}" "${replacement}" value "${line}")
  set(${out_var} "${value}" PARENT_SCOPE)
endfunction()

# The generated files are named after the spec's `model:`, so NAME must be that name: checked at
# configure time (and again whenever the spec changes), instead of failing at build time with
# "NAME_kernels.cpp: No such file".
function(_locogen_check_model_name model spec)
  if(NOT EXISTS ${spec})
    message(FATAL_ERROR "locogen_add_model(${model}): the spec ${spec} does not exist")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${spec})
  _locogen_first_match(${spec} "^model:[ \t]*[\"']?([^\"' \t#]*).*$" "\\1" declared)
  if(declared STREQUAL "_LOCOGEN_NO_MATCH")
    return()  # not in block style: the generator checks the spec
  elseif(NOT declared STREQUAL model)
    message(FATAL_ERROR "locogen_add_model(${model}): the spec ${spec} declares 'model: ${declared}', but the "
                        "model's files and targets are named after it; call locogen_add_model(${declared} SPEC ...) "
                        "or change the spec's model name to ${model}")
  endif()
endfunction()

function(locogen_add_model model)
  cmake_parse_arguments(ARG "" "SPEC;SNAPSHOT_DIR" "" ${ARGN})
  if(NOT ARG_SPEC)
    message(FATAL_ERROR "locogen_add_model(${model}): SPEC is required")
  endif()
  get_filename_component(spec ${ARG_SPEC} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  file(RELATIVE_PATH spec_display ${PROJECT_SOURCE_DIR} ${spec})
  _locogen_check_model_name(${model} ${spec})
  set(gen_root ${CMAKE_CURRENT_BINARY_DIR}/generated)
  if(LOCOGEN_USE_COMMITTED_KERNELS AND ARG_SNAPSHOT_DIR)
    set(gen_root ${ARG_SNAPSHOT_DIR})
    file(SHA256 ${spec} spec_hash)
    _locogen_first_match(${gen_root}/${model}/${model}_kernels.h "^// Spec-SHA256: (.*)$" "\\1" committed_hash)
    if(NOT committed_hash STREQUAL spec_hash)
      message(FATAL_ERROR "locogen: the committed kernels of '${model}' in ${gen_root} were not "
                          "generated from ${spec_display} (hash ${committed_hash} != ${spec_hash}); "
                          "regenerate them with the generator: cmake --build build --target update_generated")
    endif()
    _locogen_files(${model} ${gen_root} files)
  else()
    if(NOT TARGET locogen::gen)
      message(FATAL_ERROR "locogen_add_model(${model}): the generator (locogen::gen) is not available")
    endif()
    _locogen_files(${model} ${gen_root} files)
    add_custom_command(OUTPUT ${files}
      COMMAND locogen::gen derive ${spec} --out ${gen_root}/${model} --display-path ${spec_display}
      DEPENDS locogen::gen ${spec}
      COMMENT "locogen: deriving ${model} from ${spec_display}"
      VERBATIM)
  endif()
  add_library(locogen_model_${model} STATIC ${gen_root}/${model}/${model}_kernels.cpp
                                            ${gen_root}/${model}/${model}_kernels_float.cpp)
  add_library(locogen::${model} ALIAS locogen_model_${model})
  target_include_directories(locogen_model_${model} PUBLIC $<BUILD_INTERFACE:${gen_root}>)
  target_link_libraries(locogen_model_${model} PUBLIC locogen::runtime)
  set_target_properties(locogen_model_${model} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        LOCOGEN_GENERATED_FILES "${files}" LOCOGEN_SPEC "${spec}")
  if(COMMAND locogen_target_warnings)
    locogen_target_warnings(locogen_model_${model})
  else()
    target_compile_options(locogen_model_${model} PRIVATE -Wall -Wextra)
  endif()
  if(COMMAND locogen_target_sanitizers)
    locogen_target_sanitizers(locogen_model_${model})
  endif()
endfunction()

function(locogen_add_snapshot_test model)
  cmake_parse_arguments(ARG "" "SNAPSHOT_DIR" "" ${ARGN})
  get_target_property(spec locogen_model_${model} LOCOGEN_SPEC)
  file(RELATIVE_PATH spec_display ${PROJECT_SOURCE_DIR} ${spec})
  _locogen_files(${model} "" files)
  list(TRANSFORM files REPLACE "^/${model}/" "")
  string(REPLACE ";" "|" files "${files}")
  add_test(NAME snapshot.${model}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:locogen::gen> -DSPEC=${spec} -DDISPLAY=${spec_display}
            -DFILES=${files} -DSNAPSHOT=${ARG_SNAPSHOT_DIR}/${model} -DRUNS=3
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/snapshot/${model}
            -P ${_LOCOGEN_CMAKE_DIR}/LocogenSnapshot.cmake)
  set_tests_properties(snapshot.${model} PROPERTIES LABELS generator-process TIMEOUT 600)
  if(NOT TARGET update_generated)
    add_custom_target(update_generated COMMENT "deriving the built-in models into their snapshot directory")
  endif()
  add_custom_command(TARGET update_generated POST_BUILD
    COMMAND locogen::gen derive ${spec} --out ${ARG_SNAPSHOT_DIR}/${model} --display-path ${spec_display} --quiet
    VERBATIM)
  add_dependencies(update_generated locogen::gen)
endfunction()
