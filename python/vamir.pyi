"""Smooth, watertight, volume-accurate multi-material interfaces from cell volume fractions
(Anderson et al., TVCG 2010). Type stub of the extension module; see the docstrings."""
from typing import Any, Callable, Mapping, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
PerAxis = Union[float, Sequence[float], None]

class InputError(ValueError):
    """Bad input data: a malformed or truncated file, fractions breaking a rule."""

class UsageError(ValueError):
    """A bad parameter value or unknown name."""

class Problem:
    def __init__(
        self,
        fractions: Union[ArrayLike, Mapping[str, ArrayLike]],
        *,
        spacing: PerAxis = None,
        origin: PerAxis = None,
        names: Optional[Sequence[str]] = None,
        nodes: Optional[Sequence[ArrayLike]] = None,
    ) -> None: ...
    @property
    def dimension(self) -> int: ...
    @property
    def shape(self) -> tuple[int, ...]: ...
    @property
    def material_names(self) -> list[str]: ...
    @property
    def fractions(self) -> npt.NDArray[np.float64]: ...
    @property
    def nodes(self) -> tuple[npt.NDArray[np.float64], ...]: ...
    def cell_volumes(self) -> npt.NDArray[np.float64]: ...
    def write(self, path: str) -> None: ...

def read(path: str, *, spacing: PerAxis = None, origin: PerAxis = None,
         max_memory: Optional[int] = None) -> Problem: ...
def generate(case: str, *, res: int = 0, materials: int = 0, seed: int = 1,
             max_memory: Optional[int] = None) -> Problem: ...
def cases() -> list[str]: ...
def case_description(case: str) -> str: ...

class Reconstruction:
    def __init__(
        self,
        points: ArrayLike,
        faces: ArrayLike,
        front: ArrayLike,
        back: ArrayLike,
        material_names: Sequence[str] = ...,
    ) -> None: ...
    @property
    def dimension(self) -> int: ...
    @property
    def points(self) -> npt.NDArray[np.float64]: ...
    @property
    def faces(self) -> npt.NDArray[np.uint32]: ...
    @property
    def front(self) -> npt.NDArray[np.int32]: ...
    @property
    def back(self) -> npt.NDArray[np.int32]: ...
    @property
    def material_names(self) -> list[str]: ...
    @property
    def face_data(self) -> dict[str, npt.NDArray[np.float64]]: ...
    @property
    def point_data(self) -> dict[str, npt.NDArray[np.float64]]: ...
    @property
    def report(self) -> Optional[dict[str, Any]]: ...
    @property
    def trace(self) -> list[tuple[int, float]]: ...
    def write(self, path: str, fields: Sequence[str] = ...) -> None: ...
    def to_meshio(self) -> Any: ...

def read_reconstruction(path: str, *, max_memory: Optional[int] = None) -> Reconstruction: ...
def score(problem: Problem, mesh: Reconstruction, *, per_cell: bool = False) -> dict[str, Any]: ...
def truth_distance(problem: Problem, mesh: Reconstruction, truth: Sequence[str], *,
                   samples_per_cell: float = 8.0,
                   max_memory: Optional[int] = None) -> dict[str, Any]: ...

class Seed:
    @property
    def subdivisions(self) -> int: ...
    @property
    def random_seed(self) -> int: ...
    @property
    def statistics(self) -> dict[str, int]: ...
    def mesh(self) -> Reconstruction: ...

def seed(
    problem: Problem,
    *,
    D: int = 5,
    seed: int = 1,
    max_sweeps: int = 64,
    noise_floor: float = 0.0,
    bridge_islands: bool = False,
    max_memory: Optional[int] = None,
) -> Seed: ...
def strategies() -> list[str]: ...
def reconstruct(
    problem: Problem,
    strategy: str = "explicit",
    *,
    D: int = 5,
    seed: int = 1,
    alpha: Optional[float] = None,
    beta: Optional[float] = None,
    tau: Optional[float] = None,
    max_sweeps: Optional[int] = None,
    tolerance: Optional[float] = None,
    noise_floor: float = 0.0,
    bridge_islands: bool = False,
    save_levelsets: str = "",
    progress: Optional[Callable[[int, float], Any]] = None,
    max_memory: Optional[int] = None,
) -> Reconstruction: ...
def compare(
    problem: Problem,
    strategies: Optional[Sequence[str]] = None,
    *,
    D: int = 5,
    seed: int = 1,
    alpha: Optional[float] = None,
    beta: Optional[float] = None,
    tau: Optional[float] = None,
    max_sweeps: Optional[int] = None,
    tolerance: Optional[float] = None,
    noise_floor: float = 0.0,
    bridge_islands: bool = False,
    max_memory: Optional[int] = None,
) -> list[dict[str, Any]]: ...

class AnnealingSchedule:
    def __init__(
        self,
        alpha: float,
        beta: float,
        error: float,
        *,
        stall_sweeps: int = 4,
        stall_improvement: float = 0.0,
        alpha_factor: float = 1.0,
        beta_factor: float = 1.0,
        max_anneals: int = 0,
    ) -> None: ...
    def next(self, error: float) -> bool: ...
    def restart_from(self, error: float) -> None: ...
    @property
    def alpha(self) -> float: ...
    @property
    def beta(self) -> float: ...
    @property
    def best(self) -> float: ...

class Evolution:
    def __init__(
        self,
        problem: Problem,
        seed: Seed,
        strategy: str = "explicit",
        *,
        alpha: Optional[float] = None,
        beta: Optional[float] = None,
        tau: Optional[float] = None,
        max_sweeps: Optional[int] = None,
        tolerance: Optional[float] = None,
        random_seed: Optional[int] = None,
    ) -> None: ...
    def step(self, n: int = 1) -> float: ...
    def error(self) -> float: ...
    def mesh(self) -> Reconstruction: ...
    @property
    def steps(self) -> int: ...
    @property
    def strategy(self) -> str: ...
    alpha: float
    beta: float
    tau: Optional[float]
    @property
    def schedule(self) -> dict[str, Any]: ...
