#!/usr/bin/env python3
"""Writes scenes/data/tori1000_walls.json: the 1,000-tori pile of issue 33.

10 x 10 x 10 tori (the built-in "torus" mesh at size 0.8 m: R = 0.32 m, r = 0.08 m; 8 capsules
each, method medial_capsules), seeded uniform random orientations (Shoemake, Python's
random.Random(1000)), on a 1 m grid whose lowest layer is at z = 0.6 m, inside four 0.25 m thick,
11.6 m high walls around a 10 x 10 m floor. The tori's bounding spheres (0.4 m radius) are clear
of each other and of the floor at t = 0. Deterministic: the same file every run.

Usage: make_tori_pile.py [OUT.json]   (default: scenes/data/tori1000_walls.json next to this repo)
"""
import json
import math
import os
import random
import sys

SIDE, LAYERS, PITCH, LOWEST, THICK = 10, 10, 1.0, 0.6, 0.25


def shoemake(rng):
    """Uniform random unit quaternion (x, y, z, w)."""
    u1, u2, u3 = rng.random(), rng.random(), rng.random()
    a, b = math.sqrt(1.0 - u1), math.sqrt(u1)
    return [a * math.sin(2 * math.pi * u2), a * math.cos(2 * math.pi * u2),
            b * math.sin(2 * math.pi * u3), b * math.cos(2 * math.pi * u3)]


def walls(inner, height):
    out = []
    for k in range(4):
        along_x = k < 2
        sign = 1.0 if k % 2 == 0 else -1.0
        half = [inner + 2 * THICK, THICK, 0.5 * height] if along_x else \
               [THICK, inner + 2 * THICK, 0.5 * height]
        pos = [0.0, sign * (inner + THICK), 0.5 * height] if along_x else \
              [sign * (inner + THICK), 0.0, 0.5 * height]
        out.append({"half_extents": half, "position": pos})
    return out


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out = sys.argv[1] if len(sys.argv) > 1 else \
        os.path.join(here, "..", "..", "scenes", "data", "tori1000_walls.json")
    rng = random.Random(1000)
    bodies = []
    for i in range(SIDE * SIDE * LAYERS):
        col, row, layer = i % SIDE, (i // SIDE) % SIDE, i // (SIDE * SIDE)
        q = shoemake(rng)
        bodies.append({"name": "torus_%d" % i, "mesh": "torus", "size": 0.8,
                       "method": "medial_capsules", "max_ssvs": 8,
                       "position": [(col - 0.5 * (SIDE - 1)) * PITCH,
                                    (row - 0.5 * (SIDE - 1)) * PITCH, LOWEST + layer * PITCH],
                       "rotation": [round(c, 12) for c in q]})
    scene = {"name": "tori1000_walls", "ground": True,
             "walls": walls(0.5 * SIDE * PITCH, LOWEST + LAYERS * PITCH + PITCH),
             "bodies": bodies}
    with open(out, "w") as f:
        json.dump(scene, f, indent=None, separators=(", ", ": "))
        f.write("\n")


if __name__ == "__main__":
    main()
