# The CLI: its commands in process (eval_test, report_test, gait_file_test: label quick / cli),
# and its contract as processes (locogen_cli_test and locogen_cli_scenario, label cli): exit codes,
# stdout and stderr, files written. Run from the source directory: paths in ARGS are relative to
# it. Built with the generator only (`locogen` links it).
locogen_gtest(gait_file_test SOURCES gait_file_test.cpp ${PROJECT_SOURCE_DIR}/generator/cli/src/gait_file.cpp
              LIBS locogen_spec locogen::runtime yaml-cpp)
target_include_directories(gait_file_test PRIVATE ${PROJECT_SOURCE_DIR}/generator/cli/src)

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

# ---- CLI contract ----------------------------------------------------------------------------
locogen_cli_test(cli.models 0 STDOUT "\"name\":\"three_link_snake\",\"shape\":.\"alpha1\",\"alpha2\".,\"parameters\":..\"name\":\"L\",\"default\":0.16"
                 ARGS models)
locogen_cli_test(cli.eval.matrix 0
                 STDOUT "^.\"model\":\"three_link_snake\",\"quantity\":\"local-connection\",\"shape\":.0.3,-0.7.,\"theta\":0,\"value\":..-0.079264917590829"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.3,-0.7)
locogen_cli_test(cli.eval.scalar 0 STDOUT "\"theta\":0.5,\"value\":-0.14249671"
                 ARGS eval --model three_link_snake --quantity constraint-determinant --shape 0.3,-0.7 --theta 0.5)
locogen_cli_test(cli.eval.param 0 STDOUT "\"value\":-0.17812"
                 ARGS eval --model three_link_snake --quantity constraint-determinant --shape 0.3,-0.7 --param L=0.2)
locogen_cli_test(cli.eval.spec 0 STDOUT "\"value\":..-0.079264917590829"
                 ARGS eval --spec models/three_link_snake.yaml --quantity local-connection --shape 0.3,-0.7)
locogen_cli_test(cli.eval.singular 3 STDERR "singular configuration" NOT_STDOUT "nan|inf"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.4,0.4)
locogen_cli_test(cli.eval.singular_pi 3 STDERR "singular configuration"
                 ARGS eval --model three_link_snake --quantity body-velocity-matrix --shape 3.141592653589793,0.2)
locogen_cli_test(cli.eval.singular_spec 3 STDERR "singular configuration"
                 ARGS eval --spec models/three_link_snake.yaml --quantity world-velocity-matrix --shape 0.4,0.4)
# `locogen latex`: one quantity or entry, as the document prints it (issue 14).
locogen_cli_test(cli.latex.quantity 0 STDOUT "K = .frac.1...det.omega_g. .begin.bmatrix. -.frac.L..2...4. .left.1 . .cos .alpha_.2..right."
                 ARGS latex --model three_link_snake --quantity body-velocity-matrix)
locogen_cli_test(cli.latex.entry 0 STDOUT "K_.32. &= -.frac.L .sin .alpha_.1...2 .det.omega_g."
                 ARGS latex --model three_link_snake --quantity body-velocity-matrix --entry 3,2)
locogen_cli_test(cli.latex.spec 0 STDOUT "C_k = .sum_.i,j. .Gamma_.kij.*Gamma_.111. &="
                 ARGS latex --spec models/three_link_snake.yaml --quantity coriolis)
locogen_cli_test(cli.latex.unknown_quantity 2 STDERR "locogen: error: unknown quantity 'curl' for model three_link_snake"
                 ARGS latex --model three_link_snake --quantity curl)
locogen_cli_test(cli.latex.bad_entry 2 STDERR "locogen: error: quantity 'body-velocity-matrix' is 3 x 2: it has no entry 4,1"
                 ARGS latex --model three_link_snake --quantity body-velocity-matrix --entry 4,1)
locogen_cli_test(cli.latex.malformed_entry 2 STDERR "locogen: error: --entry expects ROW,COL"
                 ARGS latex --model three_link_snake --quantity body-velocity-matrix --entry 1,2,3)
locogen_cli_test(cli.latex.unknown_model 2 STDERR "locogen: error: unknown model 'nope'"
                 ARGS latex --model nope --quantity coriolis)
locogen_cli_test(cli.eval.unknown_model 2 STDERR "unknown model 'nope'"
                 ARGS eval --model nope --quantity local-connection --shape 0,0)
locogen_cli_test(cli.eval.unknown_quantity 2 STDERR "unknown quantity 'curl'"
                 ARGS eval --model three_link_snake --quantity curl --shape 0,0)
locogen_cli_test(cli.eval.unknown_param 2 STDERR "unknown parameter 'Q'"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2 --param Q=1)
locogen_cli_test(cli.eval.bad_param 2 STDERR "parameter 'L' must be > 0"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2 --param L=0)
locogen_cli_test(cli.eval.shape_length 2 STDERR "has 2 shape variables"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2,0.3)
locogen_cli_test(cli.eval.nan 2 STDERR "not a finite number"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,nan)
locogen_cli_test(cli.eval.inf_theta 2 STDERR "not a finite number"
                 ARGS eval --model three_link_snake --quantity constraint-matrix --shape 0.1,0.2 --theta inf)
