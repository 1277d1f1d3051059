# The CLI's contract: exit codes, stdout and stderr, files written (README "The CLI"). Run in
# process by tests/cli/contract_test.cpp (ctest: cli.contract.*, label cli), from the source
# directory, each case in a fresh work directory build/tests/contract/<folder>/<name>.
#
#   - name: NAME                 unique in the folder's contract
#     run: [ARG, ...]            locogen's arguments; <WORK> is the work directory
#     exit: CODE                 0 success, 2 bad input, 3 singular configuration, 1 tool error
#     stdout: REGEX              stdout matches it (searched anywhere; optional, as are the rest)
#     not_stdout: REGEX          stdout does not match it
#     stderr: REGEX              stderr matches it
#     before: [ARG, ...]         a command run first, which must exit 0
#     user_files: [FILE, ...]    written into <WORK> first, holding "a file of the user's"
#     exists / absent: [FILE, ...]       afterwards: present and non-empty / not there
#     exists_with_pdflatex: [FILE, ...]  present where the build found pdflatex
#     unchanged / changed: [FILE, ...]   afterwards: still / no longer the user's text
#     file_matches: {file: FILE, regex: REGEX}
#     corpus: DIR/*.EXT          one case NAME.STEM per file, <FILE> in `run` replaced by its
#                                path, its first line "# expect: REGEX" the stderr it must give
#
# Regexes are POSIX extended (as CMake's, in which the contract was first written): '.' matches
# any character including a newline, '^' and '$' match at the ends of the whole output. Where a
# regex has '.' for a bracket or brace, it stands for that character.
#
# The few cases that check the executable's own wiring (exit codes through main(), a thousand
# arguments, locogen_gen) stay processes: tests/cli/CMakeLists.txt.

# ---- CLI contract ----------------------------------------------------------------------------
- name: models
  run: [models]
  exit: 0
  stdout: '"name":"three_link_snake","shape":."alpha1","alpha2".,"parameters":.."name":"L","default":0.16'
- name: eval.matrix
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.3,-0.7']
  exit: 0
  stdout: '^."model":"three_link_snake","quantity":"local-connection","shape":.0.3,-0.7.,"theta":0,"value":..-0.079264917590829'
- name: eval.scalar
  run: [eval, --model, three_link_snake, --quantity, constraint-determinant, --shape, '0.3,-0.7', --theta, '0.5']
  exit: 0
  stdout: '"theta":0.5,"value":-0.14249671'
- name: eval.param
  run: [eval, --model, three_link_snake, --quantity, constraint-determinant, --shape, '0.3,-0.7', --param, 'L=0.2']
  exit: 0
  stdout: '"value":-0.17812'
- name: eval.spec
  run: [eval, --spec, models/three_link_snake.yaml, --quantity, local-connection, --shape, '0.3,-0.7']
  exit: 0
  stdout: '"value":..-0.079264917590829'
- name: eval.singular_pi
  run: [eval, --model, three_link_snake, --quantity, body-velocity-matrix, --shape, '3.141592653589793,0.2']
  exit: 3
  stderr: 'singular configuration'
- name: eval.singular_spec
  run: [eval, --spec, models/three_link_snake.yaml, --quantity, world-velocity-matrix, --shape, '0.4,0.4']
  exit: 3
  stderr: 'singular configuration'

# `locogen latex`: one quantity or entry, as the document prints it (issue 14).
- name: latex.quantity
  run: [latex, --model, three_link_snake, --quantity, body-velocity-matrix]
  exit: 0
  stdout: 'K = .frac.1...det.omega_g. .begin.bmatrix. -.frac.L..2...4. .left.1 . .cos .alpha_.2..right.'
- name: latex.entry
  run: [latex, --model, three_link_snake, --quantity, body-velocity-matrix, --entry, '3,2']
  exit: 0
  stdout: 'K_.32. &= -.frac.L .sin .alpha_.1...2 .det.omega_g.'
- name: latex.spec
  run: [latex, --spec, models/three_link_snake.yaml, --quantity, coriolis]
  exit: 0
  stdout: 'C_k = .sum_.i,j. .Gamma_.kij.*Gamma_.111. &='
- name: latex.unknown_quantity
  run: [latex, --model, three_link_snake, --quantity, curl]
  exit: 2
  stderr: 'locogen: error: unknown quantity ''curl'' for model three_link_snake'
- name: latex.bad_entry
  run: [latex, --model, three_link_snake, --quantity, body-velocity-matrix, --entry, '4,1']
  exit: 2
  stderr: 'locogen: error: quantity ''body-velocity-matrix'' is 3 x 2: it has no entry 4,1'
