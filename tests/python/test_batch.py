"""ssv.batch.approximate_folder on a Dask LocalCluster of 2 workers and locally: the outputs of
`ssv approximate DIR`, atomic and resumable."""

import os
import shutil

import pytest

import ssv.batch
from conftest import run_cli

ASSETS = ["cube.off", "flat.off", "icosahedron.off", "octahedron.off"]


@pytest.fixture()
def folder(tmp_path, meshes):
    src = tmp_path / "assets"
    src.mkdir()
    for n in ASSETS:
        if n == "flat.off":  # every triangle degenerate: fails with a one-line error
            (src / n).write_text("OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n")
        else:
            shutil.copy(meshes / n, src / n)
    (src / "notes.txt").write_text("not a mesh\n")
    return src


def outputs(folder):
    return {p.name: p.read_bytes() for p in sorted(folder.glob("*.ssv.json"))}


def test_dask_batch_is_byte_identical_to_the_cli_and_resumable(tmp_path, ssv_exe, folder):
    distributed = pytest.importorskip("distributed")
    cli = tmp_path / "cli"
    r = run_cli(ssv_exe, "approximate", "assets", "-o", cli, "--max-ssvs", "3", "-q", cwd=tmp_path)
    assert r.returncode == 1  # flat.off fails, the others are written
    os.chdir(tmp_path)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        res = ssv.batch.approximate_folder("assets", "dask", client=client, max_ssvs=3)
        assert [os.path.basename(x["mesh"]) for x in res] == sorted(ASSETS)
        status = {os.path.basename(x["mesh"]): x["status"] for x in res}
        assert status == {"cube.off": "written", "icosahedron.off": "written",
                          "octahedron.off": "written", "flat.off": "failed"}
        failed = [x for x in res if x["status"] == "failed"][0]
        assert "flat.off" in failed["error"]
        assert outputs(tmp_path / "dask") == outputs(cli) and len(outputs(cli)) == 3
        again = ssv.batch.approximate_folder("assets", "dask", client=client, max_ssvs=3)
        assert [x["status"] for x in again if x["status"] != "failed"] == ["skipped"] * 3
        # Changed options: every output is rewritten.
        changed = ssv.batch.approximate_folder("assets", "dask", client=client, max_ssvs=2)
        assert [x["status"] for x in changed if x["status"] != "failed"] == ["written"] * 3
    assert not [p for p in (tmp_path / "dask").iterdir() if ".tmp" in p.name]


def test_local_batch_skips_unchanged_and_redoes_changed_sources(tmp_path, ssv_exe, folder):
    cli = tmp_path / "cli"
    run_cli(ssv_exe, "approximate", str(folder), "-o", cli, "-q")
    dst = tmp_path / "local"
    res = ssv.batch.approximate_folder(str(folder), str(dst), jobs=2)
    assert outputs(dst) == outputs(cli)
    shutil.copy(folder / "cube.off", folder / "octahedron.off")  # new content, same name
    res = ssv.batch.approximate_folder(str(folder), str(dst), jobs=2)
    status = {os.path.basename(x["mesh"]): x["status"] for x in res}
    assert status["octahedron.off"] == "written" and status["cube.off"] == "skipped"


def test_batch_errors(tmp_path):
    with pytest.raises(OSError):
        ssv.batch.approximate_folder(str(tmp_path / "missing"), str(tmp_path / "out"))
    (tmp_path / "empty").mkdir()
    with pytest.raises(ValueError, match="no mesh files"):
        ssv.batch.approximate_folder(str(tmp_path / "empty"), str(tmp_path / "out"))
