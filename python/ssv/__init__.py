"""SSV Toolkit for Python: swept sphere volumes from triangle meshes.

Fit spheres, capsules and rounded rectangles to a closed mesh (Kim et al., "User-Guided
Volumetric Approximation Using Swept Sphere Volumes"), query distances between SSV sets for
planners, export them, and simulate rigid bodies with them in Bullet.

    import ssv
    a = ssv.approximate("bunny.off")          # the same SSVs as `ssv approximate bunny.off`
    a.save("bunny.ssv.json")                  # the same bytes as `-o bunny.ssv.json`
    d = ssv.distance(a, a, poses)             # (N, 4, 4) or (N, 7) poses of b in a's frame
    r = ssv.simulate("drop15", seconds=2.0)   # r.trajectories: (T, B, 7)

Functions: load_mesh, approximate, load, distance, signed_distance, simulate; classes Mesh,
Approximation, SimResult; ssv.batch.approximate_folder for folders on a Dask cluster.
Errors are ValueError (bad input) or OSError (files) carrying the CLI's one-line message.
Lengths are metres; poses are x, y, z, qw, qx, qy, qz or 4x4 rigid transforms.
"""

from ssv._ssv import (
    APPROXIMATION_VERSION,
    Approximation,
    Mesh,
    SimResult,
    approximate,
    distance,
    load,
    load_mesh,
    signed_distance,
    simulate,
)
from ssv import batch

__version__ = "0.1.0"
__all__ = [
    "APPROXIMATION_VERSION",
    "Approximation",
    "Mesh",
    "SimResult",
    "approximate",
    "batch",
    "distance",
    "load",
    "load_mesh",
    "signed_distance",
    "simulate",
]
