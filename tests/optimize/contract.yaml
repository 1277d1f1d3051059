# The gait optimizer's CLI contract (optimize-gait, report --optimization): the format is
# described at the top of tests/cli/contract.yaml.
- name: optimize.initial
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --order, '1', --starts, '1', --steps, '100', --initial, 'alpha1 = 0.8 + 0.3*cos(t); alpha2 = -0.5 + 0.3*sin(t)']
  exit: 0
  stdout: '"converged":true'

# Never a non-finite value: DumpJson prints NaN and inf as null, and no value may read nan or inf
# (the class []:,[] holds the characters a JSON value follows).
- name: optimize.work_bound
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --order, '2', --starts, '1', --steps, '100', --max-evaluations, '2']
  exit: 0
  stdout: '"converged":false.*"status":"evaluation limit reached"'
  not_stdout: '[]:,[](null|-?nan|-?inf)'

# "evaluations" is what --max-evaluations bounds (NLopt's count per start), the objective
# evaluations with gradient beside it.
- name: optimize.evaluations_are_the_bound
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --order, '2', --starts, '1', --steps, '100', --max-evaluations, '2']
  exit: 0
  stdout: '"evaluations":2,"objective_evaluations":[0-2],'

# A --spec model: derived in-process and evaluated in CLN (one start after the other).
- name: optimize.spec
  run: [optimize-gait, --spec, models/three_link_snake.yaml, --objective, efficiency, --direction, x, --order, '1', --starts, '2', --steps, '20', --max-evaluations, '3']
  exit: 0
  stdout: '"model":"three_link_snake".*"starts":2'
- name: optimize.massless_identity
  run: [optimize-gait, --spec, tests/specs/good/massless.yaml, --objective, efficiency, --direction, x, --metric, identity, --order, '1', --starts, '1', --steps, '20', --max-evaluations, '3']
  exit: 0
  stdout: '"model":"massless_snake",.*"metric":"identity"'

# An infeasible initial gait is only a start: another start's optimum, with a warning.
- name: optimize.infeasible_initial_warning
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --order, '1', --starts, '3', --steps, '100', --initial, 'alpha1 = sin(t); alpha2 = sin(t)']
  exit: 0
  stdout: '"converged":true'
  stderr: 'warning: the initial gait is infeasible \(its normalized determinant falls to 0 < --min-det 0.05'

# Bad input: exit 2 with `locogen: error:` and the reason, never NaN. Gait and spec files report
# FILE:LINE:COL: error: as simulate does.
- name: optimize.infeasible
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --starts, '2', --steps, '20', --min-det, '0.9', --max-evaluations, '20']
  exit: 2
  stderr: '^locogen: error: no feasible gait found for --bound 2.5: .*no random gait'
- name: optimize.infeasible_initial
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --starts, '1', --steps, '20', --min-det, '0.9', --max-evaluations, '20', --initial, 'alpha1 = 0.5*sin(t); alpha2 = 0.5*cos(t)']
  exit: 2
  stderr: '^locogen: error: no feasible gait found.*the initial gait is infeasible: its normalized determinant'
- name: optimize.momentum
  run: [optimize-gait, --model, snakeboard, --objective, displacement, --direction, x]
  exit: 2
  stderr: '^locogen: error: model snakeboard is a mixed system .*needs three wheel constraints'
- name: optimize.no_shape
  run: [optimize-gait, --model, chaplygin_sleigh, --objective, displacement, --direction, x]
  exit: 2
  stderr: '^locogen: error: model chaplygin_sleigh has 0 shape variable.s.: a gait needs at least two'
- name: optimize.massless
  run: [optimize-gait, --spec, tests/specs/good/massless.yaml, --objective, efficiency, --direction, x]
  exit: 2
  stderr: '^locogen: error: model massless_snake has no mass-matrix \(no link masses\): use --metric identity'
- name: optimize.unknown_model
  run: [optimize-gait, --model, nosuch, --objective, displacement, --direction, x]
  exit: 2
  stderr: '^locogen: error: unknown model ''nosuch'''
- name: optimize.no_model
  run: [optimize-gait, --objective, displacement, --direction, x]
  exit: 2
  stderr: '^locogen: error: give exactly one of --model NAME or --spec SPEC'
- name: optimize.objective
  run: [optimize-gait, --model, three_link_snake, --objective, speed, --direction, x]
  exit: 2
  stderr: '^locogen: error: --objective must be displacement or efficiency'
