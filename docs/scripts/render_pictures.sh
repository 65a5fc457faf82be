#!/usr/bin/env bash
# Renders every picture used in README.md and docs/ from the current build:
#   viewer/doc/tori50_replay.png          a frame of the tori50 replay (ssv simulate --replay, ssv view)
#   viewer/doc/armadillo_edit_before.png  the editor on armadillo, automatic medial segmentation
#   viewer/doc/armadillo_edit_after.png   the same after the cut in viewer/doc/armadillo_cut.edits.json
#   viewer/doc/real_{spider,teapots,suzanne_248}.png  three assimp-testmodels assets under their SSVs
#   benchmarks/results/vm_ms_per_step.png, vm_over_time.png (and vm.md, vm.json)
#                                         the scene benchmarks and runs (benchmarks/scripts/bench_report.py)
# Usage: docs/scripts/render_pictures.sh [path/to/build]   (default build)
# Environment: SSV_PICTURES_SKIP_BENCH=1 renders the viewer screenshots only (seconds, not the
# minutes of the benchmarks); SSV_PICTURES_MACHINE names the results files (default vm, the
# name README.md and docs/ link to).
# Needs xvfb-run (Mesa llvmpipe renders off-screen), data/meshes from examples/scripts/setup.sh and,
# for the plots, a Release build with benchmarks and python3-matplotlib. The tables in README.md
# and docs/results.md that copy benchmarks/results/vm.md are not rewritten: copy them by hand.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
build="$(realpath "${1:-$root/build}")"
ssv="$build/cli/ssv"
machine="${SSV_PICTURES_MACHINE:-vm}"
fail() { echo "render_pictures: $*" >&2; exit 1; }
[ -x "$ssv" ] || fail "$ssv: not found or not executable; build first (cmake --build $build --target ssv)"
command -v xvfb-run >/dev/null || fail "xvfb-run not found; run examples/scripts/setup.sh"
[ -f "$root/data/meshes/armadillo.off" ] || fail "data/meshes/armadillo.off missing; run examples/scripts/setup.sh"
if [ "${SSV_PICTURES_SKIP_BENCH:-0}" != 1 ]; then
  [ -x "$build/benchmarks/ssv_bench" ] || fail "$build/benchmarks/ssv_bench not found; build the benchmarks (or SSV_PICTURES_SKIP_BENCH=1)"
fi
out="$root/viewer/doc"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
cd "$root"
shot() { xvfb-run -a -s "-screen 0 1600x1000x24" "$ssv" "$@"; }

echo "[render_pictures] tori50 replay" >&2
"$ssv" simulate tori50 --seconds 4 --replay "$work/tori50.glb" --quiet
shot view "$work/tori50.glb" --screenshot "$out/tori50_replay.png" --time 3 --size 1000x600

# Front view of the armadillo, shifted right of the ImGui panel. The cut in the edit script
# carries its own camera (a closer front view), independent of this one.
cam='{"eye":[0,35,-400],"target":[70,35,0],"up":[0,1,0],"fovy_deg":40,"near":1,"far":3000}'
echo "[render_pictures] armadillo editor before / after a cut" >&2
shot edit data/meshes/armadillo.off --screenshot "$out/armadillo_edit_before.png" \
  --size 1120x480 --camera "$cam"
shot edit data/meshes/armadillo.off --edits viewer/doc/armadillo_cut.edits.json \
  --screenshot "$out/armadillo_edit_after.png" --size 1120x480 --camera "$cam"
# Three real assets of Debian's assimp-testmodels under their SSVs (default options), each
# approximated from a copy in the work folder (the viewer opens only the .ssv.json's own folder).
echo "[render_pictures] real assets: spider.obj, teapots.DAE, Suzanne_248.blend" >&2
for m in OBJ/spider.obj Collada/teapots.DAE BLEND/Suzanne_248.blend; do
  f="$(basename "$m")"
  n="$(echo "${f%.*}" | tr 'A-Z' 'a-z')"
  cp "/usr/share/assimp/models/$m" "$work/$f"
  (cd "$work" && "$ssv" approximate "$f" -o "$n.ssv.json" --quiet && \
    xvfb-run -a -s "-screen 0 1000x700x24" "$ssv" view "$n.ssv.json" \
      --screenshot "$out/real_$n.png" --size 640x400)
done
ls -l "$out"/*.png >&2

if [ "${SSV_PICTURES_SKIP_BENCH:-0}" != 1 ]; then
  echo "[render_pictures] scene benchmarks and plots (minutes; drop15/hull decomposes once, ~90 s)" >&2
  /usr/bin/python3 benchmarks/scripts/bench_report.py --build "$build" --machine "$machine"
  ls -l benchmarks/results/"$machine"* >&2
fi
echo "[render_pictures] done; check the captions in README.md and docs/ against the new pictures" >&2