locogen_cli_test(cli.eval.garbage 2 STDERR "is not a number"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,abc)
locogen_cli_test(cli.eval.missing_spec 2 STDERR "nope.yaml: error: cannot read spec file"
                 ARGS eval --spec nope.yaml --quantity local-connection --shape 0.1,0.2)
# Hostile numbers: never NaN or inf on stdout; overflow is bad input (2), not a singularity (3).
locogen_cli_test(cli.eval.overflow_param 2 STDERR "is not finite here: the inputs" NOT_STDOUT "nan|inf"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2 --param L=1e308)
locogen_cli_test(cli.eval.overflow_velocity 2 STDERR "is not finite here" NOT_STDOUT "nan|inf"
                 ARGS eval --model three_link_snake --quantity kinetic-energy --shape 0.1,0.2 --shape-velocity 1e200,1e200)
locogen_cli_test(cli.eval.overflow_spec 2 STDERR "is not finite here" NOT_STDOUT "nan|inf"
                 ARGS eval --spec models/three_link_snake.yaml --quantity forward-dynamics --shape 0.1,0.2
                      --shape-velocity 0,0 --torque 1e308,1e308)
locogen_cli_test(cli.eval.overflow_regular 2 STDERR "the value of forward-dynamics is not finite here: .*outside double precision's range; the configuration is regular"
                 NOT_STDOUT "nan|inf"
                 ARGS eval --model snakeboard --quantity forward-dynamics --shape 0.3,0.5 --shape-velocity 0.1,0.2
                      --torque 0,0 --momentum 0.1 --param Jr=1e300)
locogen_cli_test(cli.eval.subnormal 2 STDERR "'1e-320' is below the normal double range"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 1e-320,0.5)
locogen_cli_test(cli.eval.huge_literal 2 STDERR "'1e999' is not a finite number"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2 --theta 1e999)
locogen_cli_test(cli.eval.spaces 0 STDOUT "\"value\":..-0.079264917590829"
                 ARGS eval --model three_link_snake --quantity local-connection "--shape= 0.3, -0.7")
locogen_cli_test(cli.eval.tolerance_range 2 STDERR "--tolerance must be in .0, 1."
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2 --tolerance 1)
locogen_cli_test(cli.eval.duplicate_param 2 STDERR "--param L is given more than once"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.1,0.2 --param L=1 --param L=2)
locogen_cli_test(cli.eval.zero_tolerance_singular 3 STDERR "singular configuration" NOT_STDOUT "nan|inf"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.4,0.4 --tolerance 0)
locogen_cli_test(cli.derive 0 STDOUT "singular configurations:.*alpha1 - alpha2 = 0" LABELS cli quick
                 ARGS derive models/three_link_snake.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/derive_out)

# ---- CLI: every user mistake exits 2 with "locogen: error: ..." (issue 12) ---------------------
# The argument parser's errors in locogen's words; stray arguments summarised, not echoed.
locogen_cli_test(cli.parse.not_an_integer 2 STDERR "^locogen: error: --steps: 'abc' is not a whole number"
                 ARGS simulate --model three_link_snake --gait "alpha1 = sin(t)<SEMI> alpha2 = 0" --steps abc)
locogen_cli_test(cli.parse.stray_arguments 2
                 STDERR "^locogen: error: unexpected argument 'a' .and 4 more.. see locogen --help.$"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0.3,-0.7 a b c d e)
string(REPEAT "x<SEMI>" 1000 strays)  # a thousand stray arguments: one line of error
string(REPLACE "<SEMI>" ";" strays "${strays}")
locogen_cli_test(cli.parse.many_stray_arguments 2
                 STDERR "^locogen: error: unexpected argument 'x' .and 999 more.. see locogen --help.$"
                 ARGS models ${strays})
locogen_cli_test(cli.parse.unknown_option 2 STDERR "^locogen: error: unexpected argument '--bogus'"
                 ARGS eval --model three_link_snake --bogus)
locogen_cli_test(cli.parse.missing_value 2 STDERR "^locogen: error: --out needs a value\n$"
                 ARGS derive models/three_link_snake.yaml --out)
locogen_cli_test(cli.parse.missing_option 2 STDERR "^locogen: error: --quantity is required"
                 ARGS eval --model three_link_snake)
locogen_cli_test(cli.parse.unknown_command 2 STDERR "^locogen: error: unknown command 'bogus' .commands: models, derive, eval"
                 ARGS bogus)