- name: latex.malformed_entry
  run: [latex, --model, three_link_snake, --quantity, body-velocity-matrix, --entry, '1,2,3']
  exit: 2
  stderr: 'locogen: error: --entry expects ROW,COL'
- name: latex.unknown_model
  run: [latex, --model, nope, --quantity, coriolis]
  exit: 2
  stderr: 'locogen: error: unknown model ''nope'''
- name: eval.unknown_model
  run: [eval, --model, nope, --quantity, local-connection, --shape, '0,0']
  exit: 2
  stderr: 'unknown model ''nope'''
- name: eval.unknown_quantity
  run: [eval, --model, three_link_snake, --quantity, curl, --shape, '0,0']
  exit: 2
  stderr: 'unknown quantity ''curl'''
- name: eval.unknown_param
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2', --param, 'Q=1']
  exit: 2
  stderr: 'unknown parameter ''Q'''
- name: eval.bad_param
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2', --param, 'L=0']
  exit: 2
  stderr: 'parameter ''L'' must be > 0'
- name: eval.shape_length
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2,0.3']
  exit: 2
  stderr: 'has 2 shape variables'
- name: eval.nan
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,nan']
  exit: 2
  stderr: 'not a finite number'
- name: eval.inf_theta
  run: [eval, --model, three_link_snake, --quantity, constraint-matrix, --shape, '0.1,0.2', --theta, inf]
  exit: 2
  stderr: 'not a finite number'
- name: eval.garbage
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,abc']
  exit: 2
  stderr: 'is not a number'

# Hostile numbers: never NaN or inf on stdout; overflow is bad input (2), not a singularity (3).
- name: eval.overflow_param
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2', --param, 'L=1e308']
  exit: 2
  stderr: 'is not finite here: the inputs'
  not_stdout: 'nan|inf'
- name: eval.overflow_velocity
  run: [eval, --model, three_link_snake, --quantity, kinetic-energy, --shape, '0.1,0.2', --shape-velocity, '1e200,1e200']
  exit: 2
  stderr: 'is not finite here'
  not_stdout: 'nan|inf'
- name: eval.overflow_spec
  run: [eval, --spec, models/three_link_snake.yaml, --quantity, forward-dynamics, --shape, '0.1,0.2', --shape-velocity, '0,0', --torque, '1e308,1e308']
  exit: 2
  stderr: 'is not finite here'
  not_stdout: 'nan|inf'
- name: eval.overflow_regular
  run: [eval, --model, snakeboard, --quantity, forward-dynamics, --shape, '0.3,0.5', --shape-velocity, '0.1,0.2', --torque, '0,0', --momentum, '0.1', --param, Jr=1e300]
  exit: 2
  stderr: 'the value of forward-dynamics is not finite here: .*outside double precision''s range; the configuration is regular'
  not_stdout: 'nan|inf'
- name: eval.subnormal
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '1e-320,0.5']
  exit: 2
  stderr: '''1e-320'' is below the normal double range'
- name: eval.huge_literal
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2', --theta, '1e999']
  exit: 2
  stderr: '''1e999'' is not a finite number'
- name: eval.spaces
  run: [eval, --model, three_link_snake, --quantity, local-connection, '--shape= 0.3, -0.7']
  exit: 0
  stdout: '"value":..-0.079264917590829'
- name: eval.tolerance_range
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2', --tolerance, '1']
  exit: 2
  stderr: '--tolerance must be in .0, 1.'
- name: eval.duplicate_param
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.1,0.2', --param, 'L=1', --param, 'L=2']
  exit: 2
  stderr: '--param L is given more than once'
- name: eval.zero_tolerance_singular
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.4,0.4', --tolerance, '0']
  exit: 3
  stderr: 'singular configuration'
  not_stdout: 'nan|inf'

# ---- CLI: every user mistake exits 2 with "locogen: error: ..." (issue 12) ---------------------
# The argument parser's errors in locogen's words; stray arguments summarised, not echoed.
- name: parse.not_an_integer
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = sin(t); alpha2 = 0', --steps, 'abc']
  exit: 2
  stderr: '^locogen: error: --steps: ''abc'' is not a whole number'
- name: parse.stray_arguments
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0.3,-0.7', 'a', 'b', 'c', 'd', 'e']
  exit: 2
  stderr: '^locogen: error: unexpected argument ''a'' .and 4 more.. see locogen --help.$'
- name: parse.unknown_option
  run: [eval, --model, three_link_snake, --bogus]
  exit: 2
  stderr: '^locogen: error: unexpected argument ''--bogus'''
- name: parse.missing_option
  run: [eval, --model, three_link_snake]
  exit: 2
  stderr: '^locogen: error: --quantity is required'
