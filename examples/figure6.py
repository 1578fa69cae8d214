"""The paper's figure 6 from Python: a plate pressing clay in 2D (press2d),
the four rules, the table of `clay scenario press2d --rule all` and the
steps to stability after each unit move, plotted with matplotlib.

    python examples/figure6.py [--size 256] [--threads 2] [--out out/figure6.png]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import clay  # noqa: E402

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--size", type=int, default=256)
parser.add_argument("--threads", type=int, default=2)
parser.add_argument("--out", default="out/figure6.png")
args = parser.parse_args()

runs = [clay.scenario("press2d", rule=r, size=args.size, threads=args.threads) for r in clay.RULES]

print(f"press2d N={args.size}")
print(f"{'rule':<8} {'moves':>6} {'steps':>10} {'max steps/move':>14} {'mean':>8} {'CV':>7} {'at T':>7}")
for r in runs:
    print(f"{r.rule:<8} {r.unit_moves:>6} {r.total_steps:>10} {r.max_steps_per_move:>14} "
          f"{r.mean:>8.2f} {r.cv:>7.4f} {100 * r.at_threshold:>6.1f}%")

fig, ax = plt.subplots(figsize=(7, 4))
for r in runs:
    ax.plot(range(1, len(r.steps_per_move) + 1), r.steps_per_move, label=r.rule)
ax.set(title=f"press2d, N = {args.size}: steps to stability after each unit move",
       xlabel="unit move", ylabel="steps", yscale="log")
ax.legend()
os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
fig.savefig(args.out, dpi=120, bbox_inches="tight")
print(f"wrote {args.out}")
