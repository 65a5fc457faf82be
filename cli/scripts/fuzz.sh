#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzzer build for SECONDS each, nproc targets at a time:
#   bash cli/scripts/fuzz.sh [SECONDS_PER_TARGET=60] [BUILD_DIR=build-asan]
# CI (cli/scripts/test.sh) runs it for a few seconds per target; for a real campaign run e.g.
#   bash cli/scripts/fuzz.sh 600
# The build comes from `cmake --preset asan && cmake --build --preset asan --target fuzzers`
# (clang, ASan + UBSan, SSV_BUILD_FUZZERS=ON). Seeds: tests/fuzz/corpus/<target>/ (read only);
# new corpus units go to out/fuzz/corpus/<target>/ (kept between runs), crashes to
# out/fuzz/crashes/<target>/ (reproduce: BUILD_DIR/tests/fuzz/fuzz_<target> CRASH_FILE).
# Exit status: non-zero when any target found a crash, leak, timeout or failed invariant.
set -euo pipefail
cd "$(dirname "$0")/../.."
SECONDS_PER_TARGET=${1:-60}
BUILD=${2:-build-asan}
OUT=${SSV_FUZZ_OUT:-out/fuzz}
targets=()
for f in "$BUILD"/tests/fuzz/fuzz_*; do
  [ -x "$f" ] || continue
  # SSV_FUZZ_SKIP: an extended regex of target names to leave out (CI: known open findings).
  if [ -n "${SSV_FUZZ_SKIP:-}" ] && [[ "$(basename "$f")" =~ ${SSV_FUZZ_SKIP} ]]; then
    echo "fuzz: skipping $(basename "$f") (SSV_FUZZ_SKIP)" >&2
    continue
  fi
  targets+=("$(basename "$f")")
done
if [ ${#targets[@]} -eq 0 ]; then
  echo "fuzz: no fuzzers in $BUILD/tests/fuzz (build with: cmake --preset asan && cmake --build --preset asan --target fuzzers)" >&2
  exit 2
fi
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
run_one() {  # target
  local t=$1 name=${1#fuzz_}
  mkdir -p "$OUT/corpus/$name" "$OUT/crashes/$name" "$OUT/logs"
  local seeds=tests/fuzz/corpus/$name
  [ -d "$seeds" ] || seeds=
  if "$BUILD/tests/fuzz/$t" -max_total_time="$SECONDS_PER_TARGET" -max_len=65536 -timeout=20 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$OUT/crashes/$name/" \
      "$OUT/corpus/$name" $seeds >"$OUT/logs/$name.log" 2>&1; then
    echo "fuzz: $t ok ($(grep -o 'stat::number_of_executed_units: *[0-9]*' "$OUT/logs/$name.log" | grep -o '[0-9]*$') runs, corpus $(ls "$OUT/corpus/$name" | wc -l))"
  else
    echo "fuzz: $t FAILED, log $OUT/logs/$name.log, inputs in $OUT/crashes/$name/:" >&2
    grep -E "ERROR|fuzz invariant|runtime error|SUMMARY" "$OUT/logs/$name.log" | head -5 >&2
    return 1
  fi
}
export -f run_one
export BUILD OUT SECONDS_PER_TARGET
echo "fuzz: ${#targets[@]} targets x ${SECONDS_PER_TARGET} s, $(nproc) at a time" >&2
printf '%s\n' "${targets[@]}" | xargs -P "$(nproc)" -I{} bash -c 'run_one {}'
