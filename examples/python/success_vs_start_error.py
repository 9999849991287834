#!/usr/bin/env python3
"""A small sweep from Python, plotted: did the fast DE-9 skill seat the connector, against how
far off the hole it started (docs/python.md).

    PYTHONPATH=build/python python3 examples/python/success_vs_start_error.py [--trials N] [--out PNG]
"""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")  # PNG only, no display
import matplotlib.pyplot as plt
import numpy as np

import smp

HERE = pathlib.Path(__file__).resolve().parent

# %% The sweep: its trials on every core; results.csv's columns as arrays, summary.json as a dict.
parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--trials", type=int, default=None, help="instead of the file's 80")
parser.add_argument("--jobs", type=int, default=None, help="default: every core")
parser.add_argument("--out", default="success_vs_start_error.png", help="the figure (PNG)")
args = parser.parse_args()
results, summary = smp.sweep(HERE / "wide_start_error.yaml", jobs=args.jobs, trials=args.trials)
print(f"{summary['successes']}/{summary['trials']} seated and declared, "
      f"{summary['goal_detection']['false_positives']} false goals, "
      f"{summary['trials_per_minute']:.0f} trials/min")

# %% The start error of each trial (mm, task frame) and whether it succeeded.
x = results["start.position_error.x"] * 1e3
y = results["start.position_error.y"] * 1e3
success = results["result"] == "success"


def binned_rate(values):
    """The success rate in bins of equal counts (at least 10 trials each), by the bins' medians."""
    order = np.argsort(values)
    bins = np.array_split(order, max(1, min(8, len(order) // 10)))
    return [np.median(values[b]) for b in bins], [success[b].mean() for b in bins]


# %% Each trial where it started, and the success rate along x and along y.
fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4.2))
left.scatter(x[success], y[success], c="tab:green", s=18, label="success")
left.scatter(x[~success], y[~success], c="tab:red", marker="x", s=24, label="failure")
left.set(xlabel="start error x [mm]", ylabel="start error y [mm]", aspect="equal",
         title="each trial's start error")
left.legend(loc="upper left", bbox_to_anchor=(1.0, 1.0), fontsize=8)
for values, label in ((x, "along x"), (y, "along y")):
    right.plot(*binned_rate(values), "o-", label=label)
right.set(xlabel="start error [mm]", ylabel="success rate", ylim=(-0.05, 1.05),
          title=f"success rate in bins of {len(x) // min(8, max(1, len(x) // 10))} trials")
right.legend(fontsize=8)
right.grid(alpha=0.3)
fig.suptitle(f"{summary['sweep']}: {summary['successes']}/{summary['trials']} succeeded")
fig.tight_layout()
fig.savefig(args.out, dpi=110)
print(f"wrote {args.out}")