- name: parse.unknown_command
  run: [bogus]
  exit: 2
  stderr: '^locogen: error: unknown command ''bogus'' .commands: models, derive, eval'
- name: parse.out_of_range
  run: [derive, models/three_link_snake.yaml, --bracket-depth, '5', --out, '<WORK>/derive_out']
  exit: 2
  stderr: '^locogen: error: --bracket-depth: Value 5 not in range 0 to 2'

# derive --out: checked before the spec is read (the bad spec's error does not appear).
- name: derive.out_file
  run: [derive, tests/specs/bad/body_frame_scalar.yaml, --out, '<WORK>/out']
  exit: 2
  stderr: "^locogen: error: --out: '.*/out' exists and is not a directory\n$"
  user_files: [out]
  unchanged: [out]
- name: derive.out_readonly
  run: [derive, models/three_link_snake.yaml, --out, /sys/locogen-derive]
  exit: 2
  stderr: '^locogen: error: --out: cannot create ''/sys/locogen-derive'' in /sys'

# The derive summary counts in words that agree with the numbers (issue 23: "1 momentum
# components", "shape variables: ;" for a model without shape).
- name: derive.summary_counts
  run: [derive, models/snakeboard.yaml, --quiet, --out, '<WORK>/derive_snakeboard']
  exit: 0
  stdout: 'snakeboard: mixed .2 wheel constraints on SE.2. x 2 shape variables: phi, psi; 1 momentum component\)'
- name: derive.summary_no_shape
  run: [derive, models/chaplygin_sleigh.yaml, --quiet, --out, '<WORK>/derive_sleigh']
  exit: 0
  stdout: '.1 wheel constraint on SE.2. x 0 shape variables; 2 momentum components\)'
- name: derive.out_new
  run: [derive, models/three_link_snake.yaml, --quiet, --out, '<WORK>/new/dir']
  exit: 0
  exists: [new/dir/three_link_snake_kernels.h, new/dir/three_link_snake.tex]

# locogen draw: the robot as specified (wheels at the links' rear ends here), its geometry as JSON.
- name: draw.svg
  run: [draw, --spec, tests/cli/specs/rear_wheel_snake.yaml, --shape, '0.3,-0.5', --out, '<WORK>/robot.svg']
  exit: 0
  stdout: '"link":"middle","contact":.-0.08,0.,"rolling_direction":0.*"center_of_mass"'
  exists: [robot.svg]
  file_matches: {file: robot.svg, regex: '<svg'}
- name: draw.png
  run: [draw, --model, snakeboard, --shape, '0.3,1', --out, '<WORK>/robot.png']
  exit: 0
  stdout: '"rolling_direction":-0.3.*"rotors":.."link":"board"'
  exists: [robot.png]
- name: draw.no_shape
  run: [draw, --model, chaplygin_sleigh, --out, '<WORK>/sleigh.svg']
  exit: 0
  stdout: '"wheels":.."link":"body","contact":.0,0.'
  exists: [sleigh.svg]
- name: draw.no_wheels
  run: [draw, --model, floating_snake, --shape, '0.3,1', --out, '<WORK>/robot.svg']
  exit: 0
  stdout: '"wheels":..'
  exists: [robot.svg]

# draw --spec derives the geometry only: any parsed spec draws, an over-constrained one too.
- name: draw.spec_geometry_only
  run: [draw, --spec, tests/specs/unsupported/overconstrained_four_wheels.yaml, --shape, '0.3,-0.2,0.1', --out, '<WORK>/robot.svg']
  exit: 0
  stdout: '"model":"four_wheels".*"wheels":.."link":"a"'
  exists: [robot.svg]
- name: draw.missing_directory
  run: [draw, --model, three_link_snake, --shape, '0,0', --out, '<WORK>/nope/robot.svg']
  exit: 2
  stderr: '^locogen: error: --out: directory ''.*/nope'' does not exist'
  absent: [nope]
- name: draw.extension
  run: [draw, --model, three_link_snake, --shape, '0,0', --out, robot.pdf]
  exit: 2
  stderr: '^locogen: error: --out: ''robot.pdf'' must end in .svg or .png'
- name: draw.out_directory
  run: [draw, --model, three_link_snake, --shape, '0,0', --out, '<WORK>/robot.svg']
  exit: 2
  stderr: '^locogen: error: --out: ''.*/robot.svg'' is a directory'
  user_files: [robot.svg/keep]
- name: draw.out_readonly
  run: [draw, --model, three_link_snake, --shape, '0,0', --out, /sys/robot.svg]
  exit: 2
  stderr: '^locogen: error: --out: cannot write into ''/sys'''
