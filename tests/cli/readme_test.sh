#!/usr/bin/env bash
# The README's Quick start commands themselves: the two commands are the ones in the README,
# .ci/run calls the test command verbatim, and the main job (examples/scripts/demo.sh) runs to the end
# against this build and writes its outputs. (The test command is what runs this test.)
set -euo pipefail
cd "$(dirname "$0")/../.."
BUILD=$1
block=$(awk '/^## Quick start/{f=1} f&&/^```sh/{g=1;next} g&&/^```/{exit} g{print}' README.md)
demo=$(printf '%s\n' "$block" | sed -n 1p | sed 's/ *#.*//')
test=$(printf '%s\n' "$block" | sed -n 2p | sed 's/ *#.*//')
[ "$(printf '%s\n' "$block" | grep -c .)" = 2 ] || { echo "Quick start must hold exactly two commands"; exit 1; }
[ "$demo" = "bash examples/scripts/demo.sh" ] || { echo "unexpected demo command: $demo"; exit 1; }
[ "$test" = "bash tests/scripts/test.sh" ] || { echo "unexpected test command: $test"; exit 1; }
grep -qxF "$test" .ci/run || { echo ".ci/run does not call '$test' verbatim"; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
SSV_BUILD_DIR="$BUILD" SSV_DEMO_OUT="$out" SSV_DEMO_QUICK=1 $demo
for f in approximations.md armadillo.ssv.json armadillo.glb duck.ssv.json duck.png duck_drop.glb \
  duck_drop.metrics.json duck_drop.png drop15.glb drop15.json drop15.png; do
  [ -s "$out/$f" ] || { echo "demo did not write $f"; exit 1; }
done
echo "readme quick start ok"
