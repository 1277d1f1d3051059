# locogen_add_model(<model> SPEC <spec.yaml> [SNAPSHOT_DIR <dir>])
# (<model> must be the spec's `model:` name; checked at configure time.)
#
# Runs the locogen generator on SPEC at build time (re-running when the spec or the generator
# changes) and compiles the emitted kernels into the static library locogen_model_<model>, alias
# locogen::<model>. Include the kernels as <model>/<model>_kernels.h. With
# LOCOGEN_USE_COMMITTED_KERNELS=ON and SNAPSHOT_DIR given, the committed snapshot in
# SNAPSHOT_DIR/<model>/ is compiled instead (no GiNaC needed) after checking that it was
# generated from this very spec (its Spec-SHA256 line).
#
# locogen_add_snapshot_test(<model> SNAPSHOT_DIR <dir>): adds ctest tests
# snapshot.<model>.<file> comparing the build's output with the committed snapshot, a test
# determinism.<model> that regenerates several times in fresh processes, and adds the files to
# the `update_generated` target.
include_guard(GLOBAL)

set(_LOCOGEN_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR} CACHE INTERNAL "")

function(_locogen_files model dir out_var)
  set(${out_var} ${dir}/${model}/${model}_kernels.h ${dir}/${model}/${model}_kernels-inl.h
                 ${dir}/${model}/${model}_kernels.cpp ${dir}/${model}/${model}.tex PARENT_SCOPE)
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
  add_library(locogen_model_${model} STATIC ${gen_root}/${model}/${model}_kernels.cpp)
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
  get_target_property(built locogen_model_${model} LOCOGEN_GENERATED_FILES)
  get_target_property(spec locogen_model_${model} LOCOGEN_SPEC)
  _locogen_files(${model} ${ARG_SNAPSHOT_DIR} committed)
  list(LENGTH built n)
  math(EXPR last "${n} - 1")
  foreach(i RANGE ${last})
    list(GET built ${i} actual)
    list(GET committed ${i} expected)
    get_filename_component(name ${expected} NAME)
    add_test(NAME snapshot.${model}.${name}
      COMMAND ${CMAKE_COMMAND} -DACTUAL=${actual} -DEXPECTED=${expected}
              -P ${_LOCOGEN_CMAKE_DIR}/LocogenCompare.cmake)
  endforeach()
  file(RELATIVE_PATH spec_display ${PROJECT_SOURCE_DIR} ${spec})
  add_test(NAME determinism.${model}
    COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:locogen::gen> -DSPEC=${spec}
            -DDISPLAY=${spec_display} -DMODEL=${model} -DRUNS=4
            -DWORK=${CMAKE_CURRENT_BINARY_DIR}/determinism/${model}
            -P ${_LOCOGEN_CMAKE_DIR}/LocogenDeterminism.cmake)
  if(NOT TARGET update_generated)
    add_custom_target(update_generated COMMENT "copying generated kernels into the snapshot directory")
  endif()
  add_custom_command(TARGET update_generated POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E make_directory ${ARG_SNAPSHOT_DIR}/${model}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${built} ${ARG_SNAPSHOT_DIR}/${model}/
    VERBATIM)
  add_dependencies(update_generated locogen_model_${model})
endfunction()