locogen_cli_test(cli.parse.no_command 2 STDERR "^locogen: error: give a command .commands: models, derive")
locogen_cli_test(cli.parse.out_of_range 2 STDERR "^locogen: error: --bracket-depth: Value 5 not in range 0 to 2"
                 ARGS derive models/three_link_snake.yaml --bracket-depth 5 --out ${CMAKE_CURRENT_BINARY_DIR}/derive_out)
# derive --out: checked before the spec is read (the bad spec's error does not appear).
locogen_cli_scenario(cli.derive.out_file 2 STDERR "^locogen: error: --out: '.*/out' exists and is not a directory\n$"
                     USER_FILES out UNCHANGED out ARGS derive tests/specs/bad/body_frame_scalar.yaml --out <WORK>/out)
locogen_cli_test(cli.derive.out_readonly 2 STDERR "^locogen: error: --out: cannot create '/sys/locogen-derive' in /sys"
                 ARGS derive models/three_link_snake.yaml --out /sys/locogen-derive)
# The derive summary counts in words that agree with the numbers (issue 23: "1 momentum
# components", "shape variables: ;" for a model without shape).
locogen_cli_test(cli.derive.summary_counts 0
                 STDOUT "snakeboard: mixed .2 wheel constraints on SE.2. x 2 shape variables: phi, psi; 1 momentum component."
                 ARGS derive models/snakeboard.yaml --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/derive_snakeboard)
locogen_cli_test(cli.derive.summary_no_shape 0 STDOUT ".1 wheel constraint on SE.2. x 0 shape variables; 2 momentum components."
                 ARGS derive models/chaplygin_sleigh.yaml --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/derive_sleigh)
locogen_cli_test(cli.derive.out_empty 2 STDERR "^locogen: error: --out: the output directory is an empty path" LABELS cli quick
                 ARGS derive models/three_link_snake.yaml --out <EMPTY>)
locogen_cli_scenario(cli.derive.out_new 0 EXISTS new/dir/three_link_snake_kernels.h new/dir/three_link_snake.tex
                     ARGS derive models/three_link_snake.yaml --quiet --out <WORK>/new/dir)

# locogen draw: the robot as specified (wheels at the links' rear ends here), its geometry as JSON.
locogen_cli_scenario(cli.draw.svg 0
                     STDOUT "\"link\":\"middle\",\"contact\":.-0.08,0.,\"rolling_direction\":0.*\"center_of_mass\""
                     EXISTS robot.svg MATCH_FILE robot.svg MATCH_REGEX "<svg"
                     ARGS draw --spec tests/cli/specs/rear_wheel_snake.yaml --shape 0.3,-0.5 --out <WORK>/robot.svg)
locogen_cli_scenario(cli.draw.png 0 STDOUT "\"rolling_direction\":-0.3.*\"rotors\":..\"link\":\"board\""
                     EXISTS robot.png ARGS draw --model snakeboard --shape 0.3,1 --out <WORK>/robot.png)
locogen_cli_scenario(cli.draw.no_shape 0 STDOUT "\"wheels\":..\"link\":\"body\",\"contact\":.0,0."
                     EXISTS sleigh.svg ARGS draw --model chaplygin_sleigh --out <WORK>/sleigh.svg)
locogen_cli_scenario(cli.draw.no_wheels 0 STDOUT "\"wheels\":.."
                     EXISTS robot.svg ARGS draw --model floating_snake --shape 0.3,1 --out <WORK>/robot.svg)
# draw --spec derives the geometry only: any parsed spec draws, an over-constrained one too.
locogen_cli_scenario(cli.draw.spec_geometry_only 0 STDOUT "\"model\":\"four_wheels\".*\"wheels\":..\"link\":\"a\""
                     EXISTS robot.svg
                     ARGS draw --spec tests/specs/unsupported/overconstrained_four_wheels.yaml --shape 0.3,-0.2,0.1
                          --out <WORK>/robot.svg)
locogen_cli_scenario(cli.draw.missing_directory 2 STDERR "^locogen: error: --out: directory '.*/nope' does not exist"
                     ABSENT nope ARGS draw --model three_link_snake --shape 0,0 --out <WORK>/nope/robot.svg)
locogen_cli_test(cli.draw.extension 2 STDERR "^locogen: error: --out: 'robot.pdf' must end in .svg or .png"
                 ARGS draw --model three_link_snake --shape 0,0 --out robot.pdf)
locogen_cli_scenario(cli.draw.out_directory 2 STDERR "^locogen: error: --out: '.*/robot.svg' is a directory"
                     USER_FILES robot.svg/keep ARGS draw --model three_link_snake --shape 0,0 --out <WORK>/robot.svg)
locogen_cli_test(cli.draw.out_readonly 2 STDERR "^locogen: error: --out: cannot write into '/sys'"
                 ARGS draw --model three_link_snake --shape 0,0 --out /sys/robot.svg)
locogen_cli_test(cli.draw.out_empty 2 STDERR "^locogen: error: --out: give FILE.svg or FILE.png"
                 ARGS draw --model three_link_snake --shape 0,0 --out <EMPTY>)
