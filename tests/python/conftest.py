"""Fixtures of the ssv Python tests: the repository, the built `ssv` CLI and small meshes.

ctest runs these with PYTHONPATH=<build>/python and SSV_EXE=<build>/cli/ssv (tests/CMakeLists.txt).
"""

import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
MESHES = ROOT / "data" / "meshes"


@pytest.fixture(scope="session")
def ssv_exe():
    exe = os.path.abspath(os.environ.get("SSV_EXE", str(ROOT / "build" / "cli" / "ssv")))
    assert os.path.exists(exe), f"the ssv CLI is not built: {exe}"
    return exe


@pytest.fixture(scope="session")
def meshes():
    assert (MESHES / "cube.off").exists(), "data/meshes missing: run examples/scripts/setup.sh"
    return MESHES


def run_cli(exe, *args, cwd=None):
    """Runs `ssv ARGS`, returns the CompletedProcess (text)."""
    return subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=cwd)
