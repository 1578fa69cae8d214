"""Side by side: the Rust `clay` CLI against the Numba peer (peer.py).

    NUMBA_NUM_THREADS=2 /tmp/numba-venv/bin/python bench/numba/compare.py [--clay PATH]
        [--repeat 5] [--scenario-repeat 3] [--numba-repeat 1] [--numba-timeout 150 90]
        [--skip-kernels] [--skip-scenarios] [--quick] [--json OUT]

(`compare.sh` makes the venv, builds `clay` and runs this.) Numba's JIT
compilation is done before anything is timed (and cached on disk).

(a) Kernels, one thread: dense 2048² (masses uniform 0..=200 as in `cargo
bench`'s `dense-2048`, T = 100), step 0 alone and steps 0..9; dense 128³ step 1.
Both sides time only the stepping, the same two ways:
  - wall: Numba around the compiled call; `clay step --threads 1` under
    `strace -ttt -e trace=openat,close`, from the close of the input file to
    the open of the output file (nothing but `pool.run` lies between);
  - CPU: Numba's thread CPU time; for `clay step` the process's on-CPU time
    (/proc/PID/task/*/schedstat) at the same two points (strace holds it
    after each close(); its output is a FIFO, whose open blocks).
(b) Whole experiments: `clay scenario X --rule R --threads 2` (its printed
wall time: from the first move to the statistics) against `peer.py scenario
X --rule R --threads P` for P = 1 (serial kernels) and P = 2 (prange kernels,
NUMBA_NUM_THREADS=2), each in its own process, timed over the same span and
capped (--numba-timeout); final states are compared bit for bit in the first
round. Medians of the rounds (kernels: rounds alternate clay / Numba).
"""

import argparse
import json
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import peer  # noqa: E402
from check import find_clay  # noqa: E402

RULES = ["arata", "bingham", "sorted", "prorata"]


def uniform(shape, maxm, seed):
    """clay_core::Lattice::uniform: splitmix64(seed + i) % (max + 1), i = 1.."""
    n = int(np.prod(shape))
    z = np.arange(1, n + 1, dtype=np.uint64) + np.uint64(seed)
    with np.errstate(over="ignore"):
        z = z + np.uint64(0x9E3779B97F4A7C15)
        z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
        z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
        z = z ^ (z >> np.uint64(31))
    return (z % np.uint64(maxm + 1)).astype(np.uint32).reshape(shape)


def on_cpu_ns(pid):
    total = 0
    for tid in os.listdir(f"/proc/{pid}/task"):
        with open(f"/proc/{pid}/task/{tid}/schedstat") as f:
            total += int(f.read().split()[0])
    return total


def _trace(clay, tmp, state, args, inject):
    """Runs `clay step` under strace with its output a FIFO; calls
    `inject_poll(child)` style polling. Returns (log lines, close-stop CPU
    samples, CPU at the output's open)."""
    fifo = os.path.join(tmp, "out.fifo")
    log = os.path.join(tmp, "strace.log")
    for f in (fifo, log):
        if os.path.exists(f):
            os.unlink(f)
    os.mkfifo(fifo)
    cmd = ["strace", "-ttt", "-f", "--seccomp-bpf", "-e", "trace=openat,close", "-o", log]
    if inject:  # hold the process 0.2 s after every close(), to read its CPU time there
        cmd += ["-e", "inject=close:delay_exit=200000"]
    cmd += [clay, "step", "--in", state, "--out", fifo] + args
    tracer = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    child = None
    stops = []
    cpu = None
    try:
        while child is None:
            if tracer.poll() is not None:
                raise RuntimeError("strace/clay ended early")
            try:
                with open(f"/proc/{tracer.pid}/task/{tracer.pid}/children") as f:
                    kids = f.read().split()
                for kid in kids:  # strace forks helpers of its own too: the one running clay
                    with open(f"/proc/{kid}/cmdline", "rb") as f:
                        if f.read().split(b"\0")[0] == clay.encode():
                            child = int(kid)
            except OSError:
                pass
            time.sleep(0.001)
        while True:  # until it sleeps opening the FIFO, its stepping done
            try:
                with open(f"/proc/{child}/wchan") as f:
                    wchan = f.read().strip()
                if wchan in ("wait_for_partner", "fifo_open"):
                    cpu = on_cpu_ns(child)
                    break
                if inject and wchan == "ptrace_stop":
                    with open(f"/proc/{child}/syscall") as f:
                        nr = f.read().split()[0]
                    c = on_cpu_ns(child)
                    if nr == "3" and (not stops or stops[-1] != c):
                        stops.append(c)
            except OSError:
                raise RuntimeError("clay ended before opening its output")
            time.sleep(0.002)
    finally:
        if child:
            try:
                os.kill(child, signal.SIGKILL)
            except ProcessLookupError:
                pass
        tracer.wait()
    with open(log) as f:
        lines = f.read().splitlines()
    return lines, stops, cpu, fifo


