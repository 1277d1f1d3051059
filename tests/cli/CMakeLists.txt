# The CLI: its commands in process (eval_test, report_test, gait_file_test: label quick / cli), its
# contract in process (contract.yaml run by contract_test against locogen::cli::Main: exit codes,
# stdout and stderr, files written; label cli), and a few cases as processes (locogen_cli_test,
# label cli): the executable's own wiring. Run from the source directory: paths in ARGS are
# relative to it. Built with the generator only (`locogen` links it).
locogen_gtest(gait_file_test SOURCES gait_file_test.cpp ${PROJECT_SOURCE_DIR}/cli/src/gait_file.cpp
              LIBS locogen_spec locogen::runtime yaml-cpp)
target_include_directories(gait_file_test PRIVATE ${PROJECT_SOURCE_DIR}/cli/src)

# ---- bad specs: tests/specs/{bad,unsupported}/NAME.yaml start with "# expect: REGEX" ---------
# The whole corpus runs in process: bad/ through the parser (SpecCorpusTest, spec_parser_test),
# unsupported/ and the bad specs marked "# rejected by the derivation" through the derivation
# (SpecCorpusDerivationTest, generator_test). These few run both executables, so that the exit
# code 2 and the diagnostic on stderr are wired for a parser error, a derivation error and an
# unsupported system: `locogen_gen derive` (badspec.NAME) and `locogen eval --spec`
# (badspec.cli.NAME).
foreach(spec bad/body_frame_scalar bad/negative_mass bad/four_wheels_two_per_link
             unsupported/overconstrained_four_wheels unsupported/lagrangian_zero)
  get_filename_component(name ${spec} NAME)
  set(file ${PROJECT_SOURCE_DIR}/tests/specs/${spec}.yaml)
  if(NOT EXISTS ${file})
    message(FATAL_ERROR "tests/cli/CMakeLists.txt: the bad spec tests/specs/${spec}.yaml does not exist")
  endif()
  file(STRINGS ${file} expect_line LIMIT_COUNT 1 REGEX "^# expect: ")
  string(REGEX REPLACE "^# expect: " "" expect "${expect_line}")
  locogen_cli_test(badspec.${name} 2 STDERR "${expect}" TOOL $<TARGET_FILE:locogen_gen>
                   ARGS derive tests/specs/${spec}.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/bad_out)
  locogen_cli_test(badspec.cli.${name} 2 STDERR "${expect}"
                   ARGS eval --spec tests/specs/${spec}.yaml --quantity constraint-matrix --shape 0,0)
endforeach()

# The executable's wiring, as processes: main() returns the exit codes 3 (a singular
# configuration) and 2 (a spec that cannot be read, a parse error, an empty path), a thousand
# stray arguments make one line of error, and `derive` runs through locogen as through locogen_gen.
locogen_cli_test(cli.eval.singular 3 STDERR "singular configuration" NOT_STDOUT "nan|inf"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.4,0.4)
locogen_cli_test(cli.eval.missing_spec 2 STDERR "nope.yaml: error: cannot read spec file"
                 ARGS eval --spec nope.yaml --quantity local-connection --shape 0.1,0.2)
locogen_cli_test(cli.derive 0 STDOUT "singular configurations:.*alpha1 - alpha2 = 0" LABELS cli quick
                 ARGS derive models/three_link_snake.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/derive_out)
string(REPEAT "x<SEMI>" 1000 strays)
string(REPLACE "<SEMI>" ";" strays "${strays}")
locogen_cli_test(cli.parse.many_stray_arguments 2
                 STDERR "^locogen: error: unexpected argument 'x' .and 999 more.. see locogen --help.$"
                 ARGS models ${strays})
locogen_cli_test(cli.parse.missing_value 2 STDERR "^locogen: error: --out needs a value\n$"
                 ARGS derive models/three_link_snake.yaml --out)
locogen_cli_test(cli.parse.no_command 2 STDERR "^locogen: error: give a command .commands: models, derive")
locogen_cli_test(cli.derive.out_empty 2 STDERR "^locogen: error: --out: the output directory is an empty path" LABELS cli quick
                 ARGS derive models/three_link_snake.yaml --out <EMPTY>)
# Long derivations report their progress on stderr (stage and elapsed time); --quiet silences it.
locogen_cli_test(cli.derive.progress 0 STDERR "locogen_gen: derive: 0.0 s: " LABELS cli
                 TOOL $<TARGET_FILE:locogen_gen>
                 ARGS derive models/three_link_snake.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/derive_progress
                      --progress-after 0)
locogen_cli_test(cli.derive.quiet 0 STDERR "^$"
                 TOOL $<TARGET_FILE:locogen_gen>
                 ARGS derive models/three_link_snake.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/derive_quiet
                      --progress-after 0 --quiet)

# The contract (contract.yaml; the gait optimizer's in tests/optimize), in process.
find_program(LOCOGEN_PDFLATEX pdflatex)
add_executable(contract_test contract_test.cpp)
target_link_libraries(contract_test PRIVATE locogen_cli_commands GTest::gtest yaml-cpp)
target_compile_definitions(contract_test PRIVATE LOCOGEN_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           LOCOGEN_CONTRACT_WORK="${PROJECT_BINARY_DIR}/tests/contract"
                           LOCOGEN_PDFLATEX="$<$<BOOL:${LOCOGEN_PDFLATEX}>:${LOCOGEN_PDFLATEX}>")
target_compile_options(contract_test PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O1>)
locogen_target_warnings(contract_test)
locogen_target_sanitizers(contract_test)
locogen_cli_contract(cli ${CMAKE_CURRENT_SOURCE_DIR}/contract.yaml SHARDS 4)

# eval --shapes-file: one JSON line (or CSV row) per configuration; errors name their line.
locogen_gtest(eval_test SOURCES eval_test.cpp LIBS locogen_cli_commands PREFIX cli.)

# locogen_add_model(NAME ...) checks the spec's model name at configure time.
foreach(case wrong_name right_name)
  set(name three_link_snake)
  set(expect "locogen_add_model.three_link_snake.:[ \n]+the[ \n]+generator[ \n]+.locogen::gen.[ \n]+is[ \n]+not.*available")
  if(case STREQUAL wrong_name)
    set(name my_snake)
    # (CMake wraps the message at any space, depending on the paths' lengths)
    set(expect "locogen_add_model.my_snake.:[ \n]+the[ \n]+spec.*three_link_snake.yaml[ \n]+declares[ \n]+'model:[ \n]+three_link_snake',[ \n]+but")
  endif()
  locogen_cli_test(cli.add_model.${case} 1 STDERR "${expect}" TOOL ${CMAKE_COMMAND}
                   ARGS -S tests/cli/add_model_project -B ${CMAKE_CURRENT_BINARY_DIR}/add_model_${case}
                        -DLOCOGEN_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake -DMODEL=${name}
                        -DSPEC=${PROJECT_SOURCE_DIR}/models/three_link_snake.yaml)
endforeach()

# ---- report ------------------------------------------------------------------------------------
locogen_gtest(report_test SOURCES report_test.cpp report_drawing_test.cpp report_out_dir_test.cpp report_mixed_test.cpp
                           report_formulas_test.cpp
              LIBS locogen_cli_commands LABEL cli)
