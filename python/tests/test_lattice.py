"""clay.Lattice against the `clay` CLI, bit for bit, and its refusals."""

import copy
import hashlib
import pickle
import subprocess
import threading
import time

import numpy as np
import pytest

import clay
from conftest import check_spec5, random_state

RULES = ["arata", "bingham", "sorted", "prorata"]


def cli(clay_bin, *args):
    out = subprocess.run([clay_bin, *map(str, args)], check=True, capture_output=True, text=True)
    return out.stdout


def arrays(path):
    with np.load(path) as z:
        return z["mass"], z["obstacle"] if "obstacle" in z else None


@pytest.mark.parametrize("ndim", [2, 3])
@pytest.mark.parametrize("rule", RULES)
def test_step_and_stabilize_are_the_clis_bits(tmp_path, clay_bin, ndim, rule):
    rng = np.random.default_rng(hash((ndim, rule)) % 2**32)
    shape = (24, 18) if ndim == 2 else (10, 9, 12)
    mass, obstacle = random_state(rng, shape)
    path = tmp_path / "in.npz"
    clay.save_npz(path, clay.Lattice(mass, obstacle))
    params = dict(rule=rule, threshold=100, alpha=0.3, seed=7)
    flags = ["--rule", rule, "--threshold", 100, "--alpha", 0.3, "--seed", 7]
    for threads in (1, 2, 3, 4):
        # step: 9 steps from an odd start.
        lat = clay.Lattice(mass, obstacle)
        lat.step(steps=9, start_step=5, threads=threads, **params)
        cli(clay_bin, "step", "--in", path, "--out", tmp_path / "s.npz", "--steps", 9, "--start-step", 5,
            "--threads", threads, *flags)
        want, _ = arrays(tmp_path / "s.npz")
        assert np.array_equal(lat.mass, want), (rule, threads)
        check_spec5(mass, lat)
        # stabilize: the same steps and bits, and the CLI's last line.
        lat = clay.Lattice(mass, obstacle)
        steps, stable = lat.stabilize(max_steps=5000, start_step=2, threads=threads, **params)
        line = cli(clay_bin, "stabilize", "--in", path, "--out", tmp_path / "t.npz", "--max-steps", 5000,
                   "--start-step", 2, "--threads", threads, *flags)
        assert f"steps={steps} stable={str(stable).lower()}" in line
        want, _ = arrays(tmp_path / "t.npz")
        assert np.array_equal(lat.mass, want), (rule, threads)
        check_spec5(mass, lat)


def test_rules_by_number_and_the_default_parameters(tmp_path):
    rng = np.random.default_rng(3)
    mass, obstacle = random_state(rng, (16, 16))
    by_name, by_number, default = (clay.Lattice(mass, obstacle) for _ in range(3))
    by_name.step(rule="prorata", threshold=100, alpha=0.5, seed=0, steps=4)
    by_number.step(rule=3, steps=4)
    default.step(steps=4)
    assert np.array_equal(by_name.mass, by_number.mass)
    assert np.array_equal(by_name.mass, default.mass)
    assert clay.RULES == RULES


@pytest.mark.parametrize("name", ["press2d", "cube-small-plate", "cube-two-plates"])
def test_scenarios_are_the_clis(tmp_path, clay_bin, name):
    size = 32 if name == "press2d" else 16
    r = clay.scenario(name, rule="bingham", size=size, threads=2)
    out = cli(clay_bin, "scenario", name, "--rule", "bingham", "--size", size, "--out", tmp_path)
    mass, obstacle = arrays(tmp_path / f"{name}-bingham.npz")
    md5 = lambda a: hashlib.md5(np.ascontiguousarray(a).tobytes()).hexdigest()
    assert md5(r.lattice.mass) == md5(mass)
    assert md5((r.lattice.obstacle != 0).astype(np.uint8)) == md5(obstacle)
    row = next(line.split() for line in out.splitlines() if line.startswith("bingham"))
    assert (int(row[1]), int(row[2]), int(row[3]), int(row[4])) == (
        r.unit_moves, r.total_steps, r.max_steps_per_move, r.capped_runs)
    assert sum(r.steps_per_move) == r.total_steps
    assert r.lattice.tools, "the plates are on the final lattice"


