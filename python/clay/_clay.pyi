"""Type stubs of the extension module `clay._clay` (re-exported by `clay`)."""

from os import PathLike
from typing import Any, Iterator, Optional, Sequence, Union, final

import numpy as np
import numpy.typing as npt

__all__ = [
    "__version__",
    "THRESHOLD",
    "M0",
    "MAX_STEPS",
    "ALPHA",
    "SEED",
    "RULES",
    "Lattice",
    "Box",
    "Sphere",
    "Cylinder",
    "ScenarioResult",
    "load_npz",
    "save_npz",
    "scenario",
    "scenario_setup",
    "RemoteError",
    "Client",
    "Session",
    "SessionInfo",
    "Ack",
    "HistoryEntry",
    "Frame",
    "Watch",
    "connect",
]

__version__: str
THRESHOLD: int
M0: int
MAX_STEPS: int
ALPHA: float
SEED: int
RULES: list[str]

_Rule = Union[str, int]
"""A rule by name ("arata", "bingham", "sorted", "prorata") or number 0-3."""
_Point = Sequence[int]
"""2 or 3 integers, (x, y[, z]); z = 0 when two are given."""
_Axis = Union[int, str]
"""A lattice axis: 0, 1, 2 or "x", "y", "z"."""
_StrPath = Union[str, PathLike[str]]

@final
class Box:
    """An axis-aligned box from its low corner and its size."""
    def __new__(cls, min: _Point, size: _Point) -> Box: ...

@final
class Sphere:
    """A ball of `radius` around `center`."""
    def __new__(cls, center: _Point, radius: int) -> Sphere: ...

@final
class Cylinder:
    """A cylinder along `axis` of `radius`, from `center` over `length` cells (3D)."""
    def __new__(cls, axis: _Axis, center: _Point, radius: int, length: int) -> Cylinder: ...

_Shape = Union[Box, Sphere, Cylinder]

@final
class Lattice:
    """A lattice of clay: uint32 masses, obstacles and tools, in NumPy's axis
    order (ny, nx) or (nz, ny, nx).

    `mass` is a writable view of the lattice's own cells (no copy), checked
    at the next step; `obstacle` a read-only view of each cell's owner (0
    free, 1 wall, 2 + k tool k). `step` and `stabilize` release the GIL:
    another thread must not write `mass` while they run.
    """

    def __new__(cls, mass: npt.ArrayLike, obstacle: Optional[npt.ArrayLike] = None) -> Lattice: ...
    @staticmethod
    def empty(shape: Sequence[int], max_cells: int = 268435456) -> Lattice: ...
    @staticmethod
    def from_npz_bytes(data: bytes, max_cells: int = 268435456) -> Lattice: ...
    @property
    def mass(self) -> npt.NDArray[np.uint32]: ...
    @property
    def obstacle(self) -> npt.NDArray[np.uint8]: ...
    @property
    def shape(self) -> tuple[int, ...]: ...
    @property
    def ndim(self) -> int: ...
    @property
    def total_mass(self) -> int: ...
    @property
    def tools(self) -> dict[int, tuple[_Shape, tuple[int, int, int]]]:
        """{tool id: (shape, anchor position (x, y, z))}."""
    def step(
        self,
        rule: _Rule = "prorata",
        threshold: int = 100,
        alpha: float = 0.5,
        seed: int = 0,
        steps: int = 1,
        start_step: int = 0,
        threads: int = 1,
    ) -> None:
        """Steps start_step .. start_step + steps - 1, as `clay step`."""
    def stabilize(
        self,
        rule: _Rule = "prorata",
        threshold: int = 100,
        alpha: float = 0.5,
        seed: int = 0,
        max_steps: int = 100000,
        start_step: int = 0,
        threads: int = 1,
    ) -> tuple[int, bool]:
        """Until stable (two quiet steps) or max_steps: (steps, stable), as `clay stabilize`."""
    def place(self, tool: int, shape: _Shape) -> int:
        """Places tool `tool` (0-253); returns the cells it covers."""
    def unit_move(self, tool: int, axis: _Axis, positive: bool = True) -> None:
        """One cell along `axis`, pushing clay (SPEC §4); a refusal raises ValueError and changes nothing."""
    def stroke(self, tool: int, path: Sequence[_Point]) -> tuple[int, Optional[str]]:
        """Through the points in turn: (unit moves done, why it stopped early or None)."""
    def remove(self, tool: int) -> None: ...
    def deposit(self, shape: _Shape, amount: int) -> int:
        """Adds `amount` to every free cell of `shape`: the mass added."""
    def carve(self, shape: _Shape) -> int:
        """Empties the free cells of `shape`: the mass removed."""
    def copy(self) -> Lattice: ...
    def __copy__(self) -> Lattice: ...
    def __deepcopy__(self, memo: Any, /) -> Lattice: ...
    def to_npz_bytes(self) -> bytes: ...
    def __eq__(self, other: object, /) -> bool: ...

def load_npz(path: _StrPath, max_cells: int = 268435456) -> Lattice:
    """A state file of the CLI (mass, obstacle, tools)."""

def save_npz(path: _StrPath, lattice: Lattice) -> None:
    """Writes a state file the CLI reads."""

@final
class ScenarioResult:
    name: str
    rule: str
    size: int
    threshold: int
    unit_moves: int
    steps_per_move: list[int]
    total_steps: int
    max_steps_per_move: int
    capped_runs: int
    refused: Optional[str]
    wall_seconds: float
    mean: float
    cv: float
    cv_inner: float
    at_threshold: float
    lattice: Lattice