locogen_cli_test(cli.draw.shape_length 2 STDERR "^locogen: error: --shape: model three_link_snake has 2 shape variables"
                 ARGS draw --model three_link_snake --shape 0.3 --out robot.svg)
locogen_cli_test(cli.draw.bad_spec 2 STDERR "body_frame_scalar.yaml:[0-9]+:[0-9]+: error:"
                 ARGS draw --spec tests/specs/bad/body_frame_scalar.yaml --shape 0,0 --out ${CMAKE_CURRENT_BINARY_DIR}/robot.svg)

# eval --shapes-file: one JSON line (or CSV row) per configuration; errors name their line.
locogen_gtest(eval_test SOURCES eval_test.cpp LIBS locogen_cli_commands PREFIX cli.)
set(shapes tests/cli/shapes)
locogen_cli_test(cli.eval.batch 0
                 STDOUT "^.\"line\":5,\"model\":\"three_link_snake\",\"quantity\":\"constraint-determinant\",\"shape\":.0.3,-0.7.,\"theta\":0.5,\"value\":-0.14249671.*\n.\"line\":6,.*\n.\"line\":8,"
                 ARGS eval --model three_link_snake --quantity constraint-determinant --shapes-file ${shapes}/three_link.csv)
locogen_cli_test(cli.eval.batch_csv 3 STDOUT "^line,alpha2,alpha1,theta,value1_1,.*,status\n5,-0.7,0.3,0.5,.*,ok\n.*\n8,0.4,0.4,0,,,,,,,singular\n$"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file ${shapes}/three_link.csv --format csv)
locogen_cli_test(cli.eval.batch_bad_number 2 STDERR "^locogen: error: tests/cli/shapes/bad_number.csv:3: alpha2: 'abc' is not a number"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file ${shapes}/bad_number.csv)
locogen_cli_test(cli.eval.batch_field_count 2 STDERR "field_count.csv:3: 3 fields, the header has 2"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file ${shapes}/field_count.csv)
locogen_cli_test(cli.eval.batch_unknown_column 2 STDERR "unknown_column.csv:1: unknown column 'beta' .columns of model three_link_snake: theta, alpha1, alpha2"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file ${shapes}/unknown_column.csv)
locogen_cli_test(cli.eval.batch_missing_column 2 STDERR "missing_column.csv:1: the shape columns must all be given or none: missing alpha2"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file ${shapes}/missing_column.csv)
locogen_cli_test(cli.eval.batch_needs_velocity 2 STDERR "three_link.csv:3: quantity body-velocity needs the shape velocity: columns alpha1_dot, alpha2_dot .or --shape-velocity"
                 ARGS eval --model three_link_snake --quantity body-velocity --shapes-file ${shapes}/three_link.csv)
locogen_cli_test(cli.eval.batch_theta_twice 2 STDERR "three_link.csv:3: a theta column and --theta: give one of them"
                 ARGS eval --model three_link_snake --quantity local-connection --theta 1 --shapes-file ${shapes}/three_link.csv)
locogen_cli_test(cli.eval.batch_no_header 2 STDERR "no_header.csv: no header line"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file ${shapes}/no_header.csv)
locogen_cli_test(cli.eval.batch_missing_file 2 STDERR "^locogen: error: --shapes-file: cannot read 'nope.csv'"
                 ARGS eval --model three_link_snake --quantity local-connection --shapes-file nope.csv)
locogen_cli_test(cli.eval.batch_and_shape 2 STDERR "give either --shape or --shapes-file, not both"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0,0 --shapes-file ${shapes}/three_link.csv)
locogen_cli_test(cli.eval.batch_format 2 STDERR "--format must be json or csv"
                 ARGS eval --model three_link_snake --quantity local-connection --format xml --shapes-file ${shapes}/three_link.csv)
locogen_cli_test(cli.eval.format_without_batch 2 STDERR "--format applies to --shapes-file only"
                 ARGS eval --model three_link_snake --quantity local-connection --shape 0,0 --format csv)

# Systems with momentum (issue 11): --momentum, and the reason a quantity does not apply.
locogen_cli_test(cli.models.mixed 0 STDOUT "\"name\":\"two_wheel_snake\".*\"system\":\"mixed\",\"momentum\":1"
                 ARGS models)
locogen_cli_test(cli.eval.momentum 0 STDOUT "\"quantity\":\"momentum-equation\".*\"value\":-?0\\.[0-9]"
                 ARGS eval --model two_wheel_snake --quantity momentum-equation --shape 0.3,-0.7
                      --shape-velocity 0.1,0.2 --momentum 0.5)
locogen_cli_test(cli.eval.momentum_missing 2 STDERR "^locogen: error: quantity momentum-equation needs --momentum p1,...,p1 .the nonholonomic momentum."
                 ARGS eval --model two_wheel_snake --quantity momentum-equation --shape 0.3,-0.7 --shape-velocity 0.1,0.2)
