#!/usr/bin/env python3
"""Distances between two SSV sets for a batch of poses, as a motion planner queries them.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/planner_distance.py \
        [--mesh data/meshes/elephant.off] [--poses 100000]
"""

import argparse
import os
import time

import numpy as np

import ssv


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", default="data/meshes/elephant.off")
    ap.add_argument("--poses", type=int, default=100000)
    ap.add_argument("--out", default=None, help="unused; accepted for the CI runner")
    args = ap.parse_args()
    a = ssv.approximate(args.mesh)
    diag = a.error["bbox_diagonal"]
    rng = np.random.default_rng(0)
    q = rng.normal(size=(args.poses, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    poses = np.hstack([rng.uniform(-diag, diag, (args.poses, 3)), q])  # x, y, z, qw, qx, qy, qz
    t = time.perf_counter()
    d = ssv.distance(a, a, poses)
    seconds = time.perf_counter() - t
    pairs = args.poses * len(a) * len(a)
    hits = int((d["distance"] < 0).sum())
    print(f"{len(a)} x {len(a)} SSVs, {args.poses} poses in {seconds * 1000:.1f} ms "
          f"({pairs / seconds / 1e6:.1f} M SSV pairs/s on {os.cpu_count()} cores); "
          f"{hits} poses in collision, nearest free {d['distance'][d['distance'] >= 0].min():.4g} m")
    assert np.isfinite(d["distance"]).all() and 0 < hits < args.poses


if __name__ == "__main__":
    main()
