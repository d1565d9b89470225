#!/usr/bin/python3
"""Charts of `specula profile`: reads profile.csv, writes into OUT_DIR
  frame_time_vs_n.png      median frame time against n (log), one line per cos^n method, with the
                           min..max spread as a band
  frame_time_vs_error.png  median frame time against the max 8-bit difference from exact pow,
                           one point per (method, n): colour by method, marker shape by n, each
                           method's points joined in order of n; the 1-level tolerance marked
  worst_error.png          (with --worst) the worst case's difference image DIFF_PNG (grey, one
                           8-bit level per grey step: max over R, G, B of |method - exact|) in a
                           stepped colour scale from 0 to TOP levels, with its colour bar,
                           naming METHOD and N
Usage: plot_profile.py profile.csv OUT_DIR [--worst DIFF_PNG METHOD N TOP]
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import BoundaryNorm, ListedColormap  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402

from plot_axes import plain_log_ticks  # noqa: E402

N_MARKERS = ["o", "s", "^", "D", "v", "P", "X", "*", "<", ">", "h", "p"]
MAX_STEPS = 16  # colour steps of the worst-error scale at most


def method_colours(methods):
    """Exact in black; the others in 20 distinct colours, the ten dark ones first."""
    cmap = plt.get_cmap("tab20")
    order = [cmap(2 * i) for i in range(10)] + [cmap(2 * i + 1) for i in range(10)]
    others = [m for m in methods if m != "exact"]
    colours = {m: order[i % 20] for i, m in enumerate(others)}
    colours["exact"] = "black"
    return colours


def time_axis(ax, times):
    """Frame times on a log axis when they span more than a factor of 10, else linear from 0."""
    if max(times) > 10 * min(times):
        ax.set_yscale("log")
        plain_log_ticks(ax.yaxis, min(times), max(times))
        return "log"
    ax.set_ylim(0, max(times) * 1.08)
    return "linear"


def time_vs_n(rows, methods, col, out):
    fig, ax = plt.subplots(figsize=(9, 5.5))
    for m in methods:
        pts = sorted((float(r["n"]), float(r["median_ms"]), float(r["min_ms"]), float(r["max_ms"]))
                     for r in rows if r["method"] == m)
        n = [p[0] for p in pts]
        ax.plot(n, [p[1] for p in pts], marker="o", ms=4, lw=2.5 if m == "exact" else 1.4,
                color=col[m], label=m)
        ax.fill_between(n, [p[2] for p in pts], [p[3] for p in pts], alpha=0.12, color=col[m])
    ns = [float(r["n"]) for r in rows]
    ax.set_xscale("log")
    plain_log_ticks(ax.xaxis, min(ns), max(ns))
    scale = time_axis(ax, [float(r["min_ms"]) for r in rows] + [float(r["max_ms"]) for r in rows])
    ax.set_xlabel("exponent n of every material (log scale)")
    ax.set_ylabel("frame time, ms (median; band: min..max; %s scale)" % scale)
    ax.set_title("The cost of n in whole frames, one line per cos^n method")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8, ncol=2, title="method", title_fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "frame_time_vs_n.png"), dpi=110)
    plt.close(fig)


def time_vs_error(rows, methods, col, out):
    ns = sorted({float(r["n"]) for r in rows})
    marker = {n: N_MARKERS[i % len(N_MARKERS)] for i, n in enumerate(ns)}
    fig, ax = plt.subplots(figsize=(9.5, 6))
    diffs = []
    for m in methods:
        pts = sorted((float(r["n"]), int(r["max_diff_levels"]), float(r["median_ms"]))
                     for r in rows if r["method"] == m)
        # Zero difference is drawn at 0.5 on the log axis (labelled "0").
        x = [max(p[1], 0.5) for p in pts]
        diffs += x
        ax.plot(x, [p[2] for p in pts], color=col[m], lw=1.2, alpha=0.7, zorder=2)
        for (n, _, t), xi in zip(pts, x):
            ax.scatter([xi], [t], marker=marker[n], s=46, color=col[m], edgecolors="black",
                       linewidths=0.5, zorder=3)
    ax.axvline(1.0, color="red", ls="--", lw=1)
    ax.set_xscale("log")
    top = max(diffs)
    ticks = [0.5] + [v for v in [1, 2, 5, 10, 20, 50, 100, 255] if v <= max(top * 1.5, 2)]
    ax.set_xticks(ticks)
    ax.set_xticklabels(["0"] + ["%g" % v for v in ticks[1:]])
    ax.minorticks_off()
    ax.set_xlim(0.4, max(top * 1.6, 2.5))
    scale = time_axis(ax, [float(r["median_ms"]) for r in rows])
    ax.set_xlabel("max 8-bit difference from the exact-pow frame, levels (log scale; 0 drawn at the left)")
    ax.set_ylabel("frame time, ms (median; %s scale)" % scale)
    ax.set_title("Frame time against image error: one point per (method, n), joined in order of n")
    ax.grid(True, which="major", alpha=0.3)
    by_method = [Line2D([], [], color=col[m], marker="o", lw=1.2, label=m) for m in methods]
    by_method.append(Line2D([], [], color="red", ls="--", lw=1, label="1 level (default tolerance)"))
    by_n = [Line2D([], [], color="gray", marker=marker[n], ls="", markeredgecolor="black",
                   markersize=7, label="n = %g" % n) for n in ns]
    first = ax.legend(handles=by_method, fontsize=8, title="colour: method", title_fontsize=8,
                      loc="upper left", bbox_to_anchor=(1.01, 1.0))
    ax.add_artist(first)
    ax.legend(handles=by_n, fontsize=8, title="marker: n", title_fontsize=8, loc="lower left",
              bbox_to_anchor=(1.01, 0.0))
    fig.tight_layout(rect=(0, 0, 0.8, 1))  # the legends right of the axes
    fig.savefig(os.path.join(out, "frame_time_vs_error.png"), dpi=110)
    plt.close(fig)


def worst_error(diff_png, method, n, top, out):
    """The worst case's difference image in a stepped colour scale, 0 .. top levels."""
    grey = mpimg.imread(diff_png)
    levels = np.rint((grey[:, :, 0] if grey.ndim == 3 else grey) * 255.0).astype(int)
    height, width = levels.shape
    top = max(1, int(math.ceil(top)))
    step = max(1, int(math.ceil(top / MAX_STEPS)))
    # Bins: exactly 0, then [1, 1 + step), [1 + step, 1 + 2 step), ... up to top.
    bounds = [-0.5, 0.5] + [0.5 + step * k for k in range(1, int(math.ceil(top / step)) + 1)]
    steps = len(bounds) - 2  # colours besides the one of 0, brightest at the top, none near black
    colours = ["black"] + [plt.get_cmap("inferno")(0.4 + 0.6 * (k + 1) / steps) for k in range(steps)]
    cmap = ListedColormap(colours)
    cmap.set_over("white")
    aspect = height / width
    fig_w = min(14.0, max(7.0, width / 100 + 2.5))
    fig, ax = plt.subplots(figsize=(fig_w, max(3.5, (fig_w - 2.2) * aspect + 1.2)))
    shown = ax.imshow(levels, cmap=cmap, norm=BoundaryNorm(bounds, cmap.N), interpolation="nearest")
    ax.set_xlabel("x, pixels")
    ax.set_ylabel("y, pixels")
    ax.set_title("Worst case: %s at n = %s against exact pow\n|%s - exact| per pixel, max over R, G, B "
                 "(max %d level%s; %d of %d pixels differ)"
                 % (method, n, method, levels.max(), "" if levels.max() == 1 else "s",
                    int(np.count_nonzero(levels)), levels.size),
                 fontsize=10)
    bar = fig.colorbar(shown, ax=ax, extend="max" if levels.max() > bounds[-1] else "neither",
                       fraction=0.046, pad=0.03)
    centres = [0] + [(bounds[k] + bounds[k + 1]) / 2 for k in range(1, len(bounds) - 1)]
    labels = ["0"] + ["%d" % (bounds[k] + 0.5) if step == 1 else
                      "%d-%d" % (bounds[k] + 0.5, bounds[k + 1] - 0.5) for k in range(1, len(bounds) - 1)]
    bar.set_ticks(centres)
    bar.set_ticklabels(labels)
    bar.set_label("8-bit levels, %d level%s per colour step%s" %
                  (step, "" if step == 1 else "s", "; white: above the scale" if levels.max() > bounds[-1] else ""))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "worst_error.png"), dpi=100)
    plt.close(fig)


def main():
    args = sys.argv[1:]
    if len(args) not in (2, 7) or (len(args) == 7 and args[2] != "--worst"):
        sys.exit(__doc__)
    path, out = args[0], args[1]
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    methods = []
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
    col = method_colours(methods)
    time_vs_n(rows, methods, col, out)
    time_vs_error(rows, methods, col, out)
    if len(args) == 7:
        worst_error(args[3], args[4], args[5], float(args[6]), out)


if __name__ == "__main__":
    main()
