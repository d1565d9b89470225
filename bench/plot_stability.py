#!/usr/bin/python3
"""Stability heatmaps of `specula cosn stability --out DIR`: reads the grid CSV the command wrote
(method,n,x,abs_error: for each n, x from near 1 down to near 0) and writes, into OUT_DIR, one
chart per method, cosn-stability-METHOD.png: the error over (n, x), n to the right on a log
scale, x = 1 at the top and 0 at the bottom (log steps toward 1 above x = 1/2, toward 0 below),
a colour bar with 1/1023 and 1/255 marked, and the failure region (error > 1/255) outlined.
`specula cosn report` draws its heatmaps with heatmap() too.
Usage: plot_stability.py GRID_CSV OUT_DIR
"""
import csv
import math
import os
import sys
from collections import OrderedDict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import ListedColormap, LogNorm  # noqa: E402
from matplotlib.ticker import FixedLocator, NullFormatter  # noqa: E402

LEVEL8, LEVEL10 = 1 / 255, 1 / 1023
FLOOR = 1e-8  # errors below (exact zeros included) share the darkest colour
LOG2 = math.log10(2)


def read_grid(path):
    """{method: [(n, x, error), ...]} in file order."""
    grid = OrderedDict()
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            grid.setdefault(r["method"], []).append((float(r["n"]), float(r["x"]), float(r["abs_error"])))
    return grid


def x_position(x):
    """Height of x on the chart: 0 at x = 1/2, log10 of the distance to 1 above (x = 1 - 1e-6 at
    6 - log10 2), minus log10 of the distance to 0 below (x = 1e-6 at -(6 - log10 2))."""
    return -math.log10(1.0 - x) - LOG2 if x >= 0.5 else math.log10(x) + LOG2


def edges(centres):
    """Cell edges around sorted cell centres: midpoints, the ends half a step out."""
    c = np.asarray(centres, dtype=float)
    mid = (c[1:] + c[:-1]) / 2
    return np.concatenate([[c[0] - (mid[0] - c[0])], mid, [c[-1] + (c[-1] - mid[-1])]])


def colour_map():
    """Blues for error <= 1/255 (darker = smaller), red to yellow above (yellow = 1), on a log
    scale from FLOOR to 1: the 1/255 boundary is where the colours change family."""
    split = (math.log10(LEVEL8) - math.log10(FLOOR)) / -math.log10(FLOOR)
    t = (np.arange(512) + 0.5) / 512
    blues = plt.get_cmap("Blues")(0.98 - 0.6 * np.clip(t / split, 0, 1))
    hot = plt.get_cmap("autumn")(np.clip((t - split) / (1 - split), 0, 1))
    cmap = ListedColormap(np.where((t <= split)[:, None], blues, hot))
    cmap.set_under(blues[0])
    return cmap


def power_label(e):
    return "$10^{%d}$" % e


def heatmap(method, cells, path, dpi=110):
    """Draws the grid `cells` [(n, x, error)] of `method` into the PNG `path` (written to a
    temporary name and renamed, so no partial file is left)."""
    ns = sorted({n for n, _, _ in cells})
    xs = sorted({x for _, x, _ in cells}, key=x_position)
    col = {n: i for i, n in enumerate(ns)}
    row = {x: i for i, x in enumerate(xs)}
    err = np.full((len(xs), len(ns)), np.nan)
    for n, x, e in cells:
        err[row[x], col[n]] = e
    bad = sum(e > LEVEL8 for _, _, e in cells)  # over every cell written, as the printed table counts
    ys = [x_position(x) for x in xs]
    n_edges = np.exp(edges(np.log(ns)))

    fig, ax = plt.subplots(figsize=(7.6, 5.4))
    mesh = ax.pcolormesh(n_edges, edges(ys), np.maximum(err, FLOOR * 0.5), cmap=colour_map(),
                         norm=LogNorm(FLOOR, 1.0), shading="flat", rasterized=True)
    if 0 < bad < len(cells):
        ax.contour(ns, ys, (err > LEVEL8).astype(float), levels=[0.5], colors="black", linewidths=1.3)
    ax.set_xscale("log")
    ax.set_xlim(n_edges[0], n_edges[-1])
    ax.set_xlabel("exponent n (log scale)")
    ax.set_xticks([0.25, 1, 10, 100, 1000, 10000])
    ax.set_xticklabels(["0.25", "1", "10", "100", "1000", "10000"])

    near_one = [1, 3, 5, 7]  # x = 1 - 10^-k above the middle, x = 10^-k below
    near_zero = [1, 3, 5, 7, 9]
    ticks = [(x_position(1 - 10.0 ** -k), "1 $-$ " + power_label(-k)) for k in reversed(near_one)]
    ticks[-1] = (x_position(0.9), "0.9")
    ticks += [(0.0, "0.5")]
    ticks += [(x_position(10.0 ** -k), power_label(-k) if k > 1 else "0.1") for k in near_zero]
    ax.yaxis.set_major_locator(FixedLocator([t for t, _ in ticks]))
    ax.set_yticklabels([label for _, label in ticks])
    minor = [x_position(1 - 10.0 ** -k) for k in range(1, 8)] + [x_position(10.0 ** -k) for k in range(1, 10)]
    ax.yaxis.set_minor_locator(FixedLocator(minor))
    ax.yaxis.set_minor_formatter(NullFormatter())
    ax.set_ylim(edges(ys)[0], edges(ys)[-1])
    ax.set_ylabel("x (log steps toward 1 above 0.5, toward 0 below)")
    ax.axhline(0.0, color="white", lw=0.6, alpha=0.6)

    worst = max(e for _, _, e in cells)
    if bad:
        what = "error > 1/255 (outlined) in %d of %d cells, worst %.2g" % (bad, len(cells), worst)
    else:
        what = "error <= 1/255 in every cell, worst %.2g" % worst
    ax.set_title("Stability of %s: |cosn(x, n) - x^n| over (n, x)\n%s" % (method, what), fontsize=10)

    bar = fig.colorbar(mesh, ax=ax, extend="min", pad=0.02)
    bar.set_label("abs error against double pow (log; below $10^{-8}$ drawn as $10^{-8}$)")
    bar.set_ticks([1e-8, 1e-7, 1e-6, 1e-5, 1e-4, LEVEL10, LEVEL8, 1e-1, 1])
    bar.set_ticklabels([power_label(e) for e in range(-8, -3)] + ["1/1023", "1/255", "0.1", "1"])
    bar.ax.minorticks_off()
    for level, style in [(LEVEL10, "--"), (LEVEL8, "-")]:
        bar.ax.axhline(level, color="black", lw=1.2, ls=style)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=dpi)
    plt.close(fig)
    os.replace(tmp, path)


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    grid, out = sys.argv[1], sys.argv[2]
    for method, cells in read_grid(grid).items():
        heatmap(method, cells, os.path.join(out, "cosn-stability-%s.png" % method))


if __name__ == "__main__":
    main()
