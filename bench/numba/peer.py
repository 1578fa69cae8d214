"""An idiomatic Numba peer of the clay automaton (SPEC.md, shared/).

Dense Margolus kernels for the four rules in 2D and 3D, written the way a
competent Numba programmer would: one ``@njit`` function per dimension that
walks every block of the step's parity, gathers its (at most 8) members into a
small scratch array, redistributes, and writes them back.  The same Python
source is compiled twice: ``*_serial`` (plain ``@njit``, one thread) and
``*_par`` (``@njit(parallel=True)``, ``prange`` over the block lines of the
vertical axis: each thread owns whole horizontal block layers of one parity,
one parallel loop per Margolus step).  No activity tracking: every step visits
every block.

Also: run to stability (SPEC §3), a box tool's unit move (SPEC §4), the
scenarios press2d / cube-small-plate / cube-big-plate / cube-two-plates
(SPEC §6), and their density statistics, so that it can run what
``clay scenario`` runs.

All arithmetic on masses is ``uint64`` (Numba would silently turn a mix of
``uint64`` and ``int64`` into ``float64``), so results are bit-identical to the
Rust implementation; ``check.py`` checks it.

Command line (timings exclude JIT compilation, which is done first):

    python peer.py step --in S.npz --out S2.npz --rule R --threshold T \
        [--alpha A] [--seed N] [--steps K] [--start-step J] [--threads P]
    python peer.py stabilize --in S.npz --out S2.npz --rule R --threshold T \
        [--max-steps M] [--start-step J] [--threads P]
    python peer.py scenario press2d --rule all [--size N] [--threads P] [--out DIR]
"""

import argparse
import math
import os
import sys
import time
import types

import numpy as np
from numba import njit, prange

U = np.uint64
U0 = np.uint64(0)
U1 = np.uint64(1)
SM_ADD = np.uint64(0x9E3779B97F4A7C15)
SM_M1 = np.uint64(0xBF58476D1CE4E5B9)
SM_M2 = np.uint64(0x94D049BB133111EB)
S30 = np.uint64(30)
S27 = np.uint64(27)
S31 = np.uint64(31)
S16 = np.uint64(16)
S3 = np.uint64(3)
M7 = np.uint64(7)

RULES = {"arata": 0, "bingham": 1, "sorted": 2, "prorata": 3}
RULE_NAMES = {v: k for k, v in RULES.items()}

FREE, WALL, TOOL_BASE = 0, 1, 2


def parse_rule(s):
    s = s.strip().lower()
    if s in RULES:
        return RULES[s]
    if s in ("0", "1", "2", "3"):
        return int(s)
    raise ValueError(f"unknown rule `{s}` (known: arata, bingham, sorted, prorata)")


def alpha_q16(alpha):
    q = math.floor(alpha * 65536.0 + 0.5)
    if not (1 <= q <= 65535):
        raise ValueError(f"alpha {alpha} maps to Q16 {q}, outside 1..=65535")
    return q


# ---------------------------------------------------------------- the block


@njit(inline="always")
def splitmix64(z):
    z = z + SM_ADD
    z = (z ^ (z >> S30)) * SM_M1
    z = (z ^ (z >> S27)) * SM_M2
    return z ^ (z >> S31)


@njit(inline="always")
def block_hash(seed, s, key):
    return splitmix64(seed ^ splitmix64(s ^ splitmix64(key)))


