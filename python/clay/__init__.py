"""The exact clay cellular automaton of Druon, Crosnier and Brigandat
("Efficient Cellular Automata for 2D / 3D Free-Form Modeling", WSCG 2003),
made exact to the last integer by the project's docs/SPEC.md, and a client
of ``clayd``.

- :class:`Lattice`: cells (``uint32`` masses, obstacles) and tools on NumPy
  arrays; ``step`` and ``stabilize`` give exactly the bits of ``clay step``
  and ``clay stabilize`` with the same flags, for any ``threads``.
- :func:`load_npz`, :func:`save_npz`: the state files of the CLI.
- :func:`scenario`, :func:`scenario_setup`: the paper's experiments.
- :func:`connect`: a client of ``clayd`` (sessions, keyed commands that
  survive retries and failovers, frames as NumPy arrays, exports).

Bad input raises ``ValueError`` or ``TypeError`` with the message the CLI
gives; a failed call to ``clayd`` raises :class:`RemoteError`.
"""

from ._clay import (
    ALPHA,
    M0,
    MAX_STEPS,
    RULES,
    SEED,
    THRESHOLD,
    Ack,
    Box,
    Client,
    Cylinder,
    Frame,
    HistoryEntry,
    Lattice,
    RemoteError,
    ScenarioResult,
    Session,
    SessionInfo,
    Sphere,
    Watch,
    __version__,
    connect,
    load_npz,
    save_npz,
    scenario,
    scenario_setup,
)

__all__ = [
    "ALPHA",
    "M0",
    "MAX_STEPS",
    "RULES",
    "SEED",
    "THRESHOLD",
    "Ack",
    "Box",
    "Client",
    "Cylinder",
    "Frame",
    "HistoryEntry",
    "Lattice",
    "RemoteError",
    "ScenarioResult",
    "Session",
    "SessionInfo",
    "Sphere",
    "Watch",
    "__version__",
    "connect",
    "load_npz",
    "save_npz",
    "scenario",
    "scenario_setup",
]