- name: draw.out_empty
  run: [draw, --model, three_link_snake, --shape, '0,0', --out, '']
  exit: 2
  stderr: '^locogen: error: --out: give FILE.svg or FILE.png'
- name: draw.shape_length
  run: [draw, --model, three_link_snake, --shape, '0.3', --out, robot.svg]
  exit: 2
  stderr: '^locogen: error: --shape: model three_link_snake has 2 shape variables'
- name: draw.bad_spec
  run: [draw, --spec, tests/specs/bad/body_frame_scalar.yaml, --shape, '0,0', --out, '<WORK>/robot.svg']
  exit: 2
  stderr: 'body_frame_scalar.yaml:[0-9]+:[0-9]+: error:'
- name: eval.batch
  run: [eval, --model, three_link_snake, --quantity, constraint-determinant, --shapes-file, tests/cli/shapes/three_link.csv]
  exit: 0
  stdout: "^.\"line\":5,\"model\":\"three_link_snake\",\"quantity\":\"constraint-determinant\",\"shape\":.0.3,-0.7.,\"theta\":0.5,\"value\":-0.14249671.*\n.\"line\":6,.*\n.\"line\":8,"
- name: eval.batch_csv
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, tests/cli/shapes/three_link.csv, --format, csv]
  exit: 3
  stdout: "^line,alpha2,alpha1,theta,value1_1,.*,status\n5,-0.7,0.3,0.5,.*,ok\n.*\n8,0.4,0.4,0,,,,,,,singular\n$"
- name: eval.batch_bad_number
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, tests/cli/shapes/bad_number.csv]
  exit: 2
  stderr: '^locogen: error: tests/cli/shapes/bad_number.csv:3: alpha2: ''abc'' is not a number'
- name: eval.batch_field_count
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, tests/cli/shapes/field_count.csv]
  exit: 2
  stderr: 'field_count.csv:3: 3 fields, the header has 2'
- name: eval.batch_unknown_column
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, tests/cli/shapes/unknown_column.csv]
  exit: 2
  stderr: 'unknown_column.csv:1: unknown column ''beta'' .columns of model three_link_snake: theta, alpha1, alpha2'
- name: eval.batch_missing_column
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, tests/cli/shapes/missing_column.csv]
  exit: 2
  stderr: 'missing_column.csv:1: the shape columns must all be given or none: missing alpha2'
- name: eval.batch_needs_velocity
  run: [eval, --model, three_link_snake, --quantity, body-velocity, --shapes-file, tests/cli/shapes/three_link.csv]
  exit: 2
  stderr: 'three_link.csv:3: quantity body-velocity needs the shape velocity: columns alpha1_dot, alpha2_dot .or --shape-velocity'
- name: eval.batch_theta_twice
  run: [eval, --model, three_link_snake, --quantity, local-connection, --theta, '1', --shapes-file, tests/cli/shapes/three_link.csv]
  exit: 2
  stderr: 'three_link.csv:3: a theta column and --theta: give one of them'
- name: eval.batch_no_header
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, tests/cli/shapes/no_header.csv]
  exit: 2
  stderr: 'no_header.csv: no header line'
- name: eval.batch_missing_file
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shapes-file, nope.csv]
  exit: 2
  stderr: '^locogen: error: --shapes-file: cannot read ''nope.csv'''
- name: eval.batch_and_shape
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0,0', --shapes-file, tests/cli/shapes/three_link.csv]
  exit: 2
  stderr: 'give either --shape or --shapes-file, not both'
- name: eval.batch_format
  run: [eval, --model, three_link_snake, --quantity, local-connection, --format, xml, --shapes-file, tests/cli/shapes/three_link.csv]
  exit: 2
  stderr: '--format must be json or csv'
- name: eval.format_without_batch
  run: [eval, --model, three_link_snake, --quantity, local-connection, --shape, '0,0', --format, csv]
  exit: 2
  stderr: '--format applies to --shapes-file only'

# Systems with momentum (issue 11): --momentum, and the reason a quantity does not apply.
- name: models.mixed
  run: [models]
  exit: 0
  stdout: '"name":"two_wheel_snake".*"system":"mixed","momentum":1'
- name: eval.momentum
  run: [eval, --model, two_wheel_snake, --quantity, momentum-equation, --shape, '0.3,-0.7', --shape-velocity, '0.1,0.2', --momentum, '0.5']
  exit: 0
  stdout: '"quantity":"momentum-equation".*"value":-?0\.[0-9]'
- name: eval.momentum_missing
  run: [eval, --model, two_wheel_snake, --quantity, momentum-equation, --shape, '0.3,-0.7', --shape-velocity, '0.1,0.2']
  exit: 2
  stderr: '^locogen: error: quantity momentum-equation needs --momentum p1,...,p1 .the nonholonomic momentum.'
