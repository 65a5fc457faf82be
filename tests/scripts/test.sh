#!/usr/bin/env bash
# Set-up, build, and the whole test suite (the README's test command; .ci/run calls it):
#   1. Release build (g++, -Werror; the thread-safe Bullet built from Debian's source package,
#      cached outside the clone by setup.sh) + ctest; the package checks
#      (tests/install/package_check.sh: install, example, .deb); then everything built against
#      Debian's libbullet-dev (-DSSV_BULLET=system) + its sim and scenes tests;
#   2. sanitizer build (cmake --preset asan: clang -O1, ASan + UBSan, plus the libFuzzer
#      targets; the same g++-built thread-safe Bullet, static, not instrumented) + ctest of
#      the whole suite again (except the README end-to-end script, which the Release run
#      covers). The preset raises the inliner's threshold: UBSan's null /
#      alignment / object-size checks make Eigen's and nanoflann's one-line accessors too
#      "big" to inline, and the approximation then runs a few times slower;
#      tests compiled with SSV_SANITIZED=1 also skip repeats the Release run already makes;
#   3. a short fuzz run of every target (SSV_FUZZ_SECONDS per target, default 10).
# SSV_SKIP_SANITIZERS=1 stops after step 1; SSV_UNITY_BUILD=OFF builds file by file. Prints the
# time of every phase.
set -euo pipefail
cd "$(dirname "$0")/../.."
JOBS=$(nproc)
t_start=$(date +%s)
t_last=$t_start
phase() {  # name
  local now
  now=$(date +%s)
  echo "test.sh: $1 took $((now - t_last)) s (total $((now - t_start)) s)" >&2
  t_last=$now
}
bash examples/scripts/setup.sh
phase "set-up"
BUILD=${SSV_BUILD_DIR:-build}
# Unity builds (CMake batches of 8 sources per library) halve the compile time on 2 cores; the
# sources are kept unity-safe (no clashing file-local names), which CI checks by building so.
UNITY=${SSV_UNITY_BUILD:-ON}
# ccache (when installed) lets the system-Bullet build reuse every object that does not see
# Bullet (paths are made relative to the clone, so both build folders hash alike).
LAUNCHER=()
if command -v ccache >/dev/null; then
  export CCACHE_BASEDIR=$PWD
  LAUNCHER=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
# The default Bullet: Debian's source package built thread-safe (cached by setup.sh).
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD="$UNITY" "${LAUNCHER[@]}" >/dev/null
cmake --build "$BUILD" -j"$JOBS"
phase "Release build"
(cd "$BUILD" && ctest --output-on-failure -j"$JOBS" --timeout 600)
phase "Release tests"
# Install into a temporary prefix, the example built out of tree against it, the .deb
# (SSV_DEB_CHROOT=1 also installs it in a clean Debian 12 root).
bash tests/install/package_check.sh "$BUILD"
phase "package checks"
# Debian's libbullet-dev (-DSSV_BULLET=system, not thread-safe) stays a supported build:
# everything builds against it, and its sim and scenes tests run (SSV_SKIP_SYSTEM_BULLET=1
# leaves this step out).
if [ "${SSV_SKIP_SYSTEM_BULLET:-0}" != 1 ]; then
  cmake -S . -B "$BUILD-system" -DCMAKE_BUILD_TYPE=Release -DCMAKE_UNITY_BUILD="$UNITY" \
    -DSSV_BULLET=system "${LAUNCHER[@]}" >/dev/null
  cmake --build "$BUILD-system" -j"$JOBS"
  phase "system-Bullet build"
  (cd "$BUILD-system" && ctest --output-on-failure -j"$JOBS" --timeout 600 -L '^(sim|scenes)$')
  phase "system-Bullet sim/scenes tests"
fi
if [ "${SSV_SKIP_SANITIZERS:-0}" = 1 ]; then exit 0; fi
cmake --preset asan -DCMAKE_UNITY_BUILD="$UNITY" >/dev/null
cmake --build --preset asan -j"$JOBS"
phase "ASan+UBSan build"
ctest --preset asan -j"$JOBS" --timeout 900 -E '^readme_quickstart$'
phase "ASan+UBSan tests"
# SSV_FUZZ_SKIP (a regex of target names) leaves targets out; by default fuzz_assimp, whose
# findings are crashes inside the Open Asset Import Library (known, contained by the child
# process of asset_import.h; docs/results.md names them), not in the toolkit.
SSV_FUZZ_SKIP=${SSV_FUZZ_SKIP-^fuzz_assimp$} bash tests/scripts/fuzz.sh "${SSV_FUZZ_SECONDS:-10}" build-asan
phase "fuzzing"