locogen_cli_test(cli.eval.momentum_length 2 STDERR "^locogen: error: --momentum: model two_wheel_snake has 1 momentum component, got 2 values"
                 ARGS eval --model two_wheel_snake --quantity body-velocity --shape 0.3,-0.7 --shape-velocity 0,0 --momentum 1,2)
locogen_cli_test(cli.eval.momentum_kinematic 2 STDERR "^locogen: error: --momentum: model three_link_snake is principally kinematic"
                 ARGS eval --model three_link_snake --quantity body-velocity --shape 0.3,-0.7 --shape-velocity 0,0 --momentum 1)
locogen_cli_test(cli.eval.larc_mixed 2 STDERR "quantity larc-determinant is not applicable to model two_wheel_snake: a system with momentum has a drift"
                 ARGS eval --model two_wheel_snake --quantity larc-determinant --shape 0.3,-0.7)
# An admissible initial body velocity with a component at rounding level (1e-17): the wheel rows'
# residual is measured against |omega_xi| |xi| + |omega_r| |rdot|, not against its own terms.
locogen_cli_test(cli.simulate.initial_body_velocity_rounding 0 STDOUT "\"net_displacement_body\""
                 ARGS simulate --model roller_racer --gait "phi = 0.5*sin(t)"
                      --initial-body-velocity=-0.16666666666666666,1e-17,-0.18749999999999997)
locogen_cli_test(cli.simulate.initial_body_velocity_violates 2 STDERR "--initial-body-velocity violates the wheel constraints"
                 ARGS simulate --model roller_racer --gait "phi = 0.5*sin(t)" --initial-body-velocity=0,1,0)
# The singular set: a list of conditions, independent of the configuration (no --shape needed), in
# eval and in latex alike.
locogen_cli_test(cli.eval.singular_set 0 STDOUT "^.\"model\":\"three_link_snake\",\"quantity\":\"singular-set\",\"value\":.\".*alpha1 - alpha2 = 0"
                 ARGS eval --model three_link_snake --quantity singular-set)
locogen_cli_test(cli.latex.singular_set 0 STDOUT "It vanishes exactly on the singular configurations.*.item"
                 ARGS latex --model three_link_snake --quantity singular-set)
locogen_cli_test(cli.latex.singular_set_entry 2 STDERR "^locogen: error: quantity 'singular-set' is a list of conditions: it has no --entry"
                 ARGS latex --model three_link_snake --quantity singular-set --entry 1,1)
locogen_cli_test(cli.eval.height_one_shape 2 STDERR "quantity height-function is not applicable to model roller_racer: height functions need two shape variables"
                 ARGS eval --model roller_racer --quantity height-function --shape 0.3)
locogen_cli_test(cli.eval.no_wheels 2 STDERR "quantity constraint-matrix is not applicable to model floating_snake: model floating_snake has no wheels"
                 ARGS eval --model floating_snake --quantity constraint-matrix --shape 0.3,-0.7)
locogen_cli_test(cli.eval.no_momentum 2 STDERR "quantity momentum-connection is not applicable to model three_link_snake: model three_link_snake is principally kinematic"
                 ARGS eval --model three_link_snake --quantity momentum-connection --shape 0.3,-0.7)
locogen_cli_test(cli.eval.larc_identically_zero 0 STDOUT "\"value\":0,\"remark\":\"rank < 5 at every configuration at depth 2"
                 ARGS eval --spec tests/cli/specs/rear_wheel_snake.yaml --quantity larc-determinant --shape 0.3,-0.7)
locogen_cli_test(cli.eval.underflow 2 STDERR "underflows double precision here"
                 ARGS eval --model three_link_snake --quantity larc-determinant --shape 0.3,-0.7 --param L=1e-290)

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