def rust_step(clay, tmp, state, rule, steps, start, threads=1):
    """(on-CPU s of the stepping, wall s of the stepping) of `clay step`:
    wall from strace's timestamps of the input's close and the output's open
    (only `pool.run` lies between), CPU from the process's schedstat at the
    same two points (a second run, held 0.2 s after each close())."""
    args = ["--rule", rule, "--threshold", "100", "--steps", str(steps), "--start-step", str(start),
            "--threads", str(threads)]
    out = []
    for inject in (False, True):
        for attempt in range(5):
            lines, stops, cpu, fifo = _trace(clay, tmp, state, args, inject)
            t_close = t_open = None
            fd = None
            closes = 0
            last_close_is_input = False
            for line in lines:
                parts = line.split(None, 2)
                if len(parts) < 3:
                    continue
                ts, call = float(parts[1]), parts[2]
                if call.startswith(f'openat(AT_FDCWD, "{fifo}"'):
                    t_open = ts
                    break
                if call.startswith(f'openat(AT_FDCWD, "{state}"'):
                    m = re.search(r"= (\d+)", call)
                    fd = m and m.group(1)
                elif call.startswith("close("):
                    closes += 1
                    last_close_is_input = bool(fd) and call.startswith(f"close({fd})") and t_close is None
                    if last_close_is_input:
                        t_close = ts
            if t_close is None or t_open is None or not last_close_is_input:
                raise RuntimeError("could not find the input's close / output's open in strace's log")
            if not inject:
                out.append(t_open - t_close)
                break
            if len(stops) == closes:  # saw every close's stop: the last one is the input's
                out.append((cpu - stops[-1]) / 1e9)
                break
        else:
            raise RuntimeError("missed a close() stop five times (machine too busy?)")
    return out[1], out[0]


def numba_steps(mass0, obst, rule, steps, start):
    m = mass0.copy()
    p = peer.Params(peer.parse_rule(rule), 100)
    fn = peer.kernels(m.ndim, 1)[1]
    c0, w0 = time.thread_time_ns(), time.perf_counter()
    fn(m, obst, *p.args(), start, steps)
    return time.thread_time_ns() - c0, time.perf_counter() - w0


def kernels(clay, tmp, repeat):
    cases = [("dense 2048², step 0", (2048, 2048), 1, 1, 0), ("dense 2048², steps 0-9", (2048, 2048), 1, 10, 0),
             ("dense 128³, step 1", (128, 128, 128), 3, 1, 1)]
    states = {}
    rows = []
    for name, shape, seed, steps, start in cases:
        if shape not in states:
            mass = uniform(shape, 200, seed)
            path = os.path.join(tmp, f"dense-{len(shape)}d.npz")
            np.savez(path, mass=mass, obstacle=np.zeros(shape, np.uint8))
            states[shape] = (mass, np.zeros(shape, np.uint8), path)
        mass, obst, path = states[shape]
        cells = mass.size * steps
        for rule in RULES:
            rc, rw, nc, nw = [], [], [], []
            for _ in range(repeat):
                c, w = rust_step(clay, tmp, path, rule, steps, start)
                rc.append(c)
                rw.append(w)
                c, w = numba_steps(mass, obst, rule, steps, start)
                nc.append(c)
                nw.append(w)
            row = dict(case=name, rule=rule, cells=cells,
                       clay_wall_s=statistics.median(rw), numba_wall_s=statistics.median(nw),
                       clay_cpu_s=statistics.median(rc), numba_cpu_s=statistics.median(nc) / 1e9)
            for k in ("wall", "cpu"):
                row[f"clay_{k}_mps"] = cells / row[f"clay_{k}_s"] / 1e6
                row[f"numba_{k}_mps"] = cells / row[f"numba_{k}_s"] / 1e6
                row[f"{k}_ratio"] = row[f"numba_{k}_s"] / row[f"clay_{k}_s"]
            rows.append(row)
            print(f"  {name:<24} {rule:<8} wall clay {row['clay_wall_mps']:7.0f} M/s numba {row['numba_wall_mps']:6.0f}"
                  f" ({row['wall_ratio']:.2f}x)   cpu clay {row['clay_cpu_mps']:7.0f} numba {row['numba_cpu_mps']:6.0f}"
                  f" ({row['cpu_ratio']:.2f}x)", flush=True)
    return rows