- name: eval.momentum_length
  run: [eval, --model, two_wheel_snake, --quantity, body-velocity, --shape, '0.3,-0.7', --shape-velocity, '0,0', --momentum, '1,2']
  exit: 2
  stderr: '^locogen: error: --momentum: model two_wheel_snake has 1 momentum component, got 2 values'
- name: eval.momentum_kinematic
  run: [eval, --model, three_link_snake, --quantity, body-velocity, --shape, '0.3,-0.7', --shape-velocity, '0,0', --momentum, '1']
  exit: 2
  stderr: '^locogen: error: --momentum: model three_link_snake is principally kinematic'
- name: eval.larc_mixed
  run: [eval, --model, two_wheel_snake, --quantity, larc-determinant, --shape, '0.3,-0.7']
  exit: 2
  stderr: 'quantity larc-determinant is not applicable to model two_wheel_snake: a system with momentum has a drift'

# An admissible initial body velocity with a component at rounding level (1e-17): the wheel rows'
# residual is measured against |omega_xi| |xi| + |omega_r| |rdot|, not against its own terms.
- name: simulate.initial_body_velocity_rounding
  run: [simulate, --model, roller_racer, --gait, 'phi = 0.5*sin(t)', '--initial-body-velocity=-0.16666666666666666,1e-17,-0.18749999999999997']
  exit: 0
  stdout: '"net_displacement_body"'
- name: simulate.initial_body_velocity_violates
  run: [simulate, --model, roller_racer, --gait, 'phi = 0.5*sin(t)', '--initial-body-velocity=0,1,0']
  exit: 2
  stderr: '--initial-body-velocity violates the wheel constraints'

# The singular set: a list of conditions, independent of the configuration (no --shape needed), in
# eval and in latex alike.
- name: eval.singular_set
  run: [eval, --model, three_link_snake, --quantity, singular-set]
  exit: 0
  stdout: '^."model":"three_link_snake","quantity":"singular-set","value":.".*alpha1 - alpha2 = 0'
- name: latex.singular_set
  run: [latex, --model, three_link_snake, --quantity, singular-set]
  exit: 0
  stdout: 'It vanishes exactly on the singular configurations.*.item'
- name: latex.singular_set_entry
  run: [latex, --model, three_link_snake, --quantity, singular-set, --entry, '1,1']
  exit: 2
  stderr: '^locogen: error: quantity ''singular-set'' is a list of conditions: it has no --entry'
- name: eval.height_one_shape
  run: [eval, --model, roller_racer, --quantity, height-function, --shape, '0.3']
  exit: 2
  stderr: 'quantity height-function is not applicable to model roller_racer: height functions need two shape variables'
- name: eval.no_wheels
  run: [eval, --model, floating_snake, --quantity, constraint-matrix, --shape, '0.3,-0.7']
  exit: 2
  stderr: 'quantity constraint-matrix is not applicable to model floating_snake: model floating_snake has no wheels'
- name: eval.no_momentum
  run: [eval, --model, three_link_snake, --quantity, momentum-connection, --shape, '0.3,-0.7']
  exit: 2
  stderr: 'quantity momentum-connection is not applicable to model three_link_snake: model three_link_snake is principally kinematic'
- name: eval.larc_identically_zero
  run: [eval, --spec, tests/cli/specs/rear_wheel_snake.yaml, --quantity, larc-determinant, --shape, '0.3,-0.7']
  exit: 0
  stdout: '"value":0,"remark":"rank < 5 at every configuration at depth 2'
- name: eval.underflow
  run: [eval, --model, three_link_snake, --quantity, larc-determinant, --shape, '0.3,-0.7', --param, 'L=1e-290']
  exit: 2
  stderr: 'underflows double precision here'
- name: simulate
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)']
  exit: 0
  stdout: '"net_displacement_body":.-0.4620831624.*"net_displacement_world":.*"com_displacement":.*"path_length":0.4921166937.*"min_abs_determinant":'
- name: simulate.file
  run: [simulate, --model, three_link_snake, --gait-file, tests/gaits/circle_fourier.yaml, --periods, '2', --steps, '500', --out, '<WORK>/circle.csv']
  exit: 0
  stdout: '"periods":2,"steps":500'
- name: simulate.spec
  run: [simulate, --spec, models/three_link_snake.yaml, --steps, '100', --gait, 'alpha1 = 0.8 + 0.1*cos(t); alpha2 = -0.5 + 0.1*sin(t)']
  exit: 0
  stdout: '"net_displacement_body":.-0.00343195918987'
