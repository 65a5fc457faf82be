"""ssv.distance / ssv.signed_distance against brute force over random poses."""

import numpy as np
import pytest

import ssv


def random_set(rng, n):
    """n random SSVs: spheres, capsules and rectangles (perpendicular edges) near the origin."""
    kind = rng.integers(0, 3, n).astype(np.int32)
    pts = np.full((n, 3, 3), np.nan)
    for i in range(n):
        o = rng.uniform(-0.5, 0.5, 3)
        e0 = rng.normal(size=3)
        e0 *= rng.uniform(0.05, 0.4) / np.linalg.norm(e0)
        e1 = np.cross(e0, rng.normal(size=3))
        e1 *= rng.uniform(0.05, 0.4) / np.linalg.norm(e1)
        pts[i, 0] = o
        if kind[i] >= 1:
            pts[i, 1] = o + e0
        if kind[i] == 2:
            pts[i, 2] = o + e1
    return ssv.Approximation.from_arrays(kind, pts, rng.uniform(0.02, 0.15, n))


def core_samples(a, m=25):
    """Dense points on every core (parameters on an m or m x m grid) and their radii."""
    out = []
    t = np.linspace(0.0, 1.0, m)
    for k, p, r in zip(a.kind, a.points, a.radius):
        if k == 0:
            s = p[:1]
        elif k == 1:
            s = p[0] + t[:, None] * (p[1] - p[0])
        else:
            u, v = np.meshgrid(t, t)
            s = p[0] + u.reshape(-1, 1) * (p[1] - p[0]) + v.reshape(-1, 1) * (p[2] - p[0])
        out.append((s, r))
    return out


def random_poses(rng, n):
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    xyz = rng.uniform(-1.2, 1.2, (n, 3))
    return np.hstack([xyz, q])


def to_matrix(pose):
    x, y, z, w, i, j, k = pose
    R = np.array([
        [1 - 2 * (j * j + k * k), 2 * (i * j - k * w), 2 * (i * k + j * w)],
        [2 * (i * j + k * w), 1 - 2 * (i * i + k * k), 2 * (j * k - i * w)],
        [2 * (i * k - j * w), 2 * (j * k + i * w), 1 - 2 * (i * i + j * j)],
    ])
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, [x, y, z]
    return T


def test_distance_matches_brute_force_over_random_poses():
    rng = np.random.default_rng(5)
    a, b = random_set(rng, 6), random_set(rng, 5)
    poses = random_poses(rng, 40)
    d = ssv.distance(a, b, poses)
    assert d["distance"].shape == (40,) and d["distance"].dtype == np.float64
    for key in ("point_a", "point_b", "normal"):
        assert d[key].shape == (40, 3) and d[key].dtype == np.float64
    sa = core_samples(a)
    sb = core_samples(b)
    spacing = 0.4 * np.sqrt(2) / 24  # the largest sample spacing on a core
    for n, pose in enumerate(poses):
        T = to_matrix(pose)
        brute = np.inf
        for pa, ra in sa:
            for pb, rb in sb:
                qb = pb @ T[:3, :3].T + T[:3, 3]
                diff = pa[:, None, :] - qb[None, :, :]
                brute = min(brute, np.sqrt((diff ** 2).sum(-1)).min() - ra - rb)
        got = d["distance"][n]
        assert got <= brute + 1e-9  # sampling only finds pairs at least as far
        assert got >= brute - 2 * spacing
        assert np.linalg.norm(d["normal"][n]) == pytest.approx(1.0)
        gap = d["point_b"][n] - d["point_a"][n]
        assert np.linalg.norm(gap) == pytest.approx(abs(got), abs=1e-9)
        # point_a lies on the surface of a's SSV ssv_a (unless the cores intersect: then the
        # normal is the centre-to-centre direction and the points are the cores' point ± r).
        i, j = d["ssv_a"][n], d["ssv_b"][n]
        if got <= -(a.radius[i] + b.radius[j]) + 1e-12:
            continue
        one = ssv.Approximation.from_arrays(a.kind[i:i + 1], a.points[i:i + 1], a.radius[i:i + 1])
        assert ssv.signed_distance(one, d["point_a"][n:n + 1])[0] == pytest.approx(0.0, abs=1e-9)


def test_matrix_and_quaternion_poses_agree():
    rng = np.random.default_rng(9)
    a, b = random_set(rng, 4), random_set(rng, 4)
    poses = random_poses(rng, 25)
    d7 = ssv.distance(a, b, poses)
    d44 = ssv.distance(a, b, np.stack([to_matrix(p) for p in poses]))
    assert np.allclose(d7["distance"], d44["distance"], atol=1e-12)
    one = ssv.distance(a, b, poses, threads=1)  # any thread count: the same numbers
    assert np.array_equal(one["distance"], d7["distance"])


def test_signed_distance_matches_brute_force():
    rng = np.random.default_rng(3)
    a = random_set(rng, 5)
    x = rng.uniform(-1, 1, (200, 3))
    got = ssv.signed_distance(a, x)
    assert got.shape == (200,) and got.dtype == np.float64
    brute = np.full(200, np.inf)
    for p, r in core_samples(a, 61):
        dd = np.sqrt(((x[:, None, :] - p[None]) ** 2).sum(-1)).min(1) - r
        brute = np.minimum(brute, dd)
    assert (got <= brute + 1e-9).all() and (got >= brute - 0.02).all()
    centre = a.points[0, 0:1]  # inside the first SSV: negative
    assert ssv.signed_distance(a, centre)[0] <= -a.radius[0] + 1e-12


@pytest.mark.parametrize("poses,match", [
    (np.zeros((3, 6)), "poses"),
    (np.zeros((2, 7)), "quaternion"),
    (np.tile(np.eye(4) * 2, (2, 1, 1)), "rigid"),
    (np.full((1, 7), np.nan), "finite"),
])
def test_bad_poses_raise(poses, match):
    rng = np.random.default_rng(1)
    a = random_set(rng, 2)
    with pytest.raises(ValueError, match=match):
        ssv.distance(a, a, poses)


def test_bad_points_and_empty_sets_raise():
    rng = np.random.default_rng(1)
    a = random_set(rng, 2)
    empty = ssv.Approximation.from_arrays(np.zeros(0, np.int32), np.zeros((0, 3, 3)), np.zeros(0))
    with pytest.raises(ValueError, match="points"):
        ssv.signed_distance(a, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="no SSVs"):
        ssv.distance(a, empty, np.zeros((1, 7)) + [0, 0, 0, 1, 0, 0, 0])
    with pytest.raises(ValueError, match="threads"):
        ssv.signed_distance(a, np.zeros((1, 3)), threads=-2)