def scenario(
    name: str,
    rule: _Rule = "prorata",
    size: Optional[int] = None,
    threshold: int = 100,
    m0: int = 50,
    alpha: float = 0.5,
    seed: int = 0,
    max_steps: int = 100000,
    threads: int = 1,
) -> ScenarioResult:
    """One of the paper's experiments (press2d, cube-small-plate, cube-big-plate,
    cube-two-plates) for one rule, as `clay scenario NAME --rule RULE`."""

def scenario_setup(
    name: str, size: Optional[int] = None, m0: int = 50
) -> tuple[Lattice, list[tuple[int, int, bool]]]:
    """The scenario's initial lattice and its unit moves (tool, axis, positive)."""

class RemoteError(Exception):
    """A call to clayd failed; `code` is the gRPC status code's name, or None."""
    code: Optional[str]
    status_message: str

@final
class SessionInfo:
    session_id: str
    sides: list[int]
    rule: str
    threshold: int
    threads: int
    step: int
    stable: bool
    state: str
    total_mass: int
    tools: list[tuple[int, tuple[int, int, int]]]
    viewers: int
    history_len: int
    undo_len: int
    redo_len: int
    run_steps: int
    run_cap: int
    failure: str
    role: str
    holder: str
    creator: str
    resident: bool
    last_used_unix_ms: int

@final
class Ack:
    command_id: int
    step: int
    refused: bool
    reason: str
    unit_moves: int
    mass_delta: int
    settle_steps: int
    stable: bool
    duplicate: bool

@final
class HistoryEntry:
    seq: int
    step: int
    undone: bool
    command_id: int
    idempotency_key: str
    kind: str
    command: dict[str, object]

@final
class Frame:
    step: int
    total_mass: int
    stable: bool
    state: str
    at_rest: bool
    keyframe: bool
    skipped: int
    tools: list[tuple[int, tuple[int, int, int]]]
    mass: npt.NDArray[np.uint32]
    obstacle: npt.NDArray[np.uint8]

@final
class Watch(Iterator[Frame]):
    def __iter__(self) -> Watch: ...
    def __next__(self) -> Frame: ...

@final
class Session:
    @property
    def id(self) -> str: ...
    @property
    def token(self) -> str: ...
    owner_token: Optional[str]
    viewer_token: Optional[str]
    def info(self) -> SessionInfo: ...
    def wait_for_rest(self) -> None: ...
    def press(self, moves: int = 8, settle: int = 100000, key: Optional[str] = None) -> list[Ack]:
        """Tool 0 down, `moves` unit moves, each settled, keyed KEY-k: as `clay remote press`."""
    def stroke(self, path: Sequence[_Point], tool: int = 0, settle: int = 100000, key: Optional[str] = None) -> Ack: ...
    def unit_move(
        self, tool: int, axis: _Axis, positive: bool = True, settle: int = 100000, key: Optional[str] = None
    ) -> Ack: ...
    def place(self, tool: int, shape: _Shape, settle: int = 100000, key: Optional[str] = None) -> Ack: ...
    def remove(self, tool: int, settle: int = 100000, key: Optional[str] = None) -> Ack: ...
    def deposit(self, shape: _Shape, amount: int, settle: int = 100000, key: Optional[str] = None) -> Ack: ...
    def carve(self, shape: _Shape, settle: int = 100000, key: Optional[str] = None) -> Ack: ...
    def undo(self, count: int = 1) -> SessionInfo: ...
    def redo(self, count: int = 1) -> SessionInfo: ...
    def history(self, start: int = 1, limit: int = 1000, key: Optional[str] = None) -> list[HistoryEntry]: ...
    def fork(self, before: int = 0, threads: int = 0) -> Session: ...
    def delete(self) -> None: ...
    def export(
        self, path: Optional[_StrPath] = None, format: str = "npz", level: int = 0
    ) -> Union[Lattice, bytes, _StrPath]:
        """npz without path: a Lattice; with path: the path written; other formats: bytes."""
    def watch(
        self,
        frames: Optional[int] = None,
        fps: float = 10.0,
        until_rest: bool = False,
        axis: Optional[_Axis] = None,
        index: Optional[int] = None,
        full_volume: bool = False,
        downsample: int = 0,
    ) -> Watch: ...

@final
class Client:
    def create(
        self,
        scenario: Optional[str] = None,
        size: int = 0,
        rule: _Rule = "bingham",
        threshold: int = 100,
        alpha: Optional[float] = None,
        seed: int = 0,
        threads: int = 1,
        lattice: Optional[Lattice] = None,
        npz: Union[_StrPath, bytes, None] = None,
        empty: Optional[Sequence[int]] = None,
    ) -> Session: ...
    def session(self, id: str, token: str) -> Session: ...
    def get(self, id: str, token: str) -> SessionInfo: ...
    def list(self, tokens: Optional[Sequence[str]] = None) -> list[SessionInfo]: ...

def connect(
    addr: str = "http://127.0.0.1:50051",
    token: Optional[str] = None,
    retry_for: float = 30.0,
    ca_cert: Optional[_StrPath] = None,
    client_cert: Optional[_StrPath] = None,
    client_key: Optional[_StrPath] = None,
) -> Client:
    """A client of clayd at `addr` (replicas comma-separated)."""