# ---- simulate (kinematic) -------------------------------------------------------------------
file(GLOB bad_gaits CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/gaits/bad/*.yaml)
foreach(gait ${bad_gaits})
  get_filename_component(name ${gait} NAME_WE)
  file(STRINGS ${gait} expect_line LIMIT_COUNT 1 REGEX "^# expect: ")
  string(REGEX REPLACE "^# expect: " "" expect "${expect_line}")
  locogen_cli_test(badgait.${name} 2 STDERR "${expect}"
                   ARGS simulate --model three_link_snake --gait-file tests/gaits/bad/${name}.yaml)
endforeach()
locogen_cli_test(cli.simulate 0
                 STDOUT "\"net_displacement_body\":.-0.4620831624.*\"net_displacement_world\":.*\"com_displacement\":.*\"path_length\":0.4921166937.*\"min_abs_determinant\":"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)")
locogen_cli_test(cli.simulate.file 0 STDOUT "\"periods\":2,\"steps\":500"
                 ARGS simulate --model three_link_snake --gait-file tests/gaits/circle_fourier.yaml --periods 2 --steps 500
                      --out ${CMAKE_CURRENT_BINARY_DIR}/circle.csv)
locogen_cli_test(cli.simulate.spec 0 STDOUT "\"net_displacement_body\":.-0.00343195918987"
                 ARGS simulate --spec models/three_link_snake.yaml --steps 100
                      --gait "alpha1 = 0.8 + 0.1*cos(t)<SEMI> alpha2 = -0.5 + 0.1*sin(t)")
locogen_cli_test(cli.simulate.stokes 0 STDOUT "\"stokes_prediction_body\":.-0.0034579014"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.8 + 0.1*cos(t)<SEMI> alpha2 = -0.5 + 0.1*sin(t)")
locogen_cli_test(cli.simulate.singular 3 STDERR "crosses the singular set at t = 0, r = .0.3, 3.14159265" NOT_STDOUT "nan"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.3<SEMI> alpha2 = 3.141592653589793 + 0.4*sin(t)")
locogen_cli_test(cli.simulate.bad_gait 2 STDERR "unknown name 'x'"
                 ARGS simulate --model three_link_snake --gait "alpha1 = x<SEMI> alpha2 = 0")
locogen_cli_test(cli.simulate.missing_variable 2 STDERR "alpha2"
                 ARGS simulate --model three_link_snake --gait "alpha1 = sin(t)")
# Hostile gaits and step counts: a message and exit 2, never NaN/inf, never a hang.
locogen_cli_test(cli.simulate.gait_division_by_zero 2 STDERR "the gait is not finite at t = 0" NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 1/0<SEMI> alpha2 = 0")
# A finite gait whose derivative is undefined says so (not "not finite").
locogen_cli_test(cli.simulate.gait_derivative_undefined 2
                 STDERR "the gait's derivative is undefined at t = 0 .dalpha1/dt"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.8 + abs(sin(t))<SEMI> alpha2 = -0.5")
locogen_cli_test(cli.simulate.gait_sqrt_negative 2 STDERR "the gait is not finite" NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --gait "alpha1 = sqrt(t - 1)<SEMI> alpha2 = 0")
locogen_cli_test(cli.simulate.gait_literal_overflow 2 STDERR "number '1e400' is too large for a double"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 1e400<SEMI> alpha2 = 0")
locogen_cli_test(cli.simulate.overflow_param 2 STDERR "the body velocity is not finite" NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --param L=1e308
                      --gait "alpha1 = 0.8 + 0.1*cos(t)<SEMI> alpha2 = -0.5 + 0.1*sin(t)")
locogen_cli_test(cli.simulate.overflow_result 2 STDERR "is not finite: the inputs" NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --param L=1e200
                      --gait "alpha1 = 0.8 + 0.1*cos(t)<SEMI> alpha2 = -0.5 + 0.1*sin(t)")
locogen_cli_test(cli.simulate.total_steps 2 STDERR "--periods x --steps is 4300000000 steps. at most 100000000"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)"
                      --periods 430 --steps 10000000)
locogen_cli_test(cli.simulate.periods_zero 2 STDERR "--periods must be in"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)" --periods 0)
locogen_cli_test(cli.simulate.steps_negative 2 STDERR "--steps must be in"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)" --steps=-5)
locogen_cli_test(cli.simulate.steps_huge 2 STDERR "steps"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)" --steps 99999999999)
locogen_cli_test(cli.simulate.steps_not_integer 2 STDERR "steps"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)" --steps 1e3)
locogen_cli_test(cli.simulate.torque_option_with_gait 2 STDERR "apply to --torque only"
                 ARGS simulate --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)" --duration 3)

# ---- report ------------------------------------------------------------------------------------
locogen_gtest(report_test SOURCES report_test.cpp report_drawing_test.cpp report_out_dir_test.cpp report_mixed_test.cpp
                           report_formulas_test.cpp
              LIBS locogen_cli_commands LABEL cli)
set(gait "alpha1 = 0.8 + 0.3*cos(t)<SEMI> alpha2 = -0.5 + 0.3*sin(t)")
locogen_cli_scenario(cli.report 0 STDOUT "\"files\":.*index.html" EXISTS index.html trajectory.png .locogen-report
                     ARGS report --model three_link_snake --gait ${gait} --out <WORK>)
# Hostile report inputs fail before anything is written (gnuplot used to fail on NaN or empty data).
locogen_cli_test(cli.report.bad_gait 2 STDERR "the gait is not finite at t = 0"
                 ARGS report --model three_link_snake --gait "alpha1 = sqrt(t - 1)<SEMI> alpha2 = 0"
                      --out ${CMAKE_CURRENT_BINARY_DIR}/report_bad_gait)
locogen_cli_test(cli.report.gait_derivative_undefined 2
                 STDERR "locogen: error: the gait's derivative is undefined at t = 0 .dalpha1/dt"
                 ARGS report --model three_link_snake --gait "alpha1 = 0.8 + abs(sin(t))<SEMI> alpha2 = 0.3"
                      --out ${CMAKE_CURRENT_BINARY_DIR}/report_bad_gait)
locogen_cli_test(cli.report.gait_without_shape 2 STDERR "model chaplygin_sleigh has no shape variables: a gait does not apply"
                 ARGS report --model chaplygin_sleigh --gait "x = 1" --out ${CMAKE_CURRENT_BINARY_DIR}/report_bad_gait)
locogen_cli_test(cli.report.overflow_param 2 STDERR "the parameters are too large for double precision"
                 ARGS report --model three_link_snake --param L=1e308 --out ${CMAKE_CURRENT_BINARY_DIR}/report_overflow)
# periods x steps: one limit (the whole trajectory is kept), the same in the check and the report.
locogen_cli_test(cli.report.total_steps 2 STDERR "--periods x --steps is 3000000 steps. a report records at most 2000000"
                 ARGS report --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)"
                      --periods 3 --steps 1000000 --out ${CMAKE_CURRENT_BINARY_DIR}/report_steps)
locogen_cli_test(cli.report.steps_too_few 2 STDERR "--steps must be in 10..1000000"
                 ARGS report --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)"
                      --steps 1 --out ${CMAKE_CURRENT_BINARY_DIR}/report_steps)
locogen_cli_scenario(cli.report.coarse_steps 0
                     MATCH_FILE summary.json MATCH_REGEX "\"accuracy_warning\": \"10 steps per period are too coarse"
                     ARGS report --model three_link_snake --gait "alpha1 = 0.5*sin(t)<SEMI> alpha2 = 0.5*cos(t)"
                          --steps 10 --grid 5 --out <WORK>)
# The output directory: checked before any work (a bad spec is not even read), the user's files
# kept unless --force, the previous report's files (its manifest) replaced.
locogen_cli_scenario(cli.report.out_file 2 STDERR "locogen: error: --out: '.*/out' exists and is not a directory"
                     USER_FILES out UNCHANGED out
                     ARGS report --spec tests/specs/bad/body_frame_scalar.yaml --out <WORK>/out)