def clay_scenario(clay, kind, rule, threads, size, out=None):
    cmd = [clay, "scenario", kind, "--rule", rule, "--threads", str(threads), "--size", str(size)]
    cmd += ["--out", out] if out else []
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    stdout = p.stdout.read()
    _, status, ru = os.wait4(p.pid, 0)
    if status != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed")
    line = next(ln for ln in stdout.splitlines() if ln.startswith(rule + " "))
    f = line.split()
    return dict(moves=int(f[1]), steps=int(f[2]), wall=float(f[5].rstrip("s")), cpu=ru.ru_utime + ru.ru_stime)


def numba_scenario(kind, rule, threads, size, out=None, timeout=None):
    """`peer.py scenario` in a process of its own (NUMBA_NUM_THREADS=threads):
    its printed wall time, like clay's (JIT warm-up done before, not counted),
    or None past `timeout` seconds."""
    cmd = [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)), "peer.py"), "scenario", kind,
           "--rule", rule, "--threads", str(threads), "--size", str(size)] + (["--out", out] if out else [])
    env = dict(os.environ, NUMBA_NUM_THREADS=str(max(threads, 1)))
    try:
        res = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)
    except subprocess.TimeoutExpired:
        return None
    if res.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed: {res.stderr[-2000:]}")
    line = next(ln for ln in res.stdout.splitlines() if ln.startswith(rule + " "))
    f = line.split()
    return dict(moves=int(f[1]), steps=int(f[2]), wall=float(f[5].rstrip("s")))


def same_state(a_path, b_path):
    with np.load(a_path) as a, np.load(b_path) as b:
        return all(np.array_equal(a[k], b[k]) for k in ("mass", "obstacle"))


def scenarios(clay, tmp, repeat, threads, quick, numba_repeat, timeouts):
    """clay at p = threads (`repeat` rounds) against the peer at p = 1 and at
    p = threads (`numba_repeat` rounds each, each capped at its timeout)."""
    rows = []
    for kind, rules in (("press2d", RULES), ("cube-big-plate", ["bingham", "prorata"])):
        size = (64 if quick else 256) if kind == "press2d" else (24 if quick else 96)
        for rule in rules:
            cout = os.path.join(tmp, f"clay-{kind}-{rule}")
            cw = []
            for rnd in range(repeat):
                c = clay_scenario(clay, kind, rule, threads, size, cout if rnd == 0 else None)
                cw.append(c["wall"])
            row = dict(kind=kind, size=size, rule=rule, steps=c["steps"], moves=c["moves"], clay_rounds=cw,
                       clay_wall_s=statistics.median(cw))
            print(f"  {kind:<15} {rule:<8} clay p={threads}: {', '.join(f'{w:.3f}' for w in cw)} s "
                  f"({c['steps']} steps)", flush=True)
            for p in sorted({1, threads}):
                nout = os.path.join(tmp, f"numba{p}-{kind}-{rule}")
                nw = []
                same = None
                for rnd in range(numba_repeat):
                    n = numba_scenario(kind, rule, p, size, nout if rnd == 0 else None, timeouts[p])
                    if n is None:
                        nw.append(None)
                        break
                    nw.append(n["wall"])
                    if rnd == 0:
                        same = (n["steps"] == c["steps"] and n["moves"] == c["moves"] and
                                same_state(os.path.join(cout, f"{kind}-{rule}.npz"),
                                           os.path.join(nout, f"{kind}-{rule}.npz")))
                done = [w for w in nw if w is not None]
                row[f"numba_p{p}_rounds"] = nw
                row[f"numba_p{p}_same_bits"] = same
                if done and len(done) == len(nw):
                    row[f"numba_p{p}_wall_s"] = statistics.median(done)
                    row[f"numba_p{p}_ratio"] = row[f"numba_p{p}_wall_s"] / row["clay_wall_s"]
                    print(f"  {'':<15} {'':<8} Numba p={p}: {', '.join(f'{w:.3f}' for w in done)} s "
                          f"(same bits: {same})", flush=True)
                else:
                    row[f"numba_p{p}_wall_s"] = None
                    row[f"numba_p{p}_over_s"] = timeouts[p]
                    row[f"numba_p{p}_ratio_over"] = timeouts[p] / row["clay_wall_s"]
                    print(f"  {'':<15} {'':<8} Numba p={p}: over the {timeouts[p]} s cap", flush=True)
            rows.append(row)
    return rows


