"""Bit-identity check: the Numba peer against the Rust `clay` CLI.

    /tmp/numba-venv/bin/python bench/numba/check.py [--clay PATH] [--cases N] [--full]

Random small lattices (odd and even sizes, 2D and 3D, walls or none, both
parities, thresholds from 0 to ~2^31, few distinct masses (ties), alphas from 1/65536 to 0.99998, every
rule) through `clay step` and `clay stabilize`, each compared with the peer's
serial kernel and its 2-thread prange kernel; then the scenarios at small
sizes (`clay scenario … --out`): final mass, obstacle and tool arrays and the
figure table (every column but wall time). `--full` adds press2d at N = 256
and cube-big-plate at N = 96 (minutes). Exit status 1 on any mismatch.
"""

import argparse
import os
import re
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def find_clay(given):
    for c in [given, os.environ.get("CLAY"), "/work/target-numba/release/clay", os.path.join(ROOT, "target/release/clay")]:
        if c and os.path.exists(c):
            return c
    sys.exit("no clay binary: build it (cargo build --release -p clay-cli) or pass --clay")


def make_case(rng, k):
    """One random case: a lattice and the parameters of a run."""
    dim = 2 if k % 2 == 0 else 3
    kind = ["small", "few", "large", "huge", "zero", "at_t"][(k // 2) % 6]
    if dim == 2:
        shape = tuple(int(v) for v in rng.integers(1, 24, size=2))
    else:
        shape = tuple(int(v) for v in rng.integers(1, 10, size=3))
    if kind == "huge":
        shape = tuple(int(v) for v in rng.integers(1, 4, size=dim))
    cells = int(np.prod(shape))
    cap = (2**32 - 1) // cells
    if kind in ("small", "at_t", "few"):
        t = int(rng.integers(1, 200))
        hi = min(2 * t + 1, cap)
    elif kind == "large":
        t = int(rng.integers(2**20, 2**26))
        hi = min(3 * t, cap)
    elif kind == "huge":
        hi = cap
        t = int(rng.integers(cap // 4, cap))
    else:  # zero threshold
        t = 0
        hi = min(5, cap)
    mass = rng.integers(0, hi + 1, size=shape, dtype=np.uint64).astype(np.uint32)
    if kind == "at_t":
        mass[rng.random(shape) < 0.4] = t
    if kind == "few":  # a few distinct values: ties among acceptors (sorted's order)
        vals = np.array([0, 1, t // 2, t - 1, t, t + 1, t + 3, 2 * t], np.uint32)
        mass = vals[rng.integers(0, len(vals), size=shape)]
    walls = rng.random() < 0.5
    obst = (rng.random(shape) < rng.uniform(0.05, 0.3)).astype(np.uint8) if walls else np.zeros(shape, np.uint8)
    mass[obst != 0] = 0
    assert int(mass.sum(dtype=np.uint64)) <= 2**32 - 1
    rule = k // 12 % 4
    alpha = [0.5, 0.1, 0.99998, 1 / 65536, 0.7331][k % 5]
    seed = int(rng.integers(0, 2**63)) if k % 3 else 0
    start = int(rng.integers(0, 2**40)) if k % 7 == 3 else int(rng.integers(0, 5))
    mode = "stabilize" if k % 8 in (1, 4) else "step"
    steps = int(rng.integers(1, 12))
    return dict(k=k, dim=dim, kind=kind, shape=shape, walls=walls, mass=mass, obst=obst, rule=rule,
                t=t, alpha=alpha, seed=seed, start=start, mode=mode, steps=steps)


def run_case(clay, tmp, c):
    fin = os.path.join(tmp, f"in{c['k']}.npz")
    fout = os.path.join(tmp, f"out{c['k']}.npz")
    np.savez(fin, mass=c["mass"], obstacle=c["obst"])
    cmd = [clay, c["mode"], "--in", fin, "--out", fout, "--rule", peer.RULE_NAMES[c["rule"]],
           "--threshold", str(c["t"]), "--alpha", repr(c["alpha"]), "--seed", str(c["seed"]),
           "--start-step", str(c["start"])]
    cmd += ["--steps", str(c["steps"])] if c["mode"] == "step" else ["--max-steps", "400"]
    res = subprocess.run(cmd, capture_output=True, text=True)
    if res.returncode != 0:
        return [f"clay failed: {res.stderr.strip()}"]
    with np.load(fout) as z:
        rust_mass, rust_obst = z["mass"], z["obstacle"]
    last = res.stdout.strip().splitlines()[-1]
    errors = []
    p = peer.Params(c["rule"], c["t"], c["alpha"], c["seed"])
    for threads in (1, 2):
        mass = c["mass"].copy()
        obst = c["obst"].copy()
        if c["mode"] == "step":
            peer.run_steps(mass, obst, p, c["start"], c["steps"], threads)
            mine = f"steps={c['steps']} total_mass={int(mass.sum(dtype=np.uint64))}"
        else:
            n, stable = peer.stabilize(mass, obst, p, c["start"], 400, threads)
            mine = f"steps={n} stable={'true' if stable else 'false'} total_mass={int(mass.sum(dtype=np.uint64))}"
        if mine != last:
            errors.append(f"p={threads}: clay printed `{last}`, peer `{mine}`")
        if rust_mass.shape != mass.shape or not np.array_equal(rust_mass, mass):
            bad = int((rust_mass != mass).sum()) if rust_mass.shape == mass.shape else -1
            errors.append(f"p={threads}: mass differs in {bad} cells")
        if not np.array_equal(rust_obst.astype(bool), obst.astype(bool)):
            errors.append(f"p={threads}: obstacle differs")
    return errors


def table_without_wall(lines):
    """The figure table's lines with the wall column blanked."""
    return [re.sub(r"\s+\d+\.\d+s\s", " <wall> ", ln) for ln in lines]


def run_scenario_case(clay, tmp, kind, size, threads_list=(1, 2)):
    out = os.path.join(tmp, f"{kind}-{size}")
    res = subprocess.run([clay, "scenario", kind, "--rule", "all", "--size", str(size), "--out", out],
                         capture_output=True, text=True)
    if res.returncode != 0:
        return [f"clay scenario failed: {res.stderr.strip()}"], 0
    rust_lines = [ln for ln in res.stdout.splitlines() if not ln.startswith("wrote ")]
    errors = []
    checked = 0
    for threads in threads_list:
        reports = [peer.run_scenario(kind, r, size, threads=threads) for r in range(4)]
        mine = peer.table_rows(kind, reports)
        if table_without_wall(mine) != table_without_wall(rust_lines):
            errors.append(f"p={threads}: table differs:\n  clay: " + "\n  clay: ".join(rust_lines)
                          + "\n  peer: " + "\n  peer: ".join(mine))
        for rep in reports:
            with np.load(os.path.join(out, f"{kind}-{rep['rule']}.npz")) as z:
                for name in ("mass", "obstacle", "tool"):
                    theirs = z[name] if name in z.files else np.zeros_like(rep[name])
                    if not np.array_equal(theirs, rep[name]):
                        errors.append(f"p={threads} {rep['rule']}: `{name}` differs in "
                                      f"{int((theirs != rep[name]).sum())} cells")
            checked += 1
    return errors, checked


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clay")
    ap.add_argument("--cases", type=int, default=192, help="random lattice cases (default 192)")
    ap.add_argument("--seed", type=int, default=2003)
    ap.add_argument("--full", action="store_true", help="also the scenarios at their default sizes")
    a = ap.parse_args()
    clay = find_clay(a.clay)
    t0 = time.perf_counter()
    peer.set_threads(2)
    peer.warm_up()
    print(f"clay: {clay}; peer compiled (or loaded from cache) in {time.perf_counter() - t0:.1f} s")
    rng = np.random.default_rng(a.seed)
    failures = 0
    counts = {}
    with tempfile.TemporaryDirectory(prefix="numba-check-") as tmp:
        for k in range(a.cases):
            c = make_case(rng, k)
            errs = run_case(clay, tmp, c)
            tag = (c["dim"], peer.RULE_NAMES[c["rule"]], c["mode"])
            counts[tag] = counts.get(tag, 0) + 1
            if errs:
                failures += 1
                desc = {key: c[key] for key in ("k", "dim", "kind", "shape", "walls", "rule", "t", "alpha", "seed",
                                                "start", "mode", "steps")}
                print(f"MISMATCH {desc}")
                for e in errs:
                    print("   ", e)
                keep = os.path.join(tempfile.gettempdir(), f"numba-check-fail-{k}.npz")
                np.savez(keep, mass=c["mass"], obstacle=c["obst"])
                print(f"    input kept at {keep}")
        print(f"random lattices: {a.cases - failures}/{a.cases} cases identical "
              f"(each: clay vs peer p=1 and p=2; mass, obstacle, printed line)")
        for tag in sorted(counts):
            print(f"    {tag[0]}D {tag[1]:<8} {tag[2]:<9} {counts[tag]}")
        scen = [("press2d", 16), ("press2d", 33), ("press2d", 64), ("cube-big-plate", 12), ("cube-big-plate", 25),
                ("cube-small-plate", 24), ("cube-two-plates", 24)]
        if a.full:
            scen += [("press2d", 256), ("cube-big-plate", 96)]
        for kind, size in scen:
            t1 = time.perf_counter()
            errs, checked = run_scenario_case(clay, tmp, kind, size, (1, 2) if size <= 64 else (2,))
            status = "identical" if not errs else "MISMATCH"
            print(f"scenario {kind} N={size}: 4 rules x p={{1,2}}" if size <= 64 else
                  f"scenario {kind} N={size}: 4 rules x p=2", f"-> {status} ({checked} final states + tables, "
                  f"{time.perf_counter() - t1:.1f} s)")
            for e in errs:
                print("   ", e)
            failures += bool(errs)
    print(f"total {time.perf_counter() - t0:.1f} s; {'ALL IDENTICAL' if failures == 0 else f'{failures} FAILED'}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
