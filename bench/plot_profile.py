#!/usr/bin/python3
"""Charts of `specula profile`: reads profile.csv, writes into OUT_DIR
  frame_time_vs_n.png      median frame time against n (log), one line per cos^n method, with the
                           min..max spread as a band
  frame_time_vs_error.png  median frame time against the max 8-bit difference from exact pow,
                           one point per (method, n), the 1-level tolerance marked
Usage: plot_profile.py profile.csv OUT_DIR
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    path, out = sys.argv[1], sys.argv[2]
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    cmap = plt.get_cmap("tab20")

    fig, ax = plt.subplots(figsize=(9, 5.5))
    for i, m in enumerate(methods):
        pts = sorted((float(r["n"]), float(r["median_ms"]), float(r["min_ms"]), float(r["max_ms"]))
                     for r in rows if r["method"] == m)
        n = [p[0] for p in pts]
        style = dict(lw=2.5, color="black") if m == "exact" else dict(lw=1.3, color=cmap(i % 20))
        ax.plot(n, [p[1] for p in pts], marker="o", ms=3, label=m, **style)
        ax.fill_between(n, [p[2] for p in pts], [p[3] for p in pts], alpha=0.12,
                        color=style["color"])
    ax.set_xscale("log")
    ax.set_xlabel("exponent n (every material)")
    ax.set_ylabel("frame time, ms (median; band: min..max)")
    ax.set_title("The cost of n in whole frames")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "frame_time_vs_n.png"), dpi=110)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(9, 5.5))
    for i, m in enumerate(methods):
        pts = [(int(r["max_diff_levels"]), float(r["median_ms"]), float(r["n"]))
               for r in rows if r["method"] == m]
        # Zero difference is drawn at 0.5 on the log axis (labelled "0").
        x = [max(p[0], 0.5) for p in pts]
        color = "black" if m == "exact" else cmap(i % 20)
        ax.scatter(x, [p[1] for p in pts], s=18, color=color, label=m)
    ax.axvline(1.0, color="red", ls="--", lw=1, label="1 level (default tolerance)")
    ax.set_xscale("log")
    ax.set_xlabel("max 8-bit difference from exact pow (0 drawn at 0.5)")
    ax.set_ylabel("frame time, ms (median)")
    ax.set_title("Frame time against image error, one point per (method, n)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "frame_time_vs_error.png"), dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
