"""The bindings and the project's Numba peer (bench/numba/peer.py) in one
process, on the same states: identical bits. Needs numba (CI installs it
and sets CLAY_REQUIRE_NUMBA=1, so that it runs rather than skips there)."""

import os
import sys

import numpy as np
import pytest

import clay
from conftest import ROOT, random_state

if os.environ.get("CLAY_REQUIRE_NUMBA") != "1":
    pytest.importorskip("numba")
sys.path.insert(0, str(ROOT / "bench" / "numba"))
import peer  # noqa: E402


@pytest.mark.parametrize("ndim", [2, 3])
@pytest.mark.parametrize("rule", range(4))
def test_the_numba_peer_and_the_bindings_agree(ndim, rule):
    rng = np.random.default_rng(100 + 10 * ndim + rule)
    shape = (33, 20) if ndim == 2 else (9, 12, 11)
    mass, obst = random_state(rng, shape, max_mass=260)
    p = peer.Params(rule, 100, 0.37, 11)
    for threads in (1, 2):
        lat = clay.Lattice(mass, obst)
        lat.step(rule=rule, threshold=100, alpha=0.37, seed=11, steps=7, start_step=3, threads=threads)
        theirs = mass.copy()
        peer.run_steps(theirs, obst.copy(), p, 3, 7, threads)
        assert np.array_equal(lat.mass, theirs), (rule, threads, "step")

        lat = clay.Lattice(mass, obst)
        mine = lat.stabilize(rule=rule, threshold=100, alpha=0.37, seed=11, max_steps=3000, threads=threads)
        theirs = mass.copy()
        assert peer.stabilize(theirs, obst.copy(), p, 0, 3000, threads) == mine
        assert np.array_equal(lat.mass, theirs), (rule, threads, "stabilize")


def test_the_scenarios_agree():
    for rule in range(4):
        mine = clay.scenario("press2d", rule=rule, size=24)
        theirs = peer.run_scenario("press2d", rule, 24)
        assert list(mine.steps_per_move) == theirs["per_move"]
        assert np.array_equal(mine.lattice.mass, theirs["mass"])