def test_scenario_setup_driven_by_hand_is_the_scenario():
    lat, moves = clay.scenario_setup("press2d", size=24)
    step = 0
    for tool, axis, positive in moves:
        lat.unit_move(tool, axis, positive)
        n, stable = lat.stabilize(rule="sorted", start_step=step)
        assert stable
        step += n
    r = clay.scenario("press2d", rule="sorted", size=24)
    assert step == r.total_steps
    assert lat == r.lattice


def test_tools_and_operations():
    lat = clay.Lattice.empty((20, 20))
    assert lat.deposit(clay.Box((4, 0), (12, 8)), 50) == 12 * 8 * 50
    cells = lat.place(0, clay.Box((2, 8), (16, 2)))
    assert cells == 32 and (lat.obstacle == 2).sum() == 32
    total = lat.total_mass
    lat.unit_move(0, "y", positive=False)
    assert lat.total_mass == total, "a push moves clay, never loses it"
    moves, refused = lat.stroke(0, [(2, 3)])
    assert (moves, refused) == (4, None)
    # A stroke stops where clay would leave the lattice, and says why.
    moves, refused = lat.stroke(0, [(2, -5)])
    assert moves < 8 and "pushed out of the lattice" in refused
    with pytest.raises(ValueError, match="tool refused: blocked"):
        lat.unit_move(0, 1, positive=False)
    assert lat.total_mass == total
    assert lat.carve(clay.Sphere((10, 1), 2)) > 0
    lat.remove(0)
    assert not lat.tools and not lat.obstacle.any()
    assert lat.stabilize()[1]
    with pytest.raises(ValueError, match="a cylinder needs a 3D lattice"):
        lat.place(1, clay.Cylinder("x", (5, 15), 1, 4))
    cube = clay.Lattice.empty((12, 12, 12))
    assert cube.place(1, clay.Cylinder("x", (5, 6, 6), 2, 4)) > 0
    assert isinstance(cube.tools[1][0], clay.Cylinder)


def test_a_refused_move_changes_nothing():
    lat = clay.Lattice.empty((10, 10))
    lat.deposit(clay.Box((0, 0), (1, 10)), 60)
    lat.place(0, clay.Box((1, 2), (2, 3)))
    before = (lat.mass.copy(), lat.obstacle.copy(), dict(lat.tools))
    with pytest.raises(ValueError, match="tool refused"):
        lat.unit_move(0, 0, positive=False)
    assert np.array_equal(lat.mass, before[0]) and np.array_equal(lat.obstacle, before[1])
    assert lat.tools == before[2]


def test_views_keep_their_memory():
    """The invariant of src/views.rs: a lattice's cells never move."""
    rng = np.random.default_rng(5)
    mass, obstacle = random_state(rng, (16, 12))
    obstacle[:4, :6] = 0
    lat = clay.Lattice(mass, obstacle)
    m, o = lat.mass, lat.obstacle
    pointers = (m.ctypes.data, o.ctypes.data)
    assert not m.flags.owndata and m.flags.writeable and not o.flags.writeable
    with pytest.raises(ValueError):
        o.flags.writeable = True
    lat.step(steps=3, threads=2)
    lat.stabilize(threads=1)
    lat.carve(clay.Box((0, 0), (6, 4)))
    lat.place(0, clay.Box((0, 0), (2, 2)))
    lat.unit_move(0, 0, positive=True)
    lat.deposit(clay.Box((3, 3), (2, 2)), 7)
    lat.carve(clay.Box((5, 5), (2, 2)))
    assert (lat.mass.ctypes.data, lat.obstacle.ctypes.data) == pointers
    assert np.array_equal(m, lat.mass) and np.array_equal(o, lat.obstacle)
    # A write through the view is the lattice's.
    free = np.argwhere(lat.obstacle == 0)[0]
    m[tuple(free)] += 1
    assert lat.mass[tuple(free)] == m[tuple(free)]
    del lat
    assert m.sum() >= 0, "the view keeps the lattice alive"


