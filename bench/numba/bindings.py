"""The Python bindings (`clay.Lattice`) against the Numba peer, in one
process, on the same dense random lattices: the same bits, and their speed.

    python3 bench/numba/bindings.py [--side 1024] [--steps 40] [--repeat 5] [--threads 1]

Prints, per rule, the median cells/s of each over `--repeat` runs of
`--steps` steps (the peer's kernels are compiled and warmed first) and
their ratio. Needs `pip install ./python numba`.
"""

import argparse
import statistics
import time

import numpy as np

import clay
import peer


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--side", type=int, default=1024)
    ap.add_argument("--steps", type=int, default=40)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    rng = np.random.default_rng(0)
    mass = rng.integers(0, 200, size=(a.side, a.side), dtype=np.uint32)
    obst = np.zeros_like(mass, dtype=np.uint8)
    cells = mass.size * a.steps
    print(f"dense {a.side}x{a.side}, {a.steps} steps, threads {a.threads}, median of {a.repeat}")
    print(f"{'rule':<8} {'clay M/s':>10} {'numba M/s':>10} {'ratio':>7}")
    for rule in range(4):
        p = peer.Params(rule, 100, 0.5, 0)
        warm = mass[:64, :64].copy()
        peer.run_steps(warm, obst[:64, :64].copy(), p, 0, 2, a.threads)
        ours, theirs = [], []
        for _ in range(a.repeat):
            lat = clay.Lattice(mass)
            t = time.perf_counter()
            lat.step(rule=rule, steps=a.steps, threads=a.threads)
            ours.append(time.perf_counter() - t)
            m = mass.copy()
            t = time.perf_counter()
            peer.run_steps(m, obst, p, 0, a.steps, a.threads)
            theirs.append(time.perf_counter() - t)
            assert np.array_equal(lat.mass, m), "the bindings and the peer disagree"
        c, n = cells / statistics.median(ours) / 1e6, cells / statistics.median(theirs) / 1e6
        print(f"{clay.RULES[rule]:<8} {c:>10.1f} {n:>10.1f} {c / n:>6.2f}x")


if __name__ == "__main__":
    main()