def loadavg():
    with open("/proc/loadavg") as f:
        return " ".join(f.read().split()[:3])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--clay")
    ap.add_argument("--repeat", type=int, default=5, help="rounds per kernel measurement (default 5)")
    ap.add_argument("--scenario-repeat", type=int, default=3, help="rounds per whole experiment (default 3)")
    ap.add_argument("--threads", type=int, default=2, help="threads of the whole experiments (default 2)")
    ap.add_argument("--skip-kernels", action="store_true")
    ap.add_argument("--skip-scenarios", action="store_true")
    ap.add_argument("--numba-repeat", type=int, default=1, help="rounds per Numba whole experiment (default 1)")
    ap.add_argument("--numba-timeout", type=float, nargs=2, default=[150.0, 90.0], metavar=("P1", "P2"),
                    help="cap in seconds of one Numba whole experiment at p=1 and at p=2 (default 150 90)")
    ap.add_argument("--quick", action="store_true", help="small scenarios (press2d 64², cube 24³): a smoke test")
    ap.add_argument("--json")
    a = ap.parse_args()
    clay = find_clay(a.clay)
    import numba
    peer.set_threads(a.threads)
    t0 = time.perf_counter()
    peer.warm_up((1, a.threads))
    # the scenarios' first calls (tool moves, statistics) too, on a small lattice
    peer.run_scenario("press2d", 0, 16, threads=a.threads)
    peer.run_scenario("cube-big-plate", 1, 12, threads=a.threads)
    rev = subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                         cwd=os.path.dirname(os.path.abspath(__file__))).stdout.strip()
    print(f"clay: {clay} (tree at {rev}); numba {numba.__version__}, threading layer {numba.threading_layer()}, "
          f"NUMBA_NUM_THREADS={numba.config.NUMBA_NUM_THREADS}; JIT warm-up {time.perf_counter() - t0:.1f} s "
          f"(not timed); load average {loadavg()}", flush=True)
    result = dict(clay=clay, rev=rev, numba=numba.__version__, layer=numba.threading_layer(), load_start=loadavg())
    with tempfile.TemporaryDirectory(prefix="numba-compare-") as tmp:
        if not a.skip_kernels:
            print("(a) kernels, one thread", flush=True)
            result["kernels"] = kernels(clay, tmp, a.repeat)
            result["load_after_kernels"] = loadavg()
        if not a.skip_scenarios:
            print(f"(b) whole experiments, p = {a.threads}", flush=True)
            result["scenarios"] = scenarios(clay, tmp, a.scenario_repeat, a.threads, a.quick, a.numba_repeat,
                                            {1: a.numba_timeout[0], a.threads: a.numba_timeout[1]})
    result["load_end"] = loadavg()
    print(f"\nload average at the start {result['load_start']}, at the end {result['load_end']} (1, 5, 15 min)")
    if "kernels" in result:
        print(f"\n(a) kernels, one thread, medians of {a.repeat}: M cell-updates/s (ratio = clay / Numba; goal >= 2x)")
        print(f"| case | rule | clay wall | Numba wall | ratio | clay CPU | Numba CPU | ratio |")
        print(f"|---|---|---|---|---|---|---|---|")
        for r in result["kernels"]:
            print(f"| {r['case']} | {r['rule']} | {r['clay_wall_mps']:.0f} | {r['numba_wall_mps']:.0f} | "
                  f"{r['wall_ratio']:.2f}x | {r['clay_cpu_mps']:.0f} | {r['numba_cpu_mps']:.0f} | {r['cpu_ratio']:.2f}x |")
    if "scenarios" in result:
        print(f"\n(b) whole experiments: clay p = {a.threads} (median of {a.scenario_repeat}) against the Numba peer at "
              f"p = 1 and p = {a.threads} (median of {a.numba_repeat}); wall from the first move to the statistics; "
              f"ratio = Numba / clay; goal >= 10x against the two-thread peer")
        print(f"| experiment | rule | steps | clay p={a.threads} | Numba p=1 | ratio | Numba p={a.threads} | ratio | same bits |")
        print("|---|---|---|---|---|---|---|---|---|")

        def cell(r, p):
            if r.get(f"numba_p{p}_wall_s") is not None:
                return f"{r[f'numba_p{p}_wall_s']:.2f} s | {r[f'numba_p{p}_ratio']:.1f}x"
            return f"> {r[f'numba_p{p}_over_s']:.0f} s | > {r[f'numba_p{p}_ratio_over']:.0f}x"

        for r in result["scenarios"]:
            same = [r.get(f"numba_p{p}_same_bits") for p in sorted({1, a.threads})]
            same_s = "yes" if all(x is True for x in same) else ("NO" if any(x is False for x in same) else "p=1 yes" if same[0] else "n/a")
            print(f"| {r['kind']} {r['size']} | {r['rule']} | {r['steps']} | {r['clay_wall_s']:.3f} s | "
                  f"{cell(r, 1)} | {cell(r, a.threads)} | {same_s} |")
    if a.json:
        with open(a.json, "w") as f:
            json.dump(result, f, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
