#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzzer build for SECONDS each, SSV_FUZZ_JOBS (nproc) at a time:
#   bash tests/scripts/fuzz.sh [SECONDS_PER_TARGET=60] [BUILD_DIR=build-asan]
# and folds a campaign's corpus into the committed seeds:
#   bash tests/scripts/fuzz.sh merge [BUILD_DIR=build-asan]
# CI (tests/scripts/test.sh) runs it for a few seconds per target; for a real campaign run e.g.
#   SSV_FUZZ_JOBS=1 bash tests/scripts/fuzz.sh 600 2>&1 | tee out/fuzz/campaign.log
# The build comes from `cmake --preset asan && cmake --build --preset asan --target fuzzers`
# (clang, ASan + UBSan, SSV_BUILD_FUZZERS=ON). Seeds: tests/fuzz/corpus/<target>/ (read only);
# the corpus grows in out/fuzz/corpus/<target>/ (kept between runs and minimised with
# -merge=1 after each run), crashes go to out/fuzz/crashes/<target>/ (reproduce:
# BUILD_DIR/tests/fuzz/fuzz_<target> CRASH_FILE). `merge` adds to tests/fuzz/corpus/<target>/
# only the units of out/fuzz/corpus/<target>/ of at most SSV_FUZZ_MERGE_MAX_LEN (4096) bytes
# that reach edges the seeds do not (-merge=1 -use_counters=0: new code, not new hit counts),
# so the committed corpus stays small (~100 KB a target) while CI's short run starts deep.
# Exit status: non-zero when any target found a crash, leak, timeout or failed invariant.
set -euo pipefail
cd "$(dirname "$0")/../.."
MODE=fuzz
if [ "${1:-}" = merge ]; then
  MODE=merge
  shift
fi
SECONDS_PER_TARGET=${1:-60}
[ "$MODE" = merge ] && SECONDS_PER_TARGET=0
BUILD=${2:-build-asan}
[ "$MODE" = merge ] && BUILD=${1:-build-asan}
OUT=${SSV_FUZZ_OUT:-out/fuzz}
JOBS=${SSV_FUZZ_JOBS:-$(nproc)}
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
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/fuzz/lsan.supp:print_suppressions=0}
# Inputs up to 8 KiB for the mesh readers (every branch of a reader is reachable in a few hundred
# bytes, and longer inputs only halve a campaign's executions), 64 KiB for the other targets;
# SSV_FUZZ_MAX_LEN overrides both.
FLAGS="-timeout=20 -rss_limit_mb=2048"
max_len_of() {  # target
  case $1 in
    fuzz_off | fuzz_obj | fuzz_stl | fuzz_ply | fuzz_gltf | fuzz_assimp) echo "${SSV_FUZZ_MAX_LEN:-8192}" ;;
    *) echo "${SSV_FUZZ_MAX_LEN:-65536}" ;;
  esac
}
run_one() {  # target
  local t=$1 name=${1#fuzz_}
  local FLAGS="$FLAGS -max_len=$(max_len_of "$t")"
  mkdir -p "$OUT/corpus/$name" "$OUT/crashes/$name" "$OUT/logs"
  local seeds=tests/fuzz/corpus/$name log=$OUT/logs/$name.log
  [ -d "$seeds" ] || seeds=
  if ! "$BUILD/tests/fuzz/$t" -max_total_time="$SECONDS_PER_TARGET" $FLAGS -print_final_stats=1 \
      -artifact_prefix="$OUT/crashes/$name/" "$OUT/corpus/$name" $seeds >"$log" 2>&1; then
    echo "fuzz: $t FAILED, log $log, inputs in $OUT/crashes/$name/:" >&2
    grep -E "ERROR|fuzz invariant|runtime error|SUMMARY" "$log" | head -5 >&2
    return 1
  fi
  local runs rss before
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$')
  rss=$(grep -o 'stat::peak_rss_mb: *[0-9]*' "$log" | grep -o '[0-9]*$')
  before=$(ls "$OUT/corpus/$name" | wc -l)
  # Minimise the kept corpus: a fresh folder with the units that cover everything it did.
  rm -rf "$OUT/corpus/$name.min" && mkdir -p "$OUT/corpus/$name.min"
  if "$BUILD/tests/fuzz/$t" -merge=1 $FLAGS "$OUT/corpus/$name.min" "$OUT/corpus/$name" \
      >"$OUT/logs/$name.merge.log" 2>&1; then
    rm -rf "$OUT/corpus/$name" && mv "$OUT/corpus/$name.min" "$OUT/corpus/$name"
  else
    echo "fuzz: $t corpus merge failed (log $OUT/logs/$name.merge.log); corpus kept as is" >&2
    rm -rf "$OUT/corpus/$name.min"
  fi
  echo "fuzz: $t ok ($runs runs in ${SECONDS_PER_TARGET} s, peak RSS ${rss} MB, corpus $before -> $(ls "$OUT/corpus/$name" | wc -l) units, $(cat "$OUT/corpus/$name"/* 2>/dev/null | wc -c) bytes)"
}
merge_one() {  # target: seeds += the campaign's small units with new edges
  local t=$1 name=${1#fuzz_}
  local FLAGS="$FLAGS -max_len=$(max_len_of "$t")"
  [ -d "$OUT/corpus/$name" ] || { echo "fuzz: $t no corpus in $OUT/corpus/$name" >&2; return 0; }
  mkdir -p "tests/fuzz/corpus/$name"
  local before pool=$OUT/corpus/$name.pool
  before=$(ls "tests/fuzz/corpus/$name" | wc -l)
  rm -rf "$pool" && mkdir -p "$pool"
  find "$OUT/corpus/$name" -maxdepth 1 -type f -size -$((MERGE_MAX_LEN + 1))c -exec cp {} "$pool/" \;
  "$BUILD/tests/fuzz/$t" -merge=1 -use_counters=0 $FLAGS "tests/fuzz/corpus/$name" "$pool" \
    >"$OUT/logs/$name.commit-merge.log" 2>&1 || { echo "fuzz: $t merge FAILED" >&2; return 1; }
  rm -rf "$pool"
  echo "fuzz: $t tests/fuzz/corpus/$name $before -> $(ls "tests/fuzz/corpus/$name" | wc -l) units, $(cat "tests/fuzz/corpus/$name"/* 2>/dev/null | wc -c) bytes"
}
export -f run_one merge_one max_len_of
MERGE_MAX_LEN=${SSV_FUZZ_MERGE_MAX_LEN:-4096}
export BUILD OUT SECONDS_PER_TARGET FLAGS MERGE_MAX_LEN
mkdir -p "$OUT/logs"
if [ "$MODE" = merge ]; then
  printf '%s\n' "${targets[@]}" | xargs -P "$JOBS" -I{} bash -c 'merge_one {}'
  exit
fi
echo "fuzz: ${#targets[@]} targets x ${SECONDS_PER_TARGET} s, $JOBS at a time" >&2
printf '%s\n' "${targets[@]}" | xargs -P "$JOBS" -I{} bash -c 'run_one {}'