- name: optimize.direction
  run: [optimize-gait, --model, three_link_snake, --objective, displacement, --direction, z]
  exit: 2
  stderr: '^locogen: error: --direction must be x, y or theta'
- name: optimize.metric
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --metric, riemann]
  exit: 2
  stderr: '^locogen: error: --metric must be mass or identity'
- name: optimize.min_det
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --min-det, '1.5']
  exit: 2
  stderr: '^locogen: error: --min-det must be in'
- name: optimize.min_det_zero
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --min-det, '0']
  exit: 2
  stderr: '^locogen: error: --min-det must be in'
- name: optimize.order
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --order, '0']
  exit: 2
  stderr: '^locogen: error: --order must be in 1..16'
- name: optimize.bound
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --bound, nan]
  exit: 2
  stderr: '^locogen: error: --bound: ''nan'' is not a finite number'
- name: optimize.bound_range
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --bound, '-1']
  exit: 2
  stderr: '^locogen: error: --bound must be in'
- name: optimize.starts
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --starts, '0']
  exit: 2
  stderr: '^locogen: error: --starts must be in 1..1000'
- name: optimize.steps
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --steps, '0']
  exit: 2
  stderr: '^locogen: error: --steps must be in 1..1000000'
- name: optimize.max_evaluations
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --max-evaluations, '0']
  exit: 2
  stderr: '^locogen: error: --max-evaluations must be in'
- name: optimize.seed_negative
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --seed, '-1']
  exit: 2
  stderr: '^locogen: error: --seed: ''-1'' is not a whole number'
- name: optimize.param
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --param, nosuch=1]
  exit: 2
  stderr: '^locogen: error: unknown parameter ''nosuch'''
- name: optimize.param_value
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --param, 'L=-1']
  exit: 2
  stderr: '^locogen: error: invalid parameters: parameter ''L'' must be > 0'
- name: optimize.sweep
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --sweep-bound, '1,-2']
  exit: 2
  stderr: '^locogen: error: --sweep-bound: every bound must be in'
- name: optimize.sweep_nan
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --sweep-bound, '1,nan']
  exit: 2
  stderr: '^locogen: error: --sweep-bound: ''nan'' is not a finite number'
- name: optimize.out_dir
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --out, /nonexistent-locogen-dir/g.yaml]
  exit: 2
  stderr: '^locogen: error: --out: directory /nonexistent-locogen-dir does not exist'
- name: optimize.out_empty
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --out, '']
  exit: 2
  stderr: '^locogen: error: --out: .*empty'
- name: optimize.sweep_empty
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --sweep-bound, '']
  exit: 2
  stderr: '^locogen: error: --sweep-bound: .*empty'

# A sweep writes FILE-1.yaml, ...: a file of the user's of that name stays (exit 2 before any work)
# unless --force.
- name: optimize.sweep_file_exists
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --sweep-bound, '0.5,1', --out, '<WORK>/sw.yaml']
  exit: 2
  stderr: '^locogen: error: --out: the sweep writes .*sw-1.yaml .. .*sw-2.yaml, and .*sw-1.yaml exists.*--force'
  user_files: [sw-1.yaml]
  unchanged: [sw-1.yaml]
- name: optimize.initial_both
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --initial, 'alpha1 = 0; alpha2 = 0', --initial-file, g.yaml]
  exit: 2
  stderr: '^locogen: error: give at most one of --initial and --initial-file'
- name: optimize.initial_names
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --initial, 'beta = sin(t)']
  exit: 2
  stderr: '^locogen: error: --gait: unknown name ''beta'''
- name: optimize.initial_undefined
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --initial, 'alpha1 = sqrt(sin(t)); alpha2 = 0']
  exit: 2
  stderr: '^locogen: error: the initial gait: the gait''s derivative is undefined at t = 0 '
- name: optimize.initial_file
  run: [optimize-gait, --model, three_link_snake, --objective, efficiency, --direction, x, --initial-file, nonexistent-gait.yaml]
  exit: 2
  stderr: 'nonexistent-gait.yaml: error: cannot read gait file'

# report --optimization: a file that is not an optimize-gait result.
- name: optimize.report_bad_json
  run: [report, --model, three_link_snake, --optimization, tests/optimize/CMakeLists.txt, --out, '<WORK>/report_bad_json']
  exit: 2
  stderr: '^locogen: error: --optimization: .*CMakeLists.txt: not a locogen optimize-gait result: not a JSON object'