@njit(inline="always")
def redistribute(m, acc, cnt, rule, t, a, seed, s, key):
    """SPEC §2 on the members m[0:cnt] (uint64, increasing local index).
    `acc` is scratch. Returns True if a member's mass changed."""
    n = U0
    for k in range(cnt):
        if m[k] <= t:
            n += U1
    if n == U0 or n == U(cnt):
        return False
    # acceptor flags before anything changes (rank, sort, which cells gain)
    for k in range(cnt):
        acc[k] = 1 if m[k] <= t else 0
    if rule <= 1:  # arata, bingham
        given = U0
        for k in range(cnt):
            if acc[k] == 0:
                if rule == 0:
                    d = (m[k] * a) >> S16
                else:
                    d = m[k] - t
                m[k] -= d
                given += d
        if given == U0:
            return False
        share = given // n
        rem = given % n
        for k in range(cnt):
            if acc[k] != 0:
                m[k] += share
        if rem != U0:
            h = block_hash(seed, s, key)
            m[chosen_acc(acc, cnt, h % n)] += rem
        return True
    excess = U0
    absorb = U0
    for k in range(cnt):
        if acc[k] != 0:
            absorb += t - m[k]
        else:
            excess += m[k] - t
            m[k] = t
    if rule == 2:  # sorted
        if excess <= absorb:
            # acceptors by increasing mass, ties by local index: repeatedly
            # take the unvisited acceptor of smallest (m, k) (cnt <= 8)
            while excess > U0:
                bk = -1
                for k in range(cnt):
                    if acc[k] == 1 and (bk < 0 or m[k] < m[bk]):
                        bk = k
                if bk < 0:
                    break
                acc[bk] = 2
                g = t - m[bk]
                if g > excess:
                    g = excess
                m[bk] += g
                excess -= g
        else:
            over = excess - absorb
            share = over // n
            rem = over % n
            for k in range(cnt):
                if acc[k] != 0:
                    m[k] = t + share
            if rem != U0:
                h = block_hash(seed, s, key)
                m[chosen_acc(acc, cnt, h % n)] += rem
        return True
    # prorata
    placed = U0
    if absorb > U0:
        for k in range(cnt):
            if acc[k] != 0:
                g = (excess * (t - m[k])) // absorb
                m[k] += g
                placed += g
    else:
        g = excess // n
        for k in range(cnt):
            if acc[k] != 0:
                m[k] += g
        placed = g * n
    rem = excess - placed
    if rem != U0:
        h = block_hash(seed, s, key)
        m[chosen_acc(acc, cnt, h % n)] += rem
    return True


@njit(inline="always")
def chosen_acc(acc, cnt, rank):
    r = U0
    for k in range(cnt):
        if acc[k] != 0:
            if r == rank:
                return k
            r += U1
    return -1


# ---------------------------------------------------------------- one step


def _step2d(mass, obst, rule, t, a, seed, s):
    """One Margolus step of a 2D lattice (mass uint32 (ny, nx), obst uint8).
    Returns the number of blocks that moved."""
    ny, nx = mass.shape
    o = s & 1
    nby = (ny + o + 1) // 2
    nbx = (nx + o + 1) // 2
    moved = 0
    for by in prange(nby):
        m = np.empty(8, np.uint64)
        acc = np.empty(8, np.uint8)
        px = np.empty(8, np.int64)
        py = np.empty(8, np.int64)
        y0 = 2 * by - o
        full_y = y0 >= 0 and y0 + 1 < ny
        for bx in range(nbx):
            x0 = 2 * bx - o
            if full_y and x0 >= 0 and x0 + 1 < nx and (obst[y0, x0] | obst[y0, x0 + 1] | obst[y0 + 1, x0]
                                                       | obst[y0 + 1, x0 + 1]) == 0:
                # a whole block without walls: four members, a constant count
                c0 = U(mass[y0, x0])
                c1 = U(mass[y0, x0 + 1])
                c2 = U(mass[y0 + 1, x0])
                c3 = U(mass[y0 + 1, x0 + 1])
                if c0 <= t and c1 <= t and c2 <= t and c3 <= t:
                    continue  # no donor
                m[0] = c0
                m[1] = c1
                m[2] = c2
                m[3] = c3
                if redistribute(m, acc, 4, rule, t, a, seed, U(s), U(y0 * nx + x0)):
                    mass[y0, x0] = m[0]
                    mass[y0, x0 + 1] = m[1]
                    mass[y0 + 1, x0] = m[2]
                    mass[y0 + 1, x0 + 1] = m[3]
                    moved += 1
                continue
            cnt = 0
            for dy in range(2):
                y = y0 + dy
                if y < 0 or y >= ny:
                    continue
                for dx in range(2):
                    x = x0 + dx
                    if x >= 0 and x < nx and obst[y, x] == 0:
                        m[cnt] = mass[y, x]
                        px[cnt] = x
                        py[cnt] = y
                        cnt += 1
            if cnt < 2:
                continue
            key = U(max(y0, 0) * nx + max(x0, 0))
            if redistribute(m, acc, cnt, rule, t, a, seed, U(s), key):
                for k in range(cnt):
                    mass[py[k], px[k]] = m[k]
                moved += 1
    return moved