- name: simulate.stokes
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.8 + 0.1*cos(t); alpha2 = -0.5 + 0.1*sin(t)']
  exit: 0
  stdout: '"stokes_prediction_body":.-0.0034579014'
- name: simulate.singular
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.3; alpha2 = 3.141592653589793 + 0.4*sin(t)']
  exit: 3
  stderr: 'crosses the singular set at t = 0, r = .0.3, 3.14159265'
  not_stdout: nan
- name: simulate.bad_gait
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = x; alpha2 = 0']
  exit: 2
  stderr: 'unknown name ''x'''
- name: simulate.missing_variable
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = sin(t)']
  exit: 2
  stderr: alpha2

# Hostile gaits and step counts: a message and exit 2, never NaN/inf, never a hang.
- name: simulate.gait_division_by_zero
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 1/0; alpha2 = 0']
  exit: 2
  stderr: 'the gait is not finite at t = 0'
  not_stdout: 'nan|inf'

# A finite gait whose derivative is undefined says so (not "not finite").
- name: simulate.gait_derivative_undefined
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.8 + abs(sin(t)); alpha2 = -0.5']
  exit: 2
  stderr: 'the gait''s derivative is undefined at t = 0 .dalpha1/dt'
- name: simulate.gait_sqrt_negative
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = sqrt(t - 1); alpha2 = 0']
  exit: 2
  stderr: 'the gait is not finite'
  not_stdout: 'nan|inf'
- name: simulate.gait_literal_overflow
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 1e400; alpha2 = 0']
  exit: 2
  stderr: 'number ''1e400'' is too large for a double'
- name: simulate.overflow_param
  run: [simulate, --model, three_link_snake, --param, 'L=1e308', --gait, 'alpha1 = 0.8 + 0.1*cos(t); alpha2 = -0.5 + 0.1*sin(t)']
  exit: 2
  stderr: 'the body velocity is not finite'
  not_stdout: 'nan|inf'
- name: simulate.overflow_result
  run: [simulate, --model, three_link_snake, --param, 'L=1e200', --gait, 'alpha1 = 0.8 + 0.1*cos(t); alpha2 = -0.5 + 0.1*sin(t)']
  exit: 2
  stderr: 'is not finite: the inputs'
  not_stdout: 'nan|inf'
- name: simulate.total_steps
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --periods, '430', --steps, '10000000']
  exit: 2
  stderr: '--periods x --steps is 4300000000 steps. at most 100000000'
- name: simulate.periods_zero
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --periods, '0']
  exit: 2
  stderr: '--periods must be in'
- name: simulate.steps_negative
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', '--steps=-5']
  exit: 2
  stderr: '--steps must be in'
- name: simulate.steps_huge
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --steps, '99999999999']
  exit: 2
  stderr: steps
- name: simulate.steps_not_integer
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --steps, '1e3']
  exit: 2
  stderr: steps
- name: simulate.torque_option_with_gait
  run: [simulate, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --duration, '3']
  exit: 2
  stderr: 'apply to --torque only'
- name: report
  run: [report, --model, three_link_snake, --gait, 'alpha1 = 0.8 + 0.3*cos(t); alpha2 = -0.5 + 0.3*sin(t)', --out, '<WORK>']
  exit: 0
  stdout: '"files":.*index.html'
  exists: [index.html, trajectory.png, .locogen-report]

# Hostile report inputs fail before anything is written (gnuplot used to fail on NaN or empty data).
- name: report.bad_gait
  run: [report, --model, three_link_snake, --gait, 'alpha1 = sqrt(t - 1); alpha2 = 0', --out, '<WORK>/report_bad_gait']
  exit: 2
  stderr: 'the gait is not finite at t = 0'
- name: report.gait_derivative_undefined
  run: [report, --model, three_link_snake, --gait, 'alpha1 = 0.8 + abs(sin(t)); alpha2 = 0.3', --out, '<WORK>/report_bad_gait']
  exit: 2
  stderr: 'locogen: error: the gait''s derivative is undefined at t = 0 .dalpha1/dt'
- name: report.gait_without_shape
  run: [report, --model, chaplygin_sleigh, --gait, 'x = 1', --out, '<WORK>/report_bad_gait']
  exit: 2
  stderr: 'model chaplygin_sleigh has no shape variables: a gait does not apply'
- name: report.overflow_param
  run: [report, --model, three_link_snake, --param, 'L=1e308', --out, '<WORK>/report_overflow']
  exit: 2
  stderr: 'the parameters are too large for double precision'

# periods x steps: one limit (the whole trajectory is kept), the same in the check and the report.
- name: report.total_steps
  run: [report, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --periods, '3', --steps, '1000000', --out, '<WORK>/report_steps']
  exit: 2
  stderr: '--periods x --steps is 3000000 steps. a report records at most 2000000'