locogen_cli_scenario(cli.report.out_under_file 2 STDERR "--out: cannot create '.*/out/report': .*/out is not a directory"
                     USER_FILES out ARGS report --model three_link_snake --out <WORK>/out/report)
locogen_cli_test(cli.report.out_readonly 2 STDERR "locogen: error: --out: cannot create '/sys/locogen-report' in /sys"
                 ARGS report --model three_link_snake --out /sys/locogen-report)
locogen_cli_test(cli.report.out_empty 2 STDERR "locogen: error: --out: the output directory is an empty path"
                 ARGS report --model three_link_snake --out <EMPTY>)
locogen_cli_scenario(cli.report.users_files 2
                     STDERR "locogen: error: --out .* holds 1 file that this report would overwrite and that no earlier report wrote: index.html. .*--force"
                     USER_FILES index.html notes.txt UNCHANGED index.html notes.txt ABSENT summary.json .locogen-report
                     ARGS report --model three_link_snake --grid 5 --out <WORK>)
locogen_cli_scenario(cli.report.directory_in_the_way 2
                     STDERR "locogen: error: --out .* holds a directory index.html where the report writes a file"
                     USER_FILES index.html/keep UNCHANGED index.html/keep
                     ARGS report --model three_link_snake --grid 5 --force --out <WORK>)
locogen_cli_scenario(cli.report.force 0 USER_FILES index.html notes.txt CHANGED index.html UNCHANGED notes.txt
                     EXISTS summary.json .locogen-report
                     ARGS report --model three_link_snake --grid 5 --force --out <WORK>)
locogen_cli_scenario(cli.report.stale 0 USER_FILES notes.txt
                     BEFORE report --model three_link_snake --gait ${gait} --grid 5 --out <WORK>
                     ABSENT trajectory.png trajectory.dat gait.png connection_x_zoom.png UNCHANGED notes.txt
                     EXISTS connection_x.png index.html
                     ARGS report --model three_link_snake --grid 5 --out <WORK>)
# Free text of the spec in LaTeX: UTF-8 letters typeset (the PDF is built where pdflatex is).
find_program(LOCOGEN_PDFLATEX pdflatex)
set(utf8_files utf8_description.tex index.html)
if(LOCOGEN_PDFLATEX)
  list(APPEND utf8_files utf8_description.pdf)
endif()
locogen_cli_scenario(cli.report.utf8 0 EXISTS ${utf8_files}
                     ARGS report --spec tests/cli/specs/utf8_description.yaml --grid 5 --out <WORK>)
# Systems with momentum: the momentum plot, no LARC.
locogen_cli_scenario(cli.report.mixed 0 EXISTS momentum.png dynamics.dat trajectory.png ABSENT larc.png
                     ARGS report --model snakeboard --gait "phi = 0.3*sin(t)<SEMI> psi = sin(t)" --grid 5 --out <WORK>)

