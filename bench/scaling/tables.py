"""Markdown tables from `clay bench --json` documents (bench/scaling/run.sh)."""
import json
import os
import sys


def table(rows, title):
    out = [f"### {title}", "",
           "| workload | p | steps/s | M cell-updates/s | speedup | efficiency | workers at end | barrier steps/s | token / barrier | paired | token waits |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        # Documents from before the paired ratio (or the waits) have none.
        paired = r.get("token_over_barrier_paired")
        waiting = r.get("token_waiting")
        out.append(
            f"| {r['workload']} | {r['threads']} | {r['steps_per_s']:.1f} | {r['cell_updates_per_s'] / 1e6:.1f} "
            f"| {r['speedup']:.2f}x | {100 * r['efficiency']:.0f}% | {r['workers_at_end']} "
            f"| {r['barrier_steps_per_s']:.1f} | {r['token_over_barrier']:.2f}x "
            + (f"| {paired:.2f}x " if paired is not None else "| — ")
            + (f"| {100 * waiting:.1f}% |" if waiting is not None else "| — |"))
    return "\n".join(out) + "\n"


def main():
    for path in sys.argv[1:]:
        with open(path) as f:
            rows = json.load(f)
        if not rows:
            continue
        pools = "fixed-width pools" if rows[0]["fixed_width"] else "pools with the busy-cores policy"
        print(table(rows, f"{os.path.basename(path)}: {pools}"))


if __name__ == "__main__":
    main()
