#!/usr/bin/env bash
# The main job (README "Quick start"): set-up, build, then approximate a few real CGAL meshes
# with swept sphere volumes and print a table. Outputs go to out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
BUILD=${SSV_BUILD_DIR:-build}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$BUILD" -j"$(nproc)" --target ssv
OUT=out/demo
mkdir -p "$OUT"
python3 scripts/approx_table.py --ssv "$BUILD/cli/ssv" --out "$OUT" \
  data/meshes/armadillo.off data/meshes/bunny00.off data/meshes/elephant.off \
  data/meshes/dino.off data/meshes/fandisk.off data/meshes/knot1.off
echo "demo: outputs in $OUT/" >&2
