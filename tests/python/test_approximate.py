"""ssv.approximate / Mesh / Approximation: parity with `ssv approximate`, contracts, errors."""

import json
import shutil

import numpy as np
import pytest

import ssv
from conftest import run_cli

PARITY = [
    ("cube.off", {}, []),
    ("icosahedron.off", {}, []),
    ("octahedron.off", {"method": "medial", "max_ssvs": 2}, ["--method", "medial", "--max-ssvs", "2"]),
    ("icosahedron.off", {"method": "components"}, ["--method", "components"]),
    ("icosahedron.off", {"level": "tight", "grid": 32}, ["--level", "tight", "--grid", "32"]),
    ("cube.off", {"method": "kmeans", "clusters": 3, "seed": 7}, ["--method", "kmeans", "--clusters", "3", "--seed", "7"]),
]


@pytest.mark.parametrize("name,kwargs,flags", PARITY)
def test_save_is_byte_identical_to_the_cli(tmp_path, ssv_exe, meshes, name, kwargs, flags):
    src = tmp_path / name
    shutil.copy(meshes / name, src)
    cli_out, py_out = tmp_path / "cli.ssv.json", tmp_path / "py.ssv.json"
    r = run_cli(ssv_exe, "approximate", name, "-o", cli_out, "-q", *flags, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    import os

    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        a = ssv.approximate(name, **kwargs)
        a.save(str(py_out))
        b = ssv.approximate(ssv.load_mesh(name), **kwargs)  # the same from a loaded Mesh
    finally:
        os.chdir(cwd)
    assert py_out.read_bytes() == cli_out.read_bytes()
    assert np.array_equal(b.points, a.points, equal_nan=True)
    assert np.array_equal(b.radius, a.radius)


def test_exports_are_byte_identical_to_the_cli(tmp_path, ssv_exe, meshes):
    src = str(meshes / "icosahedron.off")
    r = run_cli(ssv_exe, "approximate", src, "-o", tmp_path / "c.ssv.json", "-q", "--gltf",
                tmp_path / "c.glb", "--bullet", tmp_path / "c.bullet", "--mjcf", tmp_path / "c.xml",
                "--density", "500")
    assert r.returncode == 0, r.stderr
    a = ssv.approximate(src)
    a.to_gltf(str(tmp_path / "p.glb"), density=500)
    a.to_bullet(str(tmp_path / "p.bullet"))
    warnings = a.to_mjcf(str(tmp_path / "p.xml"), density=500)
    assert isinstance(warnings, list)
    for ext in ("glb", "bullet"):
        assert (tmp_path / f"p.{ext}").read_bytes() == (tmp_path / f"c.{ext}").read_bytes(), ext
    # The MJCF names its .stl beside it: equal up to that file name.
    xml_p = (tmp_path / "p.xml").read_text().replace("p.stl", "X.stl")
    xml_c = (tmp_path / "c.xml").read_text().replace("c.stl", "X.stl")
    assert xml_p == xml_c
    assert (tmp_path / "p.stl").read_bytes() == (tmp_path / "c.stl").read_bytes()


def test_arrays_dtypes_and_shapes(meshes):
    m = ssv.load_mesh(str(meshes / "icosahedron.off"))
    assert m.vertices.dtype == np.float64 and m.vertices.shape == (12, 3)
    assert m.faces.dtype == np.int32 and m.faces.shape == (20, 3)
    assert m.defects["closed"] and m.defects["manifold"] and m.defects["boundary_edges"] == 0
    a = ssv.approximate(m)
    k = len(a)
    assert k >= 1
    assert a.kind.dtype == np.int32 and a.kind.shape == (k,)
    assert a.points.dtype == np.float64 and a.points.shape == (k, 3, 3)
    assert a.radius.dtype == np.float64 and a.radius.shape == (k,)
    assert a.triangle_region.shape == (20,) and a.triangle_region.max() < k
    for i in range(k):  # rows beyond the core's points are NaN, the others finite
        used = a.kind[i] + 1
        assert np.isfinite(a.points[i, :used]).all() and np.isnan(a.points[i, used:]).all()
    e = a.error
    assert e["epsilon"] > 0 and e["epsilon_over_diag"] == pytest.approx(e["epsilon"] / e["bbox_diagonal"])
    assert a.stats["ssvs"] == k
    mp = a.mass_properties(1000.0)
    assert mp["mass"] == pytest.approx(1000.0 * mp["volume"]) and mp["volume"] > 0
    assert mp["center_of_mass"].shape == (3,) and mp["inertia"].shape == (3, 3)
    assert np.allclose(mp["inertia"], mp["inertia"].T)


def test_mesh_from_arrays_matches_the_file(meshes):
    m = ssv.load_mesh(str(meshes / "cube.off"))
    n = ssv.Mesh(m.vertices, m.faces.astype(np.int64))
    assert np.array_equal(n.vertices, m.vertices) and np.array_equal(n.faces, m.faces)
    a, b = ssv.approximate(m), ssv.approximate(n)
    assert np.array_equal(a.points, b.points, equal_nan=True) and np.array_equal(a.radius, b.radius)
    assert b.source == ""


def test_load_round_trip(tmp_path, meshes):
    a = ssv.approximate(str(meshes / "icosahedron.off"))
    p = tmp_path / "a.ssv.json"
    a.save(str(p))
    b = ssv.load(str(p))
    assert np.array_equal(a.kind, b.kind) and np.array_equal(a.radius, b.radius)
    assert np.array_equal(a.points, b.points, equal_nan=True)
    assert b.mass_properties()["volume"] == pytest.approx(a.mass_properties()["volume"])


def test_progress_receives_stages_in_order(meshes):
    seen = []
    ssv.approximate(str(meshes / "icosahedron.off"), method="medial",
                    progress=lambda stage, f: seen.append((stage, f)))
    stages = [s for s, _ in seen]
    assert "distance field" in stages and "fitting" in stages and stages[-1] == "done"
    fractions = [f for _, f in seen]
    assert fractions == sorted(fractions) and fractions[-1] == 1.0 and fractions[0] >= 0.0


def test_an_exception_in_progress_cancels_and_propagates(meshes):
    class Stop(Exception):
        pass

    def progress(stage, fraction):
        if stage == "medial axis":
            raise Stop(stage)

    with pytest.raises(Stop):
        ssv.approximate(str(meshes / "icosahedron.off"), progress=progress)


def test_file_errors_are_oserror_with_the_cli_message(tmp_path, ssv_exe):
    missing = str(tmp_path / "missing.off")
    with pytest.raises(OSError) as e:
        ssv.load_mesh(missing)
    r = run_cli(ssv_exe, "approximate", missing, "-o", tmp_path / "x.ssv.json", "-q")
    assert r.returncode == 1 and str(e.value) == r.stderr.strip()
    with pytest.raises(OSError):
        ssv.approximate(missing)
    with pytest.raises(OSError):
        ssv.load(str(tmp_path / "missing.ssv.json"))


def test_input_errors_are_valueerror_with_the_cli_message(tmp_path, ssv_exe, meshes):
    bad = tmp_path / "mesh.xyz"
    bad.write_text("1 2 3\n")
    with pytest.raises(ValueError, match="unknown mesh format"):
        ssv.load_mesh(str(bad))
    flat = tmp_path / "flat.off"  # every triangle degenerate: nothing to approximate
    flat.write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n")
    r = run_cli(ssv_exe, "approximate", flat, "-o", tmp_path / "x.ssv.json", "-q")
    assert r.returncode == 1
    with pytest.raises(ValueError) as e:
        ssv.approximate(str(flat))
    assert str(e.value) == r.stderr.strip()
    assert not ssv.load_mesh(str(meshes / "open_cube.off")).defects["closed"]
    empty = tmp_path / "empty.off"
    empty.write_text("")
    with pytest.raises(ValueError, match="empty"):
        ssv.load_mesh(str(empty))


@pytest.mark.parametrize("kwargs,match", [
    ({"method": "voxels"}, "method"),
    ({"level": "loose"}, "level"),
    ({"max_ssvs": 0}, "max_ssvs"),
    ({"grid": 4}, "grid"),
    ({"threads": -1}, "threads"),
    ({"separation_angle": 0.5}, "separation_angle"),
    ({"edits": "/nonexistent.edits.json"}, "cannot open"),
    ({"method": "kmeans", "edits": "x.edits.json"}, "medial or components"),
])
def test_bad_options_raise(meshes, kwargs, match):
    with pytest.raises((ValueError, OSError), match=match):
        ssv.approximate(str(meshes / "cube.off"), **kwargs)


@pytest.mark.parametrize("vertices,faces,match", [
    (np.zeros((3, 2)), np.zeros((1, 3), int), "vertices"),
    (np.zeros((3, 3)), np.zeros((1, 4), int), "faces"),
    (np.zeros((3, 3)), np.array([[0, 1, 3]]), "outside"),
    (np.zeros((3, 3)), np.array([[0.0, 1.0, 2.0]]), "integer"),
])
def test_bad_mesh_arrays_raise(vertices, faces, match):
    with pytest.raises(ValueError, match=match):
        ssv.Mesh(vertices, faces)


def test_exports_without_a_mesh_raise(tmp_path):
    a = ssv.Approximation.from_arrays([0], np.zeros((1, 3, 3)), [0.5])
    with pytest.raises(ValueError, match="no source mesh"):
        a.to_gltf(str(tmp_path / "x.glb"))
    with pytest.raises(OSError):
        a.save(str(tmp_path / "missing" / "x.ssv.json"))
    with pytest.raises(ValueError):
        ssv.Approximation.from_arrays([3], np.zeros((1, 3, 3)), [0.5])
    with pytest.raises(ValueError):
        ssv.Approximation.from_arrays([0], np.zeros((1, 3, 3)), [-1.0])


def test_help_and_docstrings():
    for name in ssv.__all__:
        obj = getattr(ssv, name)
        if callable(obj):
            assert obj.__doc__ and len(obj.__doc__) > 20, name
    assert "approximate" in ssv.__doc__