def test_writes_through_the_view_are_checked_at_the_next_step():
    lat = clay.Lattice(np.zeros((8, 8), np.uint32), np.eye(8, dtype=bool))
    lat.mass[0, 0] = 5
    with pytest.raises(ValueError, match=r"obstacle cell at \[0, 0, 0\] holds mass 5"):
        lat.step()
    lat.mass[0, 0] = 0
    lat.mass[0, 1] = 2**32 - 1
    lat.mass[0, 2] = 1
    with pytest.raises(ValueError, match="exceeds the u32 limit"):
        lat.stabilize()


def test_save_load_and_pickle_round_trip(tmp_path, clay_bin):
    lat, _ = clay.scenario_setup("cube-big-plate", size=16)
    clay.save_npz(tmp_path / "a.npz", lat)
    back = clay.load_npz(tmp_path / "a.npz")
    assert back == lat and back.tools.keys() == lat.tools.keys()
    assert pickle.loads(pickle.dumps(lat)) == lat
    assert copy.deepcopy(lat) == lat and copy.copy(lat) is not lat
    # The CLI reads what Python writes, and the other way round.
    cli(clay_bin, "stabilize", "--in", tmp_path / "a.npz", "--out", tmp_path / "b.npz", "--rule", "arata",
        "--threshold", 100)
    mine = lat.copy()
    mine.stabilize(rule="arata")
    assert np.array_equal(clay.load_npz(tmp_path / "b.npz").mass, mine.mass)
    with pytest.raises(FileNotFoundError):
        clay.load_npz(tmp_path / "missing.npz")
    with pytest.raises(ValueError, match="more than"):
        clay.load_npz(tmp_path / "a.npz", max_cells=100)


@pytest.mark.parametrize(
    "mass, error, match",
    [
        (np.zeros(8, np.uint32), ValueError, "2 or 3 dimensions"),
        (np.zeros((2, 2, 2, 2), np.uint32), ValueError, "2 or 3 dimensions"),
        (np.zeros((0, 4), np.uint32), ValueError, "must be at least 1"),
        (np.zeros((4, 4), np.float64), TypeError, "not dtype 'float64'"),
        (np.zeros((4, 4), np.complex64), TypeError, "not dtype 'complex64'"),
        (np.full((4, 4), -1, np.int64), ValueError, "holds -1"),
        (np.full((4, 4), 2**32, np.int64), ValueError, "holds 4294967296"),
        (np.full((4, 4), 2**30, np.uint32), ValueError, "exceeds the u32 limit"),
        ([["a", "b"]], TypeError, "dtype"),
    ],
)
def test_bad_arrays_are_refused(mass, error, match):
    with pytest.raises(error, match=match):
        clay.Lattice(mass)


def test_other_integer_dtypes_and_non_contiguous_arrays_are_read_as_numpy_indexes_them():
    rng = np.random.default_rng(9)
    base = rng.integers(0, 300, size=(20, 30), dtype=np.int64)
    strided = base[::2, ::3]
    assert not strided.flags.c_contiguous
    a = clay.Lattice(strided)
    b = clay.Lattice(np.ascontiguousarray(strided).astype(np.uint32))
    assert a == b and np.array_equal(a.mass, strided)
    fortran = clay.Lattice(np.asfortranarray(strided.astype(np.uint32)))
    assert fortran == b
    # bool and integer obstacles, nonzero is a wall.
    wall = np.zeros((10, 10), np.int32)
    wall[3, 4] = 7
    assert clay.Lattice(np.zeros((10, 10), np.uint16), wall).obstacle[3, 4] == 1


