"""examples/figure6.py runs and draws its plot."""

import subprocess
import sys

import pytest

from conftest import ROOT


def test_the_figure_6_example_runs(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "figure6.png"
    r = subprocess.run(
        [sys.executable, str(ROOT / "examples" / "figure6.py"), "--size", "32", "--out", str(out)],
        check=True, capture_output=True, text=True,
    )
    rows = [line.split()[0] for line in r.stdout.splitlines()[2:6]]
    assert rows == ["arata", "bingham", "sorted", "prorata"]
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
