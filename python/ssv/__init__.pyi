"""Type stubs of the ssv package (the extension module ssv._ssv and ssv.batch)."""

from os import PathLike
from typing import Any, Callable, Optional, Union

import numpy as np
import numpy.typing as npt

from ssv import batch as batch

APPROXIMATION_VERSION: int
__version__: str

_Path = Union[str, "PathLike[str]"]
_Progress = Optional[Callable[[str, float], Any]]

class Mesh:
    def __init__(self, vertices: npt.ArrayLike, faces: npt.ArrayLike) -> None: ...
    @property
    def vertices(self) -> npt.NDArray[np.float64]: ...  # (n, 3)
    @property
    def faces(self) -> npt.NDArray[np.int32]: ...  # (m, 3)
    @property
    def defects(self) -> dict[str, Union[int, bool]]: ...
    @property
    def path(self) -> str: ...

class Approximation:
    @staticmethod
    def from_arrays(kind: npt.ArrayLike, points: npt.ArrayLike, radius: npt.ArrayLike) -> "Approximation": ...
    def __len__(self) -> int: ...
    @property
    def kind(self) -> npt.NDArray[np.int32]: ...  # (K,) 0 point, 1 line, 2 rectangle
    @property
    def points(self) -> npt.NDArray[np.float64]: ...  # (K, 3, 3)
    @property
    def radius(self) -> npt.NDArray[np.float64]: ...  # (K,)
    @property
    def triangle_region(self) -> npt.NDArray[np.int32]: ...
    @property
    def stats(self) -> dict[str, Any]: ...
    @property
    def error(self) -> dict[str, float]: ...
    @property
    def source(self) -> str: ...
    def mass_properties(self, density: float = 1000.0) -> dict[str, Any]: ...
    def save(self, path: str) -> None: ...
    def to_gltf(self, path: str, density: float = 1000.0) -> None: ...
    def to_mjcf(self, path: str, density: float = 1000.0) -> list[str]: ...
    def to_bullet(self, path: str) -> None: ...

class SimResult:
    @property
    def trajectories(self) -> npt.NDArray[np.float64]: ...  # (T, B, 7)
    @property
    def times(self) -> npt.NDArray[np.float64]: ...  # (T,)
    @property
    def body_names(self) -> list[str]: ...
    @property
    def metrics(self) -> dict[str, Any]: ...
    def save_replay(self, path: str) -> None: ...

def load_mesh(path: str) -> Mesh: ...
def load(path: str) -> Approximation: ...
def approximate(
    mesh_or_path: Union[Mesh, str],
    method: str = "auto",
    max_ssvs: Optional[int] = None,
    level: Optional[str] = None,
    edits: Optional[str] = None,
    threads: Optional[int] = None,
    progress: _Progress = None,
    *,
    grid: Optional[int] = None,
    separation_angle: Optional[float] = None,
    clusters: Optional[int] = None,
    seed: Optional[int] = None,
    similarity: Optional[float] = None,
    samples: Optional[int] = None,
    iou: bool = False,
    iou_grid: Optional[int] = None,
    allow_open: bool = False,
    strict: bool = False,
) -> Approximation: ...
def distance(
    a: Approximation, b: Approximation, poses: npt.ArrayLike, threads: Optional[int] = None
) -> dict[str, npt.NDArray[Any]]: ...
def signed_distance(
    a: Approximation, points: npt.ArrayLike, threads: Optional[int] = None
) -> npt.NDArray[np.float64]: ...
def simulate(
    scene: str,
    seconds: float,
    collision: str = "ssv",
    threads: Optional[int] = None,
    *,
    hz: float = 240.0,
    cache: str = ".cache/ssv",
    progress: _Progress = None,
) -> SimResult: ...
