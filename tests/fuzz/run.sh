#!/usr/bin/env bash
# Runs every libFuzzer target for a bounded time on a fresh copy of its seed corpus; builds
# nothing. Fails (exit 1) on any finding: crash, uncaught exception, sanitizer report, leak,
# timeout (-timeout) or out-of-memory (-rss_limit_mb).
#
#   tests/fuzz/run.sh [BUILD_DIR [SECONDS_PER_TARGET [TARGET...]]]
#
# BUILD_DIR defaults to build/fuzz (configured with -DLOCOGEN_BUILD_FUZZ=ON, see
# tests/fuzz/CMakeLists.txt), SECONDS_PER_TARGET to 60. Crash inputs, logs and the grown corpora
# are left in BUILD_DIR/fuzz-out/TARGET/. Extra libFuzzer flags: FUZZ_FLAGS="-jobs=2 ...".
set -uo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
build="${1:-$root/build/fuzz}"
seconds="${2:-60}"
shift $(( $# > 2 ? 2 : $# ))
targets=("$@")
[ ${#targets[@]} -eq 0 ] && targets=(fuzz_spec_parser fuzz_expression fuzz_gait_file)

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"

seed_dirs() {
  case "$1" in
    fuzz_spec_parser) echo "$root/models $root/tests/specs/good $root/tests/specs/bad $root/tests/specs/unsupported" ;;
    fuzz_expression) echo "$root/tests/fuzz/seeds/expression" ;;
    fuzz_gait_file) echo "$root/tests/gaits $root/tests/gaits/bad" ;;
  esac
}
dict_of() {
  case "$1" in
    fuzz_spec_parser) echo "$root/tests/fuzz/spec.dict" ;;
    fuzz_expression) echo "$root/tests/fuzz/expression.dict" ;;
    fuzz_gait_file) echo "$root/tests/fuzz/spec.dict" ;;
  esac
}

failed=0
for target in "${targets[@]}"; do
  bin="$build/bin/$target"
  if [ ! -x "$bin" ]; then
    echo "run.sh: $bin not built (cmake --build $build --target fuzz_targets)" >&2
    failed=1
    continue
  fi
  out="$build/fuzz-out/$target"
  rm -rf "$out"
  mkdir -p "$out/corpus" "$out/artifacts"
  for d in $(seed_dirs "$target"); do
    find "$d" -maxdepth 1 -type f \( -name '*.yaml' -o -name '*.txt' \) -exec cp {} "$out/corpus/" \;
  done
  start=$(date +%s)
  # shellcheck disable=SC2086
  "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 -max_len=16384 \
         -dict="$(dict_of "$target")" -artifact_prefix="$out/artifacts/" -print_final_stats=1 \
         ${FUZZ_FLAGS:-} "$out/corpus" > "$out/log.txt" 2>&1
  rc=$?
  end=$(date +%s)
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$out/log.txt" | tail -1 | grep -o '[0-9]*$')
  artifacts=$(find "$out/artifacts" -type f | wc -l)
  if [ "$rc" -ne 0 ] || [ "$artifacts" -ne 0 ]; then
    echo "FAIL $target: exit $rc, $artifacts artifact(s) in $out/artifacts ($((end - start)) s); log: $out/log.txt"
    grep -m5 -E 'ERROR|FINDING|==[0-9]+==|SUMMARY' "$out/log.txt" | sed 's/^/  /'
    failed=1
  else
    echo "ok   $target: ${execs:-?} executions in $((end - start)) s, corpus $(find "$out/corpus" -type f | wc -l) inputs"
  fi
done
exit $failed
