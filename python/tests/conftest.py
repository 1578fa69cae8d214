"""Shared pieces of the pytest suite: the workspace's `clay` and `clayd`
binaries (built with cargo if they are not there), a real `clayd` on
127.0.0.1:0, and SPEC §5's checks."""

import os
import re
import subprocess
import threading
from pathlib import Path

import numpy as np
import pytest

import clay

ROOT = Path(__file__).resolve().parents[2]


def binary(name):
    """`$CLAY` / `$CLAYD`, or target/release/NAME (built once if missing)."""
    given = os.environ.get(name.upper())
    if given:
        return given
    path = ROOT / "target" / "release" / name
    if not path.exists():
        pkg = "clay-server" if name == "clayd" else "clay-cli"
        subprocess.run(["cargo", "build", "--release", "-p", pkg, "--bin", name], cwd=ROOT, check=True)
    return str(path)


@pytest.fixture(scope="session")
def clay_bin():
    return binary("clay")


@pytest.fixture(scope="session")
def clayd_bin():
    return binary("clayd")


class Clayd:
    """A real clayd on 127.0.0.1:0 (ephemeral unless `args` name a
    `--data-dir`); its address is read from its log."""

    def __init__(self, exe, *args):
        env = dict(os.environ, CLAYD_LOG="info", NO_COLOR="1")
        store = [] if "--data-dir" in args else ["--ephemeral"]
        self.proc = subprocess.Popen(
            [exe, "--addr", "127.0.0.1:0", *store, *args],
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            env=env,
        )
        self.log = []
        addr = None
        for line in self.proc.stdout:
            self.log.append(line)
            m = re.search(r"addr=\S*?(\d+\.\d+\.\d+\.\d+:\d+)", line)
            if m:
                addr = m.group(1)
                break
        if addr is None:
            raise RuntimeError("clayd exited before logging its address:\n" + "".join(self.log))
        # `clayd serving addr=… tls=true` with --tls-cert: then https://.
        self.addr = addr
        self.tls = "tls=true" in line
        self.url = f"{'https' if self.tls else 'http'}://{addr}"
        # Keep reading its log so that it never blocks on a full pipe.
        threading.Thread(target=lambda: self.log.extend(self.proc.stdout), daemon=True).start()

    def stop(self):
        self.proc.kill()
        self.proc.wait(timeout=30)


@pytest.fixture(scope="module")
def clayd(clayd_bin):
    server = Clayd(clayd_bin, "--admin-token", "admin-secret")
    yield server
    server.stop()


def check_spec5(before_mass, lattice):
    """SPEC §5: mass conserved, obstacles empty."""
    assert int(np.asarray(before_mass, dtype=np.uint64).sum()) == int(lattice.mass.sum(dtype=np.uint64))
    assert not lattice.mass[lattice.obstacle != 0].any()


def random_state(rng, shape, max_mass=400, walls=0.1):
    """A random lattice: masses in 0..max_mass, walls at `walls` of the
    cells (empty)."""
    mass = rng.integers(0, max_mass, size=shape, dtype=np.uint32)
    obstacle = rng.random(shape) < walls
    mass[obstacle] = 0
    return mass, obstacle.astype(np.uint8)
