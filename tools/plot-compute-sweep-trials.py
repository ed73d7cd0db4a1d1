#!/usr/bin/python3
"""Plots the Monte Carlo compute-scale sweep of the two-computer timing (docs/timing.md).

Usage: tools/plot-compute-sweep-trials.py OUT.png DIR_K1 DIR_K2 ...
Each DIR is a `boomerang trials` output folder (results.jsonl, summary.json) of one
run at one timing.compute_scale, named k<SCALE>. Debian's python3-matplotlib
(/usr/bin/python3).
"""
import json
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(folder):
    scale = float(re.search(r"k([0-9.]+)$", os.path.normpath(folder)).group(1))
    with open(os.path.join(folder, "results.jsonl")) as f:
        lines = [json.loads(line) for line in f if line.strip()]
    return scale, [line for line in lines if line.get("outcome") != "error"]


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    runs = sorted(load(d) for d in sys.argv[2:])
    fig, axes = plt.subplots(1, 3, figsize=(13, 4))
    panels = [
        ("home_error_m", "home error (m)"),
        ("frame_drop_rate", "frame drop rate"),
        ("vision_latency_median_ms", "vision latency, median (ms)"),
    ]
    for ax, (key, label) in zip(axes, panels):
        for scale, lines in runs:
            values = [line[key] for line in lines if key in line]
            ok = [line["success"] for line in lines if key in line]
            ax.scatter([scale] * len(values), values, s=12, alpha=0.6,
                       c=["tab:blue" if s else "tab:red" for s in ok])
        ax.set_xscale("log", base=2)
        ax.set_xticks([s for s, _ in runs])
        ax.set_xticklabels([f"{s:g}x" for s, _ in runs])
        ax.set_xlabel("compute scale (x jetson_tx2)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].axhline(5.0, color="tab:red", lw=0.8, ls="--", label="success radius 5 m")
    axes[0].legend(loc="upper left", fontsize=8)
    n = ", ".join(f"{s:g}x: {sum(l['success'] for l in ls)}/{len(ls)}" for s, ls in runs)
    fig.suptitle("trials_autzen.yaml on jetson_tx2 timing, 30 trials per scale (successes " + n + ")")
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=110)


if __name__ == "__main__":
    main()
