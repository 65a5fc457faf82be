"""ssv.simulate: trajectories, metrics as `ssv simulate --json`, replay round trip, errors."""

import json

import numpy as np
import pytest

import ssv
from conftest import run_cli


def test_metrics_and_replay_match_the_cli(tmp_path, ssv_exe):
    r = run_cli(ssv_exe, "simulate", "one_body", "--seconds", "0.5", "--json", "--quiet",
                "--cache", "", "--replay", tmp_path / "cli.glb")
    assert r.returncode == 0, r.stderr
    cli = json.loads(r.stdout)
    res = ssv.simulate("one_body", 0.5, cache="")
    m = res.metrics
    assert set(m) == set(cli)
    for k in ("state_hash", "steps", "max_penetration", "kinetic_energy_end", "bodies", "ssvs"):
        assert m[k] == cli[k], k
    res.save_replay(str(tmp_path / "py.glb"))
    assert (tmp_path / "py.glb").read_bytes() == (tmp_path / "cli.glb").read_bytes()


def test_trajectory_shapes_and_quaternions():
    res = ssv.simulate("tori10", 0.25, cache="")
    T, B = len(res.times), len(res.body_names)
    assert B == 10 and T == 16  # samples at 0, 1/60, ..., 15/60 s
    tr = res.trajectories
    assert tr.shape == (T, B, 7) and tr.dtype == np.float64
    assert np.allclose(np.linalg.norm(tr[..., 3:], axis=-1), 1.0)
    assert (tr[..., 3] >= 0).all()
    assert res.times[0] == 0.0 and res.times[-1] == pytest.approx(0.25)


def test_progress_gets_step_fractions():
    seen = []
    ssv.simulate("one_body", 0.1, cache="", progress=lambda s, f: seen.append((s, f)))
    assert seen and seen[0][0] == "step" and seen[-1][1] == 1.0


def test_errors_raise_with_the_cli_message(ssv_exe):
    with pytest.raises(ValueError, match="unknown scene 'nope'"):
        ssv.simulate("nope", 1.0)
    with pytest.raises(ValueError):
        ssv.simulate("one_body", 1.0, collision="magic")
    with pytest.raises(ValueError, match="seconds"):
        ssv.simulate("one_body", -1.0)
    with pytest.raises(OSError):
        ssv.simulate("/nonexistent/scene.json", 1.0)