def _step3d(mass, obst, rule, t, a, seed, s):
    """One Margolus step of a 3D lattice (mass uint32 (nz, ny, nx))."""
    nz, ny, nx = mass.shape
    o = s & 1
    nbz = (nz + o + 1) // 2
    nby = (ny + o + 1) // 2
    nbx = (nx + o + 1) // 2
    moved = 0
    for bz in prange(nbz):
        m = np.empty(8, np.uint64)
        acc = np.empty(8, np.uint8)
        px = np.empty(8, np.int64)
        py = np.empty(8, np.int64)
        pz = np.empty(8, np.int64)
        z0 = 2 * bz - o
        for by in range(nby):
            y0 = 2 * by - o
            full_zy = z0 >= 0 and z0 + 1 < nz and y0 >= 0 and y0 + 1 < ny
            for bx in range(nbx):
                x0 = 2 * bx - o
                if full_zy and x0 >= 0 and x0 + 1 < nx:
                    w = 0
                    for dz in range(2):
                        for dy in range(2):
                            w |= obst[z0 + dz, y0 + dy, x0] | obst[z0 + dz, y0 + dy, x0 + 1]
                    if w == 0:
                        # a whole block without walls: eight members
                        donor = False
                        for dz in range(2):
                            for dy in range(2):
                                for dx in range(2):
                                    v = U(mass[z0 + dz, y0 + dy, x0 + dx])
                                    m[4 * dz + 2 * dy + dx] = v
                                    donor |= v > t
                        if not donor:
                            continue
                        if redistribute(m, acc, 8, rule, t, a, seed, U(s), U((z0 * ny + y0) * nx + x0)):
                            for dz in range(2):
                                for dy in range(2):
                                    for dx in range(2):
                                        mass[z0 + dz, y0 + dy, x0 + dx] = m[4 * dz + 2 * dy + dx]
                            moved += 1
                        continue
                cnt = 0
                for dz in range(2):
                    z = z0 + dz
                    if z < 0 or z >= nz:
                        continue
                    for dy in range(2):
                        y = y0 + dy
                        if y < 0 or y >= ny:
                            continue
                        for dx in range(2):
                            x = x0 + dx
                            if x >= 0 and x < nx and obst[z, y, x] == 0:
                                m[cnt] = mass[z, y, x]
                                px[cnt] = x
                                py[cnt] = y
                                pz[cnt] = z
                                cnt += 1
                if cnt < 2:
                    continue
                key = U((max(z0, 0) * ny + max(y0, 0)) * nx + max(x0, 0))
                if redistribute(m, acc, cnt, rule, t, a, seed, U(s), key):
                    for k in range(cnt):
                        mass[pz[k], py[k], px[k]] = m[k]
                    moved += 1
    return moved


def _named(f, name):
    """A copy of `f` under its own name: Numba's on-disk cache is keyed by
    the function's name, so the serial and the parallel compilation of one
    source must not share it."""
    g = types.FunctionType(f.__code__, f.__globals__, name, f.__defaults__, f.__closure__)
    g.__qualname__ = name
    g.__doc__ = f.__doc__
    return g


step2d_serial = njit(cache=True)(_named(_step2d, "step2d_serial"))
step2d_par = njit(parallel=True, cache=True)(_named(_step2d, "step2d_par"))
step3d_serial = njit(cache=True)(_named(_step3d, "step3d_serial"))
step3d_par = njit(parallel=True, cache=True)(_named(_step3d, "step3d_par"))

# Run K steps / run to stability (SPEC §3) inside compiled code, one
# function per kernel (written out: Numba caches no closures).


@njit(cache=True)
def run_steps2d_serial(mass, obst, rule, t, a, seed, start, k):
    for n in range(k):
        step2d_serial(mass, obst, rule, t, a, seed, start + n)


@njit(cache=True)
def stabilize2d_serial(mass, obst, rule, t, a, seed, start, cap):
    quiet = 0
    for n in range(cap):
        if step2d_serial(mass, obst, rule, t, a, seed, start + n) > 0:
            quiet = 0
        else:
            quiet += 1
            if quiet >= 2:
                return n + 1, True
    return cap, False


@njit(cache=True)
def run_steps2d_par(mass, obst, rule, t, a, seed, start, k):
    for n in range(k):
        step2d_par(mass, obst, rule, t, a, seed, start + n)


@njit(cache=True)
def stabilize2d_par(mass, obst, rule, t, a, seed, start, cap):
    quiet = 0
    for n in range(cap):
        if step2d_par(mass, obst, rule, t, a, seed, start + n) > 0:
            quiet = 0
        else:
            quiet += 1
            if quiet >= 2:
                return n + 1, True
    return cap, False


