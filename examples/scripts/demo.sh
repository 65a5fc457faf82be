#!/usr/bin/env bash
# The main job (README "Quick start"): set-up, build, approximate real CGAL meshes with the
# paper's medial-axis method (table + .ssv.json + .glb per mesh), simulate the drop15 scene with
# the SSV narrow phase, write its replay and a screenshot of it. Outputs go to out/demo/.
# Environment: SSV_BUILD_DIR (build), SSV_DEMO_OUT (out/demo), SSV_DEMO_QUICK=1 (short run).
set -euo pipefail
cd "$(dirname "$0")/../.."
bash examples/scripts/setup.sh
BUILD=${SSV_BUILD_DIR:-build}
OUT=${SSV_DEMO_OUT:-out/demo}
SECONDS_SIM=4
[ "${SSV_DEMO_QUICK:-0}" = 1 ] && SECONDS_SIM=0.5
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j"$(nproc)" --target ssv
SSV="$BUILD/cli/ssv"
mkdir -p "$OUT"

echo "demo: approximating real meshes (medial-axis method, --iou)" >&2
python3 docs/scripts/approx_table.py --ssv "$SSV" --method medial --out-dir "$OUT" --with-gltf \
  armadillo.off bunny00.off elephant.off dino.off homer.off knot1.off --iou \
  > "$OUT/approximations.md.tmp"
mv "$OUT/approximations.md.tmp" "$OUT/approximations.md"
cat "$OUT/approximations.md"

echo "demo: simulating drop15 for ${SECONDS_SIM} s (SSV narrow phase in Bullet)" >&2
"$SSV" simulate drop15 --collision ssv --seconds "$SECONDS_SIM" --replay "$OUT/drop15.glb" \
  --json > "$OUT/drop15.json.tmp"
mv "$OUT/drop15.json.tmp" "$OUT/drop15.json"
cat "$OUT/drop15.json"; echo

echo "demo: screenshot of the replay" >&2
xvfb-run -a -s "-screen 0 1280x800x24" "$SSV" view "$OUT/drop15.glb" --time "$SECONDS_SIM" \
  --screenshot "$OUT/drop15.png" --size 1280x800
echo "demo: outputs in $OUT/ (approximations.md, *.ssv.json, *.glb, drop15.glb, drop15.json, drop15.png)" >&2
