#!/usr/bin/env bash
# Runs every cargo-fuzz target for SECONDS seconds each (default 60), each
# growing its corpus under fuzz/corpus/<target>/, and prints each target's
# corpus size and exec count. Arguments after SECONDS go to libFuzzer
# (for instance -fork=2 -ignore_crashes=1, or -jobs=2).
#
#   fuzz/run.sh 600
#
# Needs a nightly toolchain (libFuzzer's instrumentation); without one it
# says so and exits 0. Installs cargo-fuzz if it is missing. Exits 1 if a
# target found a crash; the reproducer is under fuzz/artifacts/<target>/
# (`cargo +nightly fuzz run <target> <file>` replays it).
set -euo pipefail
cd "$(dirname "$0")"

secs="${1:-60}"
[ "$#" -gt 0 ] && shift
case "$secs" in
'' | *[!0-9]*)
    echo "usage: fuzz/run.sh SECONDS [libFuzzer flags...]" >&2
    exit 2
    ;;
esac

if ! command -v rustup >/dev/null 2>&1 || ! rustup toolchain list 2>/dev/null | grep -q '^nightly'; then
    echo "fuzzing skipped: no nightly toolchain"
    exit 0
fi
if ! cargo +nightly fuzz --version >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked
fi

logs="$(mktemp -d)"
trap 'rm -rf "$logs"' EXIT
targets=$(cd fuzz_targets && ls -- *.rs | sed 's/\.rs$//')
summary=()
failed=0
for t in $targets; do
    mkdir -p "corpus/$t"
    echo "== $t: ${secs}s"
    rc=0
    cargo +nightly fuzz run "$t" "corpus/$t" -- -max_total_time="$secs" -print_final_stats=1 "$@" \
        >"$logs/$t.log" 2>&1 || rc=$?
    # libFuzzer's last status line: "#<execs> DONE cov: … corp: <n>/<size> …",
    # and with -print_final_stats: "stat::number_of_executed_units: <execs>".
    execs=$(grep -h 'stat::number_of_executed_units' "$logs/$t.log" | tail -1 | awk '{print $2}')
    [ -n "$execs" ] || execs=$(grep -ho '^#[0-9]*' "$logs/$t.log" | tail -1 | tr -d '#')
    files=$(find "corpus/$t" -type f | wc -l)
    bytes=$(du -sk "corpus/$t" | cut -f1)
    if [ "$rc" -ne 0 ]; then
        failed=1
        tail -40 "$logs/$t.log"
        summary+=("$t: FAILED (exit $rc) after ${execs:-?} execs; corpus $files files (${bytes} KiB); artifacts in fuzz/artifacts/$t/")
    else
        summary+=("$t: ${execs:-?} execs in ${secs}s; corpus $files files (${bytes} KiB)")
    fi
done
echo "== summary"
printf '%s\n' "${summary[@]}"
exit "$failed"