@njit(cache=True)
def run_steps3d_serial(mass, obst, rule, t, a, seed, start, k):
    for n in range(k):
        step3d_serial(mass, obst, rule, t, a, seed, start + n)


@njit(cache=True)
def stabilize3d_serial(mass, obst, rule, t, a, seed, start, cap):
    quiet = 0
    for n in range(cap):
        if step3d_serial(mass, obst, rule, t, a, seed, start + n) > 0:
            quiet = 0
        else:
            quiet += 1
            if quiet >= 2:
                return n + 1, True
    return cap, False


@njit(cache=True)
def run_steps3d_par(mass, obst, rule, t, a, seed, start, k):
    for n in range(k):
        step3d_par(mass, obst, rule, t, a, seed, start + n)


@njit(cache=True)
def stabilize3d_par(mass, obst, rule, t, a, seed, start, cap):
    quiet = 0
    for n in range(cap):
        if step3d_par(mass, obst, rule, t, a, seed, start + n) > 0:
            quiet = 0
        else:
            quiet += 1
            if quiet >= 2:
                return n + 1, True
    return cap, False


KERNELS = {
    (2, False): (step2d_serial, run_steps2d_serial, stabilize2d_serial),
    (2, True): (step2d_par, run_steps2d_par, stabilize2d_par),
    (3, False): (step3d_serial, run_steps3d_serial, stabilize3d_serial),
    (3, True): (step3d_par, run_steps3d_par, stabilize3d_par),
}


def kernels(ndim, threads):
    return KERNELS[(ndim, threads > 1)]


class Params:
    def __init__(self, rule, threshold, alpha=0.5, seed=0):
        self.rule = int(rule)
        self.t = np.uint64(threshold)
        self.a = np.uint64(alpha_q16(alpha))
        self.seed = np.uint64(seed)

    def args(self):
        return (self.rule, self.t, self.a, self.seed)


def run_steps(mass, obst, p, start, k, threads=1):
    kernels(mass.ndim, threads)[1](mass, obst, *p.args(), start, k)


def stabilize(mass, obst, p, start, cap, threads=1):
    n, stable = kernels(mass.ndim, threads)[2](mass, obst, *p.args(), start, cap)
    return int(n), bool(stable)


# ---------------------------------------------------------------- tools

# Box tools on a lattice seen as 3D (a 2D lattice is (1, ny, nx)): `owner` is
# FREE / WALL / TOOL_BASE + id, `lo` and `hi` the box's unclipped inclusive
# bounds in (x, y, z).


@njit(cache=True)
def box_unit_move(mass, owner, tool, lo, hi, axis, sign):
    """SPEC §4's unit move of the box tool `tool` by `sign` along `axis`.
    Returns 0 when done (lo, hi updated), or a refusal code: 1 the new
    position is out of the lattice, 2 it covers a wall or another tool,
    3 clay has nowhere to go."""
    nz, ny, nx = mass.shape
    dims = (nx, ny, nz)
    nlo = lo.copy()
    nhi = hi.copy()
    nlo[axis] += sign
    nhi[axis] += sign
    clo = np.empty(3, np.int64)
    chi = np.empty(3, np.int64)
    for a in range(3):
        clo[a] = max(nlo[a], 0)
        chi[a] = min(nhi[a], dims[a] - 1)
        if clo[a] > chi[a]:
            return 1
    me = TOOL_BASE + tool
    d = np.zeros(3, np.int64)
    d[axis] = sign
    # validate
    for z in range(clo[2], chi[2] + 1):
        for y in range(clo[1], chi[1] + 1):
            for x in range(clo[0], chi[0] + 1):
                ow = owner[z, y, x]
                if ow != FREE and ow != me:
                    return 2
                if ow == FREE and mass[z, y, x] > 0:
                    # first cell c + k d not in the new box
                    c = (x, y, z)
                    k = 1
                    while True:
                        tx = c[0] + k * d[0]
                        ty = c[1] + k * d[1]
                        tz = c[2] + k * d[2]
                        if not (nlo[0] <= tx <= nhi[0] and nlo[1] <= ty <= nhi[1] and nlo[2] <= tz <= nhi[2]):
                            break
                        if not (0 <= tx < nx and 0 <= ty < ny and 0 <= tz < nz):
                            break
                        k += 1
                    if not (0 <= tx < nx and 0 <= ty < ny and 0 <= tz < nz):
                        return 3
                    ot = owner[tz, ty, tx]
                    if ot != FREE and ot != me:
                        return 3
    # apply: push, then vacate S \ S', then cover S'
    for z in range(clo[2], chi[2] + 1):
        for y in range(clo[1], chi[1] + 1):
            for x in range(clo[0], chi[0] + 1):
                if owner[z, y, x] == FREE and mass[z, y, x] > 0:
                    c = (x, y, z)
                    k = 1
                    while True:
                        tx = c[0] + k * d[0]
                        ty = c[1] + k * d[1]
                        tz = c[2] + k * d[2]
                        if not (nlo[0] <= tx <= nhi[0] and nlo[1] <= ty <= nhi[1] and nlo[2] <= tz <= nhi[2]):
                            break
                        k += 1
                    mass[tz, ty, tx] += mass[z, y, x]
                    mass[z, y, x] = 0
    for z in range(nz):
        for y in range(ny):
            for x in range(nx):
                if owner[z, y, x] == me:
                    owner[z, y, x] = FREE
    for z in range(clo[2], chi[2] + 1):
        for y in range(clo[1], chi[1] + 1):
            for x in range(clo[0], chi[0] + 1):
                owner[z, y, x] = me
    for a in range(3):
        lo[a] = nlo[a]
        hi[a] = nhi[a]
    return 0


