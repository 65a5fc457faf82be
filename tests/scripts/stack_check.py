#!/usr/bin/env python3
"""Checks that the tori50 stack stands with the current fit (the guard for fit / merge changes).

The stack of 50 tori can depend on the fitted 8-capsule torus ring (an uneven ring leans the
torus above it; see docs/results.md). Any change to the fitting or the region merging changes the ring, so
run this before committing one:

    python3 tests/scripts/stack_check.py [--ssv build/cli/ssv] [--seeds 6] [--collision ssv,bullet]

It prints the ring (capsule mid-angles, gaps between consecutive capsules, lengths, radii) and,
for the built-in tori50 plus SEEDS re-jittered copies of it (same layout: layer i turned by
i·202.5° plus ±1° yaw and ±2 mm offsets, drawn from a fixed seed), the 10-s result of every
collision mode: standing, max tilt, penetration. Exit status 1 when any stack falls, 2 when
no fitted torus was found.
"""
import argparse
import glob
import json
import math
import os
import random
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))),
                                "docs", "scripts"))
from approx_table import find_ssv  # noqa: E402  (the same build lookup as the quality table)


def jittered_scene(seed, count=50, r=0.25):
    rng = random.Random(seed)
    bodies = []
    for i in range(count):
        yaw = rng.uniform(-1.0, 1.0) * math.pi / 180.0 + i * (math.pi + math.pi / 8)
        bodies.append({
            "name": "t%d" % i, "mesh": "torus",
            "position": [rng.uniform(-0.002, 0.002), rng.uniform(-0.002, 0.002),
                         r + 0.001 + i * (2 * r + 0.001)],
            "rotation": [0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2)],
            "max_ssvs": 8, "method": "medial"})
    return {"name": "tori50s%d" % seed, "ground": True, "stack": True, "bodies": bodies}


def ring_report(path):
    ssvs = json.load(open(path))["ssvs"]
    rows = []
    for s in ssvs:
        a, b = s["points"][0], s["points"][-1]
        mid = [(a[k] + b[k]) / 2 for k in range(3)]
        rows.append((math.degrees(math.atan2(mid[1], mid[0])) % 360, s["type"], s["radius"],
                     math.dist(a, b)))
    rows.sort()
    gaps = [(rows[(i + 1) % len(rows)][0] - rows[i][0]) % 360 for i in range(len(rows))]
    print("ring: %d SSVs (%s)" % (len(rows), ", ".join(sorted({r[1] for r in rows}))))
    print("  mid-angles (deg): " + " ".join("%.1f" % r[0] for r in rows))
    print("  gaps (deg):       " + " ".join("%.1f" % g for g in gaps) +
          "   (range %.1f-%.1f)" % (min(gaps), max(gaps)))
    print("  lengths (m):      " + " ".join("%.3f" % r[3] for r in rows))
    print("  radii (m):        " + " ".join("%.4f" % r[2] for r in rows))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ssv", default=find_ssv())
    ap.add_argument("--seeds", type=int, default=6, help="re-jittered copies besides tori50")
    ap.add_argument("--collision", default="ssv,bullet")
    ap.add_argument("--seconds", type=float, default=10.0)
    args = ap.parse_args()

    tmp = tempfile.mkdtemp(prefix="ssv_stack_")
    cache = os.path.join(tmp, "cache")
    scenes = ["tori50"]
    for s in range(1, args.seeds + 1):
        path = os.path.join(tmp, "tori50s%d.json" % s)
        with open(path, "w") as f:
            json.dump(jittered_scene(s), f)
        scenes.append(path)
    fell = 0
    print("| scene | collision | standing | max tilt (°) | max penetration (mm) | end penetration (mm) |")
    print("|---|---|---|---:|---:|---:|")
    for c in args.collision.split(","):
        for sc in scenes:
            p = subprocess.run([args.ssv, "simulate", sc, "--collision", c, "--quiet", "--json",
                                "--seconds", str(args.seconds), "--cache", cache],
                               capture_output=True, text=True)
            name = os.path.splitext(os.path.basename(sc))[0]
            if p.returncode != 0:
                fell += 1
                print("| %s | %s | FAILED: %s | | | |" % (name, c, (p.stderr.strip().splitlines() or ["?"])[-1]))
                continue
            d = json.loads(p.stdout)
            fell += 0 if d["standing"] else 1
            print("| %s | %s | %s | %.2f | %.2f | %.2f |" % (
                name, c, "yes" if d["standing"] else "**FELL**", d["max_tilt_deg"],
                1e3 * d["max_penetration"], 1e3 * d["penetration_at_end"]))
            sys.stdout.flush()
    fits = glob.glob(os.path.join(cache, "*.ssvs.json"))
    if not fits:
        print("stack_check: no fitted torus in %s" % cache, file=sys.stderr)
        return 2
    ring_report(fits[0])
    return 1 if fell else 0


if __name__ == "__main__":
    sys.exit(main())
