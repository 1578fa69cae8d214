#!/usr/bin/env bash
# The Numba peer against `clay`, side by side in one run (see compare.py).
#   bench/numba/compare.sh [compare.py options, e.g. --repeat 5 --scenario-repeat 3 --json out.json]
# Env: VENV (default /tmp/numba-venv), CLAY (a clay binary; default: build one
# with `cargo build --release -p clay-cli` into $CARGO_TARGET_DIR or target/).
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
VENV="${VENV:-/tmp/numba-venv}"
if ! "$VENV/bin/python" -c "import numba, numpy" 2>/dev/null; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q numba numpy
fi
command -v strace >/dev/null || { echo "compare.sh needs strace (apt-get install strace)" >&2; exit 1; }
if [ -z "${CLAY:-}" ]; then
  (cd "$root" && cargo build --release -p clay-cli)
  CLAY="${CARGO_TARGET_DIR:-$root/target}/release/clay"
fi
echo "$(date -u +%FT%TZ) $(uptime)"
NUMBA_NUM_THREADS=2 exec "$VENV/bin/python" "$here/compare.py" --clay "$CLAY" "$@"
