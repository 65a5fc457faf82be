#!/usr/bin/env bash
# The main job (README "Quick start"): set-up, build, approximate real CGAL meshes with the
# paper's medial-axis method (table + .ssv.json + .glb per mesh), one real game asset end to end
# (assimp-testmodels' COLLADA duck: approximation, picture, a drop scene), simulate the drop15 scene with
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

# One real game asset end to end: the COLLADA duck of Debian's assimp-testmodels (4,212
# triangles, in centimetres), approximated, pictured under its SSVs and dropped as a scene.
DUCK=/usr/share/assimp/models/Collada/duck.dae
echo "demo: a real game asset: $DUCK (approximation, picture, drop scene)" >&2
# From a copy in OUT: the viewer and scenes open meshes in the .ssv.json's / scene's folder only.
cp "$DUCK" "$OUT/duck.dae"
SSV_ABS="$(realpath "$SSV")"
(cd "$OUT" && "$SSV_ABS" approximate duck.dae --scale 0.01 -o duck.ssv.json --gltf duck.glb --quiet &&
  xvfb-run -a -s "-screen 0 1000x700x24" "$SSV_ABS" view duck.ssv.json --screenshot duck.png \
    --size 800x560)
cat > "$OUT/duck_drop.json" <<'JSON'
{"name": "duck_drop", "bodies": [
  {"name": "duck0", "mesh": "duck.dae", "size": 0.5, "position": [0, 0, 0.4], "max_ssvs": 12},
  {"name": "duck1", "mesh": "duck.dae", "size": 0.5, "position": [0.1, 0, 1.0], "max_ssvs": 12,
   "rotation": [0.3826834, 0, 0, 0.9238795]},
  {"name": "duck2", "mesh": "duck.dae", "size": 0.5, "position": [-0.1, 0.05, 1.6], "max_ssvs": 12,
   "rotation": [0, 0.3826834, 0, 0.9238795]},
  {"name": "duck3", "mesh": "duck.dae", "size": 0.5, "position": [0, -0.1, 2.2], "max_ssvs": 12}]}
JSON
"$SSV" simulate "$OUT/duck_drop.json" --collision ssv --seconds "$SECONDS_SIM" \
  --replay "$OUT/duck_drop.glb" --json > "$OUT/duck_drop.json.out.tmp"
mv "$OUT/duck_drop.json.out.tmp" "$OUT/duck_drop.metrics.json"
xvfb-run -a -s "-screen 0 1280x800x24" "$SSV" view "$OUT/duck_drop.glb" --time "$SECONDS_SIM" \
  --screenshot "$OUT/duck_drop.png" --size 1000x600

echo "demo: simulating drop15 for ${SECONDS_SIM} s (SSV narrow phase in Bullet)" >&2
"$SSV" simulate drop15 --collision ssv --seconds "$SECONDS_SIM" --replay "$OUT/drop15.glb" \
  --json > "$OUT/drop15.json.tmp"
mv "$OUT/drop15.json.tmp" "$OUT/drop15.json"
cat "$OUT/drop15.json"; echo

echo "demo: screenshot of the replay" >&2
xvfb-run -a -s "-screen 0 1280x800x24" "$SSV" view "$OUT/drop15.glb" --time "$SECONDS_SIM" \
  --screenshot "$OUT/drop15.png" --size 1280x800
echo "demo: outputs in $OUT/ (approximations.md, *.ssv.json, *.glb, duck.png, duck_drop.glb, duck_drop.metrics.json, duck_drop.png, drop15.glb, drop15.json, drop15.png)" >&2