- name: report.steps_too_few
  run: [report, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --steps, '1', --out, '<WORK>/report_steps']
  exit: 2
  stderr: '--steps must be in 10..1000000'
- name: report.coarse_steps
  run: [report, --model, three_link_snake, --gait, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)', --steps, '10', --grid, '5', --out, '<WORK>']
  exit: 0
  file_matches: {file: summary.json, regex: '"accuracy_warning": "10 steps per period are too coarse'}

# The output directory: checked before any work (a bad spec is not even read), the user's files
# kept unless --force, the previous report's files (its manifest) replaced.
- name: report.out_file
  run: [report, --spec, tests/specs/bad/body_frame_scalar.yaml, --out, '<WORK>/out']
  exit: 2
  stderr: 'locogen: error: --out: ''.*/out'' exists and is not a directory'
  user_files: [out]
  unchanged: [out]
- name: report.out_under_file
  run: [report, --model, three_link_snake, --out, '<WORK>/out/report']
  exit: 2
  stderr: '--out: cannot create ''.*/out/report'': .*/out is not a directory'
  user_files: [out]
- name: report.out_readonly
  run: [report, --model, three_link_snake, --out, /sys/locogen-report]
  exit: 2
  stderr: 'locogen: error: --out: cannot create ''/sys/locogen-report'' in /sys'
- name: report.out_empty
  run: [report, --model, three_link_snake, --out, '']
  exit: 2
  stderr: 'locogen: error: --out: the output directory is an empty path'
- name: report.users_files
  run: [report, --model, three_link_snake, --grid, '5', --out, '<WORK>']
  exit: 2
  stderr: 'locogen: error: --out .* holds 1 file that this report would overwrite and that no earlier report wrote: index.html. .*--force'
  user_files: [index.html, notes.txt]
  absent: [summary.json, .locogen-report]
  unchanged: [index.html, notes.txt]
- name: report.directory_in_the_way
  run: [report, --model, three_link_snake, --grid, '5', --force, --out, '<WORK>']
  exit: 2
  stderr: 'locogen: error: --out .* holds a directory index.html where the report writes a file'
  user_files: [index.html/keep]
  unchanged: [index.html/keep]
- name: report.force
  run: [report, --model, three_link_snake, --grid, '5', --force, --out, '<WORK>']
  exit: 0
  user_files: [index.html, notes.txt]
  exists: [summary.json, .locogen-report]
  unchanged: [notes.txt]
  changed: [index.html]
- name: report.stale
  run: [report, --model, three_link_snake, --grid, '5', --out, '<WORK>']
  before: [report, --model, three_link_snake, --gait, 'alpha1 = 0.8 + 0.3*cos(t); alpha2 = -0.5 + 0.3*sin(t)', --grid, '5', --out, '<WORK>']
  exit: 0
  user_files: [notes.txt]
  exists: [connection_x.png, index.html]
  absent: [trajectory.png, trajectory.dat, gait.png, connection_x_zoom.png]
  unchanged: [notes.txt]
- name: report.utf8
  run: [report, --spec, tests/cli/specs/utf8_description.yaml, --grid, '5', --out, '<WORK>']
  exit: 0
  exists: [utf8_description.tex, index.html]
  exists_with_pdflatex: [utf8_description.pdf]

# Systems with momentum: the momentum plot, no LARC.
- name: report.mixed
  run: [report, --model, snakeboard, --gait, 'phi = 0.3*sin(t); psi = sin(t)', --grid, '5', --out, '<WORK>']
  exit: 0
  exists: [momentum.png, dynamics.dat, trajectory.png]
  absent: [larc.png]

# ---- simulate (torque-driven) -----------------------------------------------------------------
- name: simulate.torque
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', '--initial-shape=1.0,-1.0', '--initial-shape-velocity=0.1,-0.1', --duration, '10', --steps, '10000']
  exit: 0
  stdout: '"energy_initial":.*"energy_final":.*"work":0'
- name: simulate.torque_spec
  run: [simulate, --spec, models/three_link_snake_paper.yaml, --torque, 'tau1 = 0.0001*sin(t); tau2 = 0', '--initial-shape=1.0,-1.0', --duration, '1', --steps, '100']
  exit: 0
  stdout: '"work":'
- name: simulate.torque_no_dynamics
  run: [simulate, --spec, tests/specs/good/massless.yaml, --torque, 'tau1 = 0; tau2 = 0', --duration, '1']
  exit: 2
  stderr: 'has no dynamics'
- name: simulate.torque_bad
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '-1']
  exit: 2
  stderr: '--duration'

