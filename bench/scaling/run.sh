#!/usr/bin/env bash
# The thread-scaling table (issue 10): `clay bench` for p = 1 .. the
# machine's cores (at most 16), fixed-width pools, every workload, and the
# busy-cores policy's pools for dense-2048 beside them. Needs only a built
# `clay` binary, so it runs on a machine without a Rust toolchain.
#
#   bench/scaling/run.sh [CLAY_BINARY] [OUT_DIR]
#
# CLAY_BINARY defaults to $CLAY, then target/device/clay, then
# target/release/clay; OUT_DIR to $OUT, then bench/scaling/out. Writes
# machine.txt, fixed.json, policy.json, fixed.png, policy.png and
# tables.md (when python3 is there). Run times: ~25 s at p = 1, 2 on the
# 2-core host; about 3-4 min for p = 1..16.
#
# On the device machine of this workplace (no toolchain there; it carries
# ignored paths of at most 64 MiB, so the debug info is stripped first):
#
#   cargo build --release -p clay-cli
#   mkdir -p target/device && objcopy --strip-debug target/release/clay target/device/clay
#   run(command="bench/scaling/run.sh", carry=["target/device"], timeout_s=540)
set -euo pipefail
cd "$(dirname "$0")/../.."
clay=${1:-${CLAY:-}}
if [ -z "$clay" ]; then
  for c in target/device/clay target/release/clay; do
    if [ -x "$c" ]; then clay=$c; break; fi
  done
fi
[ -n "$clay" ] && [ -x "$clay" ] || { echo "no clay binary (build one: cargo build --release -p clay-cli)" >&2; exit 2; }
out=${2:-${OUT:-bench/scaling/out}}
mkdir -p "$out"
cores=$(nproc)
max=$(( cores < 16 ? cores : 16 ))
threads=$(seq -s, 1 "$max")
repeat=${REPEAT:-5}
{
  echo "date: $(date -u +%FT%TZ)"
  echo "cores: $cores"
  grep -m1 'model name' /proc/cpuinfo || true
  echo "binary: $clay ($(stat -c %s "$clay") bytes)"
  echo "threads: $threads, repeat: $repeat"
  echo "load before: $(cat /proc/loadavg)"
} > "$out/machine.txt"
cat "$out/machine.txt"
echo "== fixed-width pools, every workload"
"$clay" bench --workload all --threads "$threads" --repeat "$repeat" --fixed-width \
  --json --plot "$out/fixed.png" > "$out/fixed.json"
echo "== busy-cores policy, dense-2048"
"$clay" bench --workload dense-2048 --threads "$threads" --repeat "$repeat" \
  --json --plot "$out/policy.png" > "$out/policy.json"
echo "load after: $(cat /proc/loadavg)" >> "$out/machine.txt"
if command -v python3 > /dev/null; then
  python3 bench/scaling/tables.py "$out/fixed.json" "$out/policy.json" | tee "$out/tables.md"
else
  echo "no python3: the tables are in $out/*.json"
fi