def test_bad_obstacles_and_parameters_are_refused():
    with pytest.raises(ValueError, match=r"obstacle cell at \[1, 0, 0\] holds mass 3"):
        clay.Lattice(np.array([[0, 3], [0, 0]], np.uint32), np.array([[0, 1], [0, 0]], bool))
    with pytest.raises(ValueError, match="differs from the mass array"):
        clay.Lattice(np.zeros((4, 4), np.uint32), np.zeros((4, 5), bool))
    with pytest.raises(TypeError, match="bool or uint8"):
        clay.Lattice(np.zeros((4, 4), np.uint32), np.zeros((4, 4), np.float32))
    lat = clay.Lattice(np.full((8, 8), 150, np.uint32))
    before = lat.mass.copy()
    for kwargs, error, match in [
        (dict(rule="clay"), ValueError, "unknown rule `clay`"),
        (dict(rule=4), ValueError, "unknown rule `4`"),
        (dict(rule=1.5), TypeError, "rule"),
        (dict(threshold=-1), ValueError, "invalid parameter `threshold`: -1 is not in 0..=4294967295"),
        (dict(threshold=2**40), ValueError, "threshold"),
        (dict(threshold=1.0), TypeError, "expected an integer"),
        (dict(alpha=0.0), ValueError, "alpha"),
        (dict(alpha=2.0), ValueError, "alpha"),
        (dict(seed=-3), ValueError, "seed"),
        (dict(threads=0), ValueError, "threads"),
        (dict(threads=100_000), ValueError, "threads"),
        (dict(steps=-1), ValueError, "steps"),
        (dict(start_step=2**64 - 1, steps=2), ValueError, "overflows"),
    ]:
        with pytest.raises(error, match=match):
            lat.step(**kwargs)
        assert np.array_equal(lat.mass, before), kwargs
    with pytest.raises(ValueError, match="overflows"):
        lat.stabilize(start_step=2**64 - 1, max_steps=5)
    with pytest.raises(ValueError, match="tool"):
        lat.place(254, clay.Box((0, 0), (1, 1)))
    with pytest.raises(TypeError, match="clay.Box"):
        lat.place(0, (0, 0, 1, 1))
    with pytest.raises(ValueError, match="2 or 3 coordinates"):
        clay.Box((1,), (1, 1))
    with pytest.raises(ValueError, match="unknown scenario"):
        clay.scenario("press4d")
    with pytest.raises(ValueError, match="below the scenario minimum"):
        clay.scenario("press2d", size=4)
    assert np.array_equal(lat.mass, before)


def test_huge_empty_lattices_are_refused_before_allocating():
    with pytest.raises(ValueError, match="more than max_cells"):
        clay.Lattice.empty((1 << 15, 1 << 15))
    with pytest.raises(ValueError, match="invalid lattice size"):
        clay.Lattice.empty((1 << 20, 1 << 20, 1 << 20), max_cells=2**64 - 1)
    assert clay.Lattice.empty((4, 1 << 15), max_cells=1 << 17).shape == (4, 1 << 15)


def test_stabilize_releases_the_gil():
    rng = np.random.default_rng(1)
    lat = clay.Lattice(rng.integers(0, 400, size=(384, 384), dtype=np.uint32))
    started, running = threading.Event(), [True]

    def run():
        started.set()
        lat.step(rule="bingham", steps=400)
        running[0] = False

    worker = threading.Thread(target=run)
    worker.start()
    started.wait()
    # Holding the GIL for the whole run would keep this thread asleep until
    # it ends.
    time.sleep(0.01)
    seen_running = running[0]
    # The views are the running lattice's: refused while it runs, never a race.
    if seen_running:
        with pytest.raises(RuntimeError, match="borrow"):
            lat.mass
    worker.join()
    assert seen_running, "the main thread ran while the steps did"
    assert lat.mass.sum() > 0