# Hostile torque runs: --steps 0 printed inf, 2e9 steps hung, a diverging run claimed the singular set.
- name: simulate.torque_steps_zero
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=1,-1', --steps, '0']
  exit: 2
  stderr: '--steps must be in 1..10000000'
  not_stdout: 'nan|inf'
- name: simulate.torque_steps_negative
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=1,-1', '--steps=-1']
  exit: 2
  stderr: '--steps must be in'
- name: simulate.torque_steps_huge
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=1,-1', --steps, '2000000000']
  exit: 2
  stderr: '--steps must be in'
- name: simulate.torque_periods
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=1,-1', --periods, '3']
  exit: 2
  stderr: '--periods applies to --gait only'
- name: simulate.torque_not_finite
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 1/0; tau2 = 0', --duration, '1', '--initial-shape=1,-1']
  exit: 2
  stderr: 'the torque law is not finite at t = 0'

# A blowing-up torque hits the work bound (the time reached and why), not minutes of step halving.
- name: simulate.torque_diverges
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 1e10; tau2 = 0', --duration, '1', '--initial-shape=1,-1', --max-evaluations, '20000']
  exit: 2
  stderr: 'stiff or blowing-up input: [0-9]+ evaluations reached at t = .*--max-evaluations'
  not_stdout: 'nan|inf'

# A long, smooth run at the work bound says so, with the work it would need (not "stiff").
- name: simulate.long_run
  run: [simulate, --model, chaplygin_sleigh, '--initial-body-velocity=0.1,0,0.2', --duration, '1e6', --max-evaluations, '20000']
  exit: 2
  stderr: 'the run is longer than the work bound: [0-9]+ evaluations reached at t = .* at a steady step size .*about .* evaluations would finish it.*--max-evaluations'
- name: simulate.torque_exp_cubed
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = exp(t^3); tau2 = 0', --duration, '3', '--initial-shape=1,-1', --max-evaluations, '50000']
  exit: 2
  stderr: 'evaluations reached at t = '
- name: simulate.torque_work_reported
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0.001*sin(t); tau2 = 0', --duration, '1', '--initial-shape=1,-1']
  exit: 0
  stdout: '"steps_taken":[1-9][0-9]*,"evaluations":[1-9][0-9]*,"max_error_estimate":'
- name: simulate.max_evaluations_bad
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=1,-1', --max-evaluations, '0']
  exit: 2
  stderr: 'locogen: error: .*--max-evaluations'

# Too few gait steps: a warning on stderr and in the JSON, with the estimate.
- name: simulate.coarse_steps
  run: [simulate, --model, three_link_snake, --steps, '2', --gait, 'alpha1 = 0.8 + 0.3*cos(t); alpha2 = -0.5 + 0.3*sin(t)']
  exit: 0
  stdout: '"accuracy_warning":"2 steps per period are too coarse'
  stderr: 'warning: 2 steps per period are too coarse'
- name: simulate.torque_overflow_velocity
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=1,-1', '--initial-shape-velocity=1e200,0']
  exit: 2
  stderr: 'not finite'
  not_stdout: 'nan|inf'
- name: simulate.torque_nan_initial
  run: [simulate, --model, three_link_snake, --torque, 'tau1 = 0; tau2 = 0', --duration, '1', '--initial-shape=nan,0']
  exit: 2
  stderr: '--initial-shape: ''nan'' is not a finite number'

# ---- simulate --gait-file: every bad gait file of tests/gaits/bad is rejected with its message
- name: badgait
  corpus: tests/gaits/bad/*.yaml
  run: [simulate, --model, three_link_snake, --gait-file, <FILE>]
  exit: 2

# The singular set says where a polynomial condition vanishes at the default parameters (issue
# 23: the toed snakeboard's 28-term factor has no zero there).
- name: eval.singular_set_no_zero_at_defaults
  run: [eval, --spec, tests/cli/specs/snakeboard_toed.yaml, --quantity, singular-set]
  exit: 0
  stdout: '"value":."a polynomial factor of the constraint determinant = 0 .28 terms.*: at the default parameters it has no zero .the smallest .f. is 0.00159'

# A mixed system's gait through a true rank drop between steps stops there with exit 3 (issue
# 23: it used to integrate the pole and print theta = 34 rad with exit 0).
- name: simulate.mixed_through_rank_drop
  run: [simulate, --model, two_wheel_snake, --gait, 'alpha1 = -1.5707963267948966 + 0.5*sin(t - 0.3); alpha2 = -1.5707963267948966 + 0.3*sin(t - 0.3)']
  exit: 3
  stderr: 'the gait meets the singular set at t = 0.(29999|30000)'
  not_stdout: 'net_displacement'