# ---- simulate (torque-driven) -----------------------------------------------------------------
locogen_cli_test(cli.simulate.torque 0
                 STDOUT "\"energy_initial\":.*\"energy_final\":.*\"work\":0"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0"
                      --initial-shape=1.0,-1.0 --initial-shape-velocity=0.1,-0.1 --duration 10 --steps 10000)
locogen_cli_test(cli.simulate.torque_spec 0 STDOUT "\"work\":"
                 ARGS simulate --spec models/three_link_snake_paper.yaml --torque "tau1 = 0.0001*sin(t)<SEMI> tau2 = 0"
                      --initial-shape=1.0,-1.0 --duration 1 --steps 100)
locogen_cli_test(cli.simulate.torque_no_dynamics 2 STDERR "has no dynamics"
                 ARGS simulate --spec tests/specs/good/massless.yaml --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1)
locogen_cli_test(cli.simulate.torque_bad 2 STDERR "--duration"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration -1)
# Hostile torque runs: --steps 0 printed inf, 2e9 steps hung, a diverging run claimed the singular set.
locogen_cli_test(cli.simulate.torque_steps_zero 2 STDERR "--steps must be in 1..10000000" NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --steps 0)
locogen_cli_test(cli.simulate.torque_steps_negative 2 STDERR "--steps must be in"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --steps=-1)
locogen_cli_test(cli.simulate.torque_steps_huge 2 STDERR "--steps must be in"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --steps 2000000000)
locogen_cli_test(cli.simulate.torque_periods 2 STDERR "--periods applies to --gait only"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --periods 3)
locogen_cli_test(cli.simulate.torque_not_finite 2 STDERR "the torque law is not finite at t = 0"
                 ARGS simulate --model three_link_snake --torque "tau1 = 1/0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1)
# Long derivations report their progress on stderr (stage and elapsed time); --quiet silences it.
locogen_cli_test(cli.derive.progress 0 STDERR "locogen_gen: derive: 0.0 s: " LABELS cli
                 TOOL $<TARGET_FILE:locogen_gen>
                 ARGS derive models/three_link_snake.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/derive_progress
                      --progress-after 0)
locogen_cli_test(cli.derive.quiet 0 STDERR "^$"
                 TOOL $<TARGET_FILE:locogen_gen>
                 ARGS derive models/three_link_snake.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/derive_quiet
                      --progress-after 0 --quiet)
# A blowing-up torque hits the work bound (the time reached and why), not minutes of step halving.
locogen_cli_test(cli.simulate.torque_diverges 2
                 STDERR "stiff or blowing-up input: [0-9]+ evaluations reached at t = .*--max-evaluations"
                 NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --torque "tau1 = 1e10<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --max-evaluations 20000)
# A long, smooth run at the work bound says so, with the work it would need (not "stiff").
locogen_cli_test(cli.simulate.long_run 2
                 STDERR "the run is longer than the work bound: [0-9]+ evaluations reached at t = .* at a steady step size .*about .* evaluations would finish it.*--max-evaluations"
                 ARGS simulate --model chaplygin_sleigh --initial-body-velocity=0.1,0,0.2 --duration 1e6
                      --max-evaluations 20000)
locogen_cli_test(cli.simulate.torque_exp_cubed 2 STDERR "evaluations reached at t = "
                 ARGS simulate --model three_link_snake --torque "tau1 = exp(t^3)<SEMI> tau2 = 0" --duration 3
                      --initial-shape=1,-1 --max-evaluations 50000)
locogen_cli_test(cli.simulate.torque_work_reported 0 STDOUT "\"steps_taken\":[1-9][0-9]*,\"evaluations\":[1-9][0-9]*,\"max_error_estimate\":"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0.001*sin(t)<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1)
locogen_cli_test(cli.simulate.max_evaluations_bad 2 STDERR "locogen: error: .*--max-evaluations"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --max-evaluations 0)
# Too few gait steps: a warning on stderr and in the JSON, with the estimate.
locogen_cli_test(cli.simulate.coarse_steps 0 STDERR "warning: 2 steps per period are too coarse"
                 STDOUT "\"accuracy_warning\":\"2 steps per period are too coarse"
                 ARGS simulate --model three_link_snake --steps 2
                      --gait "alpha1 = 0.8 + 0.3*cos(t)<SEMI> alpha2 = -0.5 + 0.3*sin(t)")
locogen_cli_test(cli.simulate.torque_overflow_velocity 2 STDERR "not finite" NOT_STDOUT "nan|inf"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=1,-1 --initial-shape-velocity=1e200,0)
locogen_cli_test(cli.simulate.torque_nan_initial 2 STDERR "--initial-shape: 'nan' is not a finite number"
                 ARGS simulate --model three_link_snake --torque "tau1 = 0<SEMI> tau2 = 0" --duration 1
                      --initial-shape=nan,0)