def place_box(mass, owner, tool, lo, hi):
    nz, ny, nx = mass.shape
    sl = tuple(slice(max(lo[a], 0), min(hi[a], n - 1) + 1) for a, n in ((2, nz), (1, ny), (0, nx)))
    if any(s.start >= s.stop for s in sl):
        raise ValueError("tool has no cell in the lattice")
    if (owner[sl] != FREE).any() or (mass[sl] != 0).any():
        raise ValueError("tool covers an obstacle or clay")
    owner[sl] = TOOL_BASE + tool


def deposit_box(mass, owner, lo, hi, q):
    nz, ny, nx = mass.shape
    sl = tuple(slice(max(lo[a], 0), min(hi[a], n - 1) + 1) for a, n in ((2, nz), (1, ny), (0, nx)))
    free = owner[sl] == FREE
    mass[sl][free] += np.uint32(q)


# ---------------------------------------------------------------- scenarios

SCENARIOS = ("press2d", "cube-small-plate", "cube-big-plate", "cube-two-plates")


def scenario_setup(kind, n, m0):
    """Initial lattice (as 3D arrays), tools {id: [lo, hi]} and the moves
    [(tool, axis, sign)] of SPEC §6. Returns (mass3, owner3, tools, moves, ndim)."""
    if n < 8:
        raise ValueError(f"size {n} is below the scenario minimum of 8")
    if kind == "press2d":
        mass = np.zeros((1, n, n), np.uint32)
        owner = np.zeros((1, n, n), np.uint8)
        w, h = n // 3, n // 2
        left = (n - w) // 2
        deposit_box(mass, owner, (left, 0, 0), (left + w - 1, h - 1, 0), m0)
        widen = n // 4
        lo = np.array([left - widen, h, 0], np.int64)
        hi = np.array([left + w + widen - 1, h + 1, 0], np.int64)
        place_box(mass, owner, 0, lo, hi)
        return mass, owner, {0: (lo, hi)}, [(0, 1, -1)] * (n // 4), 2
    if kind not in SCENARIOS:
        raise ValueError(f"unknown scenario {kind}")
    mass = np.zeros((n, n, n), np.uint32)
    owner = np.zeros((n, n, n), np.uint8)
    side = n // 3
    left = (n - side) // 2
    floor = (n - side) // 2 if kind == "cube-two-plates" else 0
    deposit_box(mass, owner, (left, left, floor), (left + side - 1, left + side - 1, floor + side - 1), m0)
    top = floor + side
    if kind == "cube-small-plate":
        pmin, pside = (n - n // 8) // 2, n // 8
    else:
        pmin, pside = left - n // 4, side + 2 * (n // 4)

    def plate(z):
        return (np.array([pmin, pmin, z], np.int64), np.array([pmin + pside - 1, pmin + pside - 1, z + 1], np.int64))

    tools = {0: plate(top)}
    place_box(mass, owner, 0, *tools[0])
    if kind == "cube-two-plates":
        tools[1] = plate(floor - 2)
        place_box(mass, owner, 1, *tools[1])
        moves = [mv for _ in range(n // 8) for mv in ((0, 2, -1), (1, 2, 1))]
    else:
        moves = [(0, 2, -1)] * (n // 4)
    return mass, owner, tools, moves, 3


REFUSALS = {1: "out of the lattice", 2: "blocked by an obstacle or another tool", 3: "clay has nowhere to go"}


def density_stats(mass, t, interior=False):
    m = mass
    sel = m > 0
    if interior:
        inner = sel.copy()
        for ax in range(m.ndim):
            for shift in (1, -1):
                nb = np.ones_like(sel)
                src = [slice(None)] * m.ndim
                dst = [slice(None)] * m.ndim
                if shift == 1:
                    dst[ax], src[ax] = slice(0, -1), slice(1, None)
                else:
                    dst[ax], src[ax] = slice(1, None), slice(0, -1)
                nb[tuple(dst)] = sel[tuple(src)]
                inner &= nb
        sel = inner
    v = m[sel].astype(np.float64)
    if v.size == 0:
        return dict(cells=0, mean=0.0, cv=0.0, at_t=0.0)
    mean = v.sum() / v.size
    var = max((v * v).sum() / v.size - mean * mean, 0.0)
    return dict(cells=int(v.size), mean=mean, cv=math.sqrt(var) / mean, at_t=float((m[sel] == t).sum()) / v.size)


def run_scenario(kind, rule, size=None, threshold=100, m0=50, alpha=0.5, seed=0, max_steps=100_000, threads=1):
    n = size or (256 if kind == "press2d" else 96)
    mass, owner, tools, moves, ndim = scenario_setup(kind, n, m0)
    p = Params(rule, threshold, alpha, seed)
    stab = kernels(ndim, threads)[2]
    m = mass[0] if ndim == 2 else mass
    args = p.args()
    start = time.perf_counter()
    step = 0
    per_move = []
    capped = 0
    refused = None
    for tool, axis, sign in moves:
        lo, hi = tools[tool]
        code = box_unit_move(mass, owner, tool, lo, hi, axis, sign)
        if code:
            refused = REFUSALS[code]
            break
        o = (owner[0] if ndim == 2 else owner) != FREE
        o = o.view(np.uint8)
        steps, stable = stab(m, o, *args, step, max_steps)
        step += steps
        capped += not stable
        per_move.append(int(steps))
    stats = density_stats(m, threshold)
    wall = time.perf_counter() - start
    inner = density_stats(m, threshold, interior=True)
    obst = (owner[0] if ndim == 2 else owner) != FREE
    tool_arr = np.where(owner >= TOOL_BASE, owner - TOOL_BASE + 1, 0).astype(np.uint8)
    return dict(
        kind=kind, size=n, rule=RULE_NAMES[p.rule], moves=len(per_move), steps=step, per_move=per_move,
        max_per_move=max(per_move) if per_move else 0, capped=capped, wall=wall, stats=stats, inner=inner,
        refused=refused, mass=m, obstacle=obst.astype(np.uint8), tool=tool_arr[0] if ndim == 2 else tool_arr,
    )


def table_rows(kind, reports):
    out = [f"{kind} N={reports[0]['size'] if reports else 0}",
           f"{'rule':<8} {'moves':>6} {'steps':>10} {'max steps/move':>14} {'capped':>7} {'wall':>10} {'mean':>8} "
           f"{'CV':>7} {'CV inner':>9} {'at T':>7}"]
    for r in reports:
        s = r["stats"]
        out.append(f"{r['rule']:<8} {r['moves']:>6} {r['steps']:>10} {r['max_per_move']:>14} {r['capped']:>7} "
                   f"{r['wall']:>9.3f}s {s['mean']:>8.2f} {s['cv']:>7.4f} {r['inner']['cv']:>9.4f} "
                   f"{100.0 * s['at_t']:>6.1f}%")
    for r in reports:
        if r["refused"]:
            out.append(f"{r['rule']}: stopped early: {r['refused']}")
    return out


# ---------------------------------------------------------------- files and warm-up


def load_state(path):
    with np.load(path) as z:
        mass = z["mass"]
        if mass.dtype != np.uint32:
            raise ValueError(f"array `mass` has dtype {mass.dtype}, expected uint32")
        obst = z["obstacle"] if "obstacle" in z.files else np.zeros(mass.shape, np.uint8)
        if obst.shape != mass.shape:
            raise ValueError("array `obstacle` has the wrong shape")
    obst = (obst != 0).astype(np.uint8)
    if (mass[obst != 0] != 0).any():
        raise ValueError("obstacle cells with mass")
    if int(mass.sum(dtype=np.uint64)) > 0xFFFFFFFF:
        raise ValueError("total mass over u32")
    return np.ascontiguousarray(mass).copy(), np.ascontiguousarray(obst)


def save_state(path, mass, obst):
    np.savez_compressed(path, mass=mass, obstacle=obst)


def warm_up(threads_list=(1, 2)):
    """Compile every kernel (JIT time is kept out of all timings)."""
    for ndim in (2, 3):
        shape = (6, 5) if ndim == 2 else (4, 5, 3)
        for th in threads_list:
            for rule in range(4):
                m = np.full(shape, 150, np.uint32)
                m.flat[::2] = 10
                o = np.zeros(shape, np.uint8)
                p = Params(rule, 100)
                run_steps(m, o, p, 0, 2, th)
                stabilize(m, o, p, 0, 10, th)
    mass = np.zeros((1, 4, 4), np.uint32)
    owner = np.zeros((1, 4, 4), np.uint8)
    lo = np.array([0, 2, 0], np.int64)
    hi = np.array([3, 2, 0], np.int64)
    owner[0, 2, :] = TOOL_BASE
    box_unit_move(mass, owner, 0, lo, hi, 1, -1)


def set_threads(p):
    if p > 1:
        import numba
        numba.set_num_threads(p)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="peer.py", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="cmd", required=True)
    for name in ("step", "stabilize"):
        sp = sub.add_parser(name)
        sp.add_argument("--in", dest="input", required=True)
        sp.add_argument("--out", required=True)
        sp.add_argument("--rule", required=True)
        sp.add_argument("--threshold", type=int, required=True)
        sp.add_argument("--alpha", type=float, default=0.5)
        sp.add_argument("--seed", type=int, default=0)
        sp.add_argument("--start-step", type=int, default=0)
        sp.add_argument("--threads", type=int, default=1)
        if name == "step":
            sp.add_argument("--steps", type=int, default=1)
        else:
            sp.add_argument("--max-steps", type=int, default=100_000)
    sp = sub.add_parser("scenario")
    sp.add_argument("name", choices=SCENARIOS)
    sp.add_argument("--rule", default="all")
    sp.add_argument("--size", type=int)
    sp.add_argument("--threshold", type=int, default=100)
    sp.add_argument("--m0", type=int, default=50)
    sp.add_argument("--alpha", type=float, default=0.5)
    sp.add_argument("--seed", type=int, default=0)
    sp.add_argument("--max-steps", type=int, default=100_000)
    sp.add_argument("--threads", type=int, default=1)
    sp.add_argument("--out")
    a = ap.parse_args(argv)
    set_threads(a.threads)
    if a.cmd in ("step", "stabilize"):
        mass, obst = load_state(a.input)
        p = Params(parse_rule(a.rule), a.threshold, a.alpha, a.seed)
        if a.cmd == "step":
            t0 = time.perf_counter()
            run_steps(mass, obst, p, a.start_step, a.steps, a.threads)
            dt = time.perf_counter() - t0
            save_state(a.out, mass, obst)
            print(f"steps={a.steps} total_mass={int(mass.sum(dtype=np.uint64))} seconds={dt:.6f}")
        else:
            t0 = time.perf_counter()
            n, stable = stabilize(mass, obst, p, a.start_step, a.max_steps, a.threads)
            dt = time.perf_counter() - t0
            save_state(a.out, mass, obst)
            print(f"seconds={dt:.6f}")
            print(f"steps={n} stable={'true' if stable else 'false'} total_mass={int(mass.sum(dtype=np.uint64))}")
        return 0
    rules = list(range(4)) if a.rule == "all" else [parse_rule(a.rule)]
    warm_up((a.threads,))
    reports = []
    for r in rules:
        rep = run_scenario(a.name, r, a.size, a.threshold, a.m0, a.alpha, a.seed, a.max_steps, a.threads)
        reports.append(rep)
        if a.out:
            os.makedirs(a.out, exist_ok=True)
            np.savez_compressed(os.path.join(a.out, f"{a.name}-{rep['rule']}.npz"), mass=rep["mass"],
                                obstacle=rep["obstacle"], tool=rep["tool"])
    print("\n".join(table_rows(a.name, reports)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
