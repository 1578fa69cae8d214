"""The type stubs (python/clay/_clay.pyi) say what the module is: every
name, signature and default, checked by mypy's stubtest against the
installed extension. Needs mypy (CI installs it and sets
CLAY_REQUIRE_MYPY=1, so that it runs rather than skips there)."""

import os
import subprocess
import sys

import pytest


def test_the_stubs_match_the_module():
    if os.environ.get("CLAY_REQUIRE_MYPY") != "1":
        pytest.importorskip("mypy")
    # PEP 800's @disjoint_base is not in typing before 3.15: not asked for.
    r = subprocess.run(
        [sys.executable, "-m", "mypy.stubtest", "--ignore-disjoint-bases", "clay._clay"],
        capture_output=True, text=True,
    )
    assert r.returncode == 0, r.stdout + r.stderr
