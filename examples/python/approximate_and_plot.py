#!/usr/bin/env python3
"""Approximate a mesh with ssv and draw it under its SSVs with matplotlib (a PNG).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/approximate_and_plot.py \
        [--mesh data/meshes/bunny00.off] [--out out/python]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

import ssv  # noqa: E402


def ssv_surface(kind, p, r, n=16):
    """Sample points of one SSV's surface (for a scatter of the proxies)."""
    u = np.random.default_rng(0).normal(size=(n * n, 3))
    u /= np.linalg.norm(u, axis=1, keepdims=True)
    s, t = np.random.default_rng(1).uniform(0, 1, (2, n * n))
    core = p[0].copy()[None].repeat(n * n, 0)
    if kind >= 1:
        core += s[:, None] * (p[1] - p[0])
    if kind == 2:
        core += t[:, None] * (p[2] - p[0])
    return core + r * u


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--mesh", default="data/meshes/bunny00.off")
    ap.add_argument("--out", default="out/python")
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    mesh = ssv.load_mesh(args.mesh)
    a = ssv.approximate(mesh, progress=lambda stage, f: print(f"  {100 * f:5.1f} % {stage}"))
    print(f"{args.mesh}: {len(a)} SSVs, eps/diag {100 * a.error['epsilon_over_diag']:.2f} %")
    fig = plt.figure(figsize=(6, 6))
    ax = fig.add_subplot(projection="3d")
    tris = mesh.vertices[mesh.faces]
    ax.add_collection3d(Poly3DCollection(tris, facecolor=(0.6, 0.6, 0.6, 0.35), edgecolor="none"))
    colours = plt.cm.tab20(np.arange(len(a)) % 20)
    for i in range(len(a)):
        pts = ssv_surface(a.kind[i], a.points[i], a.radius[i])
        ax.scatter(pts[:, 0], pts[:, 1], pts[:, 2], s=1, color=colours[i])
    lo, hi = mesh.vertices.min(0), mesh.vertices.max(0)
    c, h = (lo + hi) / 2, (hi - lo).max() / 2
    ax.set_xlim(c[0] - h, c[0] + h)
    ax.set_ylim(c[1] - h, c[1] + h)
    ax.set_zlim(c[2] - h, c[2] + h)
    ax.set_title(f"{os.path.basename(args.mesh)}: {len(a)} SSVs")
    png = os.path.join(args.out, "approximate_and_plot.png")
    fig.savefig(png, dpi=100)
    assert os.path.getsize(png) > 10000, "the picture is empty"
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
