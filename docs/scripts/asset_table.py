#!/usr/bin/env python3
"""Runs `ssv approximate --json --iou` on real assets as artists ship them (open, non-manifold,
multi-part) and prints a Markdown table: asset | format | triangles | defects | SSVs |
union eps/diag | IoU | union Hausdorff/diag | seconds, then a median row. The defects are the
`.ssv.json` `source.defects` counts (boundary edges / non-manifold edges / non-manifold vertices /
components / flipped patches). A refused asset gets its one-line error.

usage: docs/scripts/asset_table.py [--ssv BUILD/cli/ssv] [--models DIR] [--more] [files...]
Without files: the real models issue 29 names (REAL; with --more also MORE) of Debian's
assimp-testmodels under --models (default /usr/share/assimp/models). Python 3 standard library only.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
# The real models issue 29 names (game and film assets in several formats).
REAL = ["STL/Spider_binary.stl", "OBJ/spider.obj", "FBX/spider.fbx", "STL/Wuson.stl",
        "OBJ/WusonOBJ.obj", "PLY/Wuson.ply", "Collada/duck.dae", "BLEND/HUMAN.blend",
        "BLEND/Suzanne_248.blend", "Collada/teapots.DAE", "3DS/fels.3ds",
        "glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb", "STL/sphereWithHole.stl"]
# Further STL/OBJ models with defects the readers' section measures (--more).
MORE = ["STL/Spider_ascii.stl", "OFF/Wuson.off", "STL/3DSMaxExport.STL", "OBJ/regr01.obj",
        "OBJ/concave_polygon.obj"]


def median(v):
    v = sorted(v)
    n = len(v)
    return v[n // 2] if n % 2 else 0.5 * (v[n // 2 - 1] + v[n // 2])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--ssv", default=os.path.join(ROOT, "build", "cli", "ssv"))
    ap.add_argument("--models", default="/usr/share/assimp/models")
    ap.add_argument("--more", action="store_true", help="also the MORE models")
    ap.add_argument("files", nargs="*")
    args = ap.parse_args()
    files = args.files or [os.path.join(args.models, f) for f in REAL + (MORE if args.more else [])]
    rows = []
    print("| asset | format | triangles | defects (b / nme / nmv / comp / flip) | SSVs | "
          "union ε/diag | IoU | union Hausdorff/diag | seconds |")
    print("|---|---|---:|---|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for path in files:
            out = os.path.join(tmp, "a.ssv.json")
            p = subprocess.run([args.ssv, "approximate", path, "-o", out, "--json", "--quiet",
                                "--iou"], capture_output=True, text=True)
            name = os.path.relpath(path, args.models) if path.startswith(args.models) else path
            fmt = os.path.splitext(path)[1][1:].upper()
            if p.returncode != 0:
                err = (p.stderr.strip().splitlines() or ["exit %d" % p.returncode])[-1]
                print("| %s | %s | | refused: %s | | | | | |" % (name, fmt, err))
                continue
            j = json.loads(p.stdout)
            with open(out) as f:
                src = json.load(f)["source"]
            d = src.get("defects", {})
            fmt = src.get("format", fmt).replace(" Importer", "")
            defects = "%d / %d / %d / %d / %d" % (
                d.get("boundary_edges", 0), d.get("non_manifold_edges", 0),
                d.get("non_manifold_vertices", 0), d.get("components", 0),
                d.get("flipped_patches", 0))
            rows.append(j)
            print("| %s | %s | %d | %s | %d | %.2f %% | %.3f | %.2f %% | %.2f |" % (
                name, fmt, j["triangles"], defects, j["ssvs"],
                100.0 * j["union_epsilon_over_diag"], j["iou"],
                100.0 * j["union_hausdorff_over_diag"], j["seconds"]))
    if rows:
        print("| **median** | | %d | | %d | %.2f %% | %.3f | %.2f %% | %.2f |" % (
            median([j["triangles"] for j in rows]), median([j["ssvs"] for j in rows]),
            100.0 * median([j["union_epsilon_over_diag"] for j in rows]),
            median([j["iou"] for j in rows]),
            100.0 * median([j["union_hausdorff_over_diag"] for j in rows]),
            median([j["seconds"] for j in rows])))
    return 0


if __name__ == "__main__":
    sys.exit(main())
