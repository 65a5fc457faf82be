#!/usr/bin/env bash
# Regenerates the README screenshots in viewer/doc/ (committed, each < 300 KB):
#   tori50_replay.png          a frame of the tori50 replay  (ssv simulate --replay, ssv view)
#   armadillo_edit_before.png  the editor on armadillo, automatic medial segmentation
#   armadillo_edit_after.png   the same after the cut in viewer/doc/armadillo_cut.edits.json
# Usage: cli/scripts/screenshots.sh [path/to/ssv]   (default build/cli/ssv)
# Needs xvfb-run (Mesa llvmpipe renders off-screen) and data/meshes from cli/scripts/setup.sh.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
ssv="$(realpath "${1:-$root/build/cli/ssv}")"
out="$root/viewer/doc"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out"
cd "$root"
shot() { xvfb-run -a -s "-screen 0 1600x1000x24" "$ssv" "$@"; }

echo "[screenshots] tori50 replay" >&2
"$ssv" simulate tori50 --seconds 4 --replay "$work/tori50.glb" --quiet
shot view "$work/tori50.glb" --screenshot "$out/tori50_replay.png" --time 3 --size 1000x600

# Front view of the armadillo, shifted right of the ImGui panel. The cut in the edit script
# carries its own camera (a closer front view), independent of this one.
cam='{"eye":[0,35,-400],"target":[70,35,0],"up":[0,1,0],"fovy_deg":40,"near":1,"far":3000}'
echo "[screenshots] armadillo editor before / after a cut" >&2
shot edit data/meshes/armadillo.off --screenshot "$out/armadillo_edit_before.png" \
  --size 1120x480 --camera "$cam"
shot edit data/meshes/armadillo.off --edits viewer/doc/armadillo_cut.edits.json \
  --screenshot "$out/armadillo_edit_after.png" --size 1120x480 --camera "$cam"
ls -l "$out"/*.png >&2
