#!/usr/bin/python3
"""Charts and report.html of `specula cosn report`. Reads, in DIR, the CSVs the command wrote
(accuracy.csv, bench.csv, pow_peers_accuracy.csv, methods.csv) and the stability grid GRID_CSV
(method,n,x,abs_error), and writes into DIR:
  pareto_n<N>.png        cost against max abs error at n = N, one point per method and pow peer,
                         the Pareto front drawn (N in {1, 8, 32, 128, 1000} that were measured,
                         or every measured n when none was)
  cost_vs_n.png          ns per eight lanes against n: lobe / uniform inputs x IEEE / FTZ modes
  error_vs_n.png         max abs error against n, with the 1/255 and 1/1023 lines
  cosn-stability-M.png   the stability heatmap of method M (plot_stability.py)
  stability_summary.csv  per method: where on the grid the error exceeds 1/255
  report.html            all of it, with a text per method generated from the numbers
Usage: plot_cosn_report.py DIR GRID_CSV LANES MIN_TIME COMMAND
"""
import csv
import datetime
import html
import math
import os
import platform
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from plot_axes import plain_log_ticks  # noqa: E402
from plot_stability import heatmap  # noqa: E402

PARETO_N = [1, 8, 32, 128, 1000]
LEVEL8, LEVEL10 = 1 / 255, 1 / 1023
ZERO = 1e-9  # an error of exactly 0 is drawn here on log axes (said in the captions)
PEER_STYLE = dict(color="black", ls="--", lw=1.2)


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def fmt_n(n):
    return "%g" % n


def fmt_e(e):
    return "0" if e == 0 else "%.2g" % e


def ranges(ns, chosen):
    """The chosen n of the sorted list `ns` as runs of consecutive measured n: '[1, 32], 1000'."""
    runs, run = [], []
    for n in ns:
        if n in chosen:
            run.append(n)
        elif run:
            runs.append(run)
            run = []
    if run:
        runs.append(run)
    text = ", ".join(fmt_n(r[0]) if len(r) == 1 else "[%s, %s]" % (fmt_n(r[0]), fmt_n(r[-1]))
                     for r in runs)
    return ("n = " if len(runs) == 1 and len(runs[0]) == 1 else "n in ") + text


class Data:
    def __init__(self, folder, grid_path):
        self.accuracy = {(r["method"], float(r["n"])): r for r in read(os.path.join(folder, "accuracy.csv"))}
        bench = read(os.path.join(folder, "bench.csv"))
        self.methods = []
        for r in read(os.path.join(folder, "methods.csv")):
            self.methods.append(r["method"])
        self.info = {r["method"]: r for r in read(os.path.join(folder, "methods.csv"))}
        self.ns = sorted({n for (_, n) in self.accuracy})
        # ns[(who, n, input, mode)]: ns per eight lanes. A peer's time is its speed-up column
        # times the method's time (the bench CSV has one row per method), averaged over methods.
        self.cost = {}
        peer_sum = defaultdict(list)
        self.peers = [c[len("speedup_vs_"):] for c in bench[0].keys() if c.startswith("speedup_vs_")] if bench else []
        for r in bench:
            key = (float(r["n"]), r["input"], r["mode"])
            t = float(r["ns_per_8"])
            self.cost[(r["method"],) + key] = t
            for p in self.peers:
                peer_sum[(p,) + key].append(float(r["speedup_vs_" + p]) * t)
        for k, v in peer_sum.items():
            self.cost[k] = sum(v) / len(v)
        self.peer_error = {}
        self.peer_detail = {}
        for r in read(os.path.join(folder, "pow_peers_accuracy.csv")):
            self.peer_error[(r["peer"], float(r["n"]))] = float(r["max_abs_error"])
            self.peer_detail[r["peer"]] = r["detail"]
        self.grid = defaultdict(list)
        with open(grid_path, newline="") as f:
            for r in csv.DictReader(f):
                self.grid[r["method"]].append((float(r["n"]), float(r["x"]), float(r["abs_error"])))

    def error(self, who, n):
        if who in self.info:
            return float(self.accuracy[(who, n)]["max_abs_error"])
        return self.peer_error[(who, n)]

    def everyone(self):
        return self.methods + self.peers


def colours(names):
    cmap = plt.get_cmap("tab20")
    order = [cmap(2 * i) for i in range(10)] + [cmap(2 * i + 1) for i in range(10)]  # dark first
    return {m: order[i % 20] for i, m in enumerate(names)}


def place_labels(ax, points):
    """Labels beside points without overlapping each other: tries a few offsets per label."""
    fig = ax.figure
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    placed = []
    offsets = [(6, 4), (6, -10), (-6, 4), (-6, -10), (6, 14), (6, -20), (-6, 14), (-6, -20),
               (14, -3), (-14, -3), (6, 24), (6, -30)]
    for x, y, text, colour in sorted(points, key=lambda p: (p[1], p[0])):
        best = None
        for dx, dy in offsets:
            t = ax.annotate(text, (x, y), xytext=(dx, dy), textcoords="offset points", fontsize=7,
                            color=colour, ha="left" if dx > 0 else "right")
            box = t.get_window_extent(renderer).expanded(1.05, 1.15)
            if not any(box.overlaps(b) for b in placed):
                best = box
                break
            t.remove()
        if best is None:  # every offset collides: keep the first, with a leader line
            t = ax.annotate(text, (x, y), xytext=offsets[0], textcoords="offset points", fontsize=7,
                            color=colour, arrowprops=dict(arrowstyle="-", color=colour, lw=0.5))
            best = t.get_window_extent(renderer)
        placed.append(best)


def pareto_front(points):
    """Points (cost, error, name) that no other point beats in both cost and error."""
    front, best = [], math.inf
    for cost, err, name in sorted(points, key=lambda p: (p[0], p[1])):
        if err < best:
            front.append((cost, err, name))
            best = err
    return front


def pareto_chart(d, n, col, folder):
    pts = []
    for who in d.everyone():
        key = (who, n, "lobe", "ftz")
        if key in d.cost:
            pts.append((d.cost[key], d.error(who, n), who))
    front = pareto_front(pts)
    fig, ax = plt.subplots(figsize=(8.5, 5.5))
    labels = []
    for cost, err, who in pts:
        peer = who not in d.info
        ax.scatter([max(err, ZERO)], [cost], s=30 if peer else 22, marker="s" if peer else "o",
                   color="black" if peer else col[who], zorder=3)
        labels.append((max(err, ZERO), cost, who + (" (pow)" if peer else ""), "black" if peer else col[who]))
    fx = [max(e, ZERO) for _, e, _ in front]
    fy = [c for c, _, _ in front]
    ax.plot(fx, fy, color="tab:red", lw=1.2, alpha=0.6, drawstyle="steps-post", zorder=2,
            label="Pareto front (no point is both cheaper and more accurate)")
    ax.axvline(LEVEL8, color="gray", ls=":", lw=1, label="1/255")
    ax.axvline(LEVEL10, color="gray", ls="-.", lw=1, label="1/1023")
    ax.scatter([], [], marker="s", color="black", label="exact pow peers (library pow)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_ticks(ax.yaxis, min(p[0] for p in pts), max(p[0] for p in pts))
    ax.set_xlabel("max abs error over x in [0, 1] against double pow (log; 0 drawn at 1e-9)")
    ax.set_ylabel("cost, ns per eight lanes (log; lobe inputs, FTZ+DAZ)")
    ax.set_title("Cost against error at n = %s" % fmt_n(n))
    ax.grid(True, which="both", alpha=0.25)
    ax.margins(x=0.15, y=0.12)
    ax.legend(fontsize=7, loc="upper right")
    place_labels(ax, labels)
    fig.tight_layout()
    name = "pareto_n%s.png" % fmt_n(n)
    fig.savefig(os.path.join(folder, name), dpi=110)
    plt.close(fig)
    return name, {p[2] for p in front}


def cost_chart(d, col, folder):
    fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True, sharey=True)
    costs = list(d.cost.values())
    for row, inp in enumerate(["lobe", "uniform"]):
        for c, mode in enumerate(["ieee", "ftz"]):
            ax = axes[row][c]
            for who in d.everyone():
                pts = [(n, d.cost[(who, n, inp, mode)]) for n in d.ns if (who, n, inp, mode) in d.cost]
                if not pts:
                    continue
                peer = who not in d.info
                style = dict(PEER_STYLE, color=col[who]) if peer else dict(lw=1.2, color=col[who])
                ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="s" if peer else "o", ms=3,
                        label=who + (" (pow)" if peer else ""), **style)
            ax.set_xscale("log")
            ax.set_yscale("log")
            plain_log_ticks(ax.xaxis, min(d.ns), max(d.ns))
            plain_log_ticks(ax.yaxis, min(costs), max(costs))
            ax.grid(True, which="both", alpha=0.25)
            ax.set_title("%s inputs, %s" % (inp, "IEEE" if mode == "ieee" else "FTZ+DAZ"), fontsize=10)
            if row == 1:
                ax.set_xlabel("exponent n (log)")
            if c == 0:
                ax.set_ylabel("ns per eight lanes (log)")
    handles, names = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, names, loc="center right", fontsize=8)
    fig.suptitle("Cost against n (lobe: x with x^n in [1e-3, 1]; uniform: x in [0, 1], "
                 "where library pows meet subnormal results)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.86, 0.96))
    fig.savefig(os.path.join(folder, "cost_vs_n.png"), dpi=100)
    plt.close(fig)


def error_chart(d, col, folder):
    fig, ax = plt.subplots(figsize=(11, 6))
    for who in d.everyone():
        peer = who not in d.info
        errs = [max(d.error(who, n), ZERO) for n in d.ns]
        style = dict(PEER_STYLE, color=col[who]) if peer else dict(lw=1.3, color=col[who])
        ax.plot(d.ns, errs, marker="s" if peer else "o", ms=3, label=who + (" (pow)" if peer else ""), **style)
    ax.axhline(LEVEL8, color="red", ls=":", lw=1.2, label="1/255 (one 8-bit level)")
    ax.axhline(LEVEL10, color="darkorange", ls="-.", lw=1.2, label="1/1023 (one 10-bit level)")
    ax.set_xscale("log")
    ax.set_yscale("log")
    plain_log_ticks(ax.xaxis, min(d.ns), max(d.ns))
    ax.set_xlabel("exponent n (log)")
    ax.set_ylabel("max abs error over x in [0, 1] (log; 0 drawn at 1e-9)")
    ax.set_title("Error against n, against double pow with the cosn rule (IEEE mode)")
    ax.grid(True, which="both", alpha=0.25)
    ax.legend(fontsize=8, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(os.path.join(folder, "error_vs_n.png"), dpi=100)
    plt.close(fig)


def stability_summary(d, folder):
    rows = {}
    for m in d.methods:
        cells = d.grid.get(m, [])
        bad = [(n, x, e) for n, x, e in cells if e > LEVEL8]
        rows[m] = dict(method=m, cells=len(cells), cells_over_1_255=len(bad),
                       max_error=max((e for _, _, e in cells), default=0.0),
                       n_min=min((b[0] for b in bad), default=""), n_max=max((b[0] for b in bad), default=""),
                       x_min=min((b[1] for b in bad), default=""), x_max=max((b[1] for b in bad), default=""))
    with open(os.path.join(folder, "stability_summary.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["method", "cells", "cells_over_1_255", "max_error", "n_min",
                                          "n_max", "x_min", "x_max"])
        w.writeheader()
        for m in d.methods:
            w.writerow(rows[m])
    return rows


def method_text(d, m, on_front, pareto_ns, stab):
    """Sentences about method m, each computed from the measurements."""
    errs = {n: d.error(m, n) for n in d.ns}
    good = {n for n, e in errs.items() if e <= LEVEL10}
    mid = {n for n, e in errs.items() if LEVEL10 < e <= LEVEL8}
    bad = {n for n, e in errs.items() if e > LEVEL8}
    out = []
    if good:
        out.append("Max abs error &le; 1/1023 for %s." % ranges(d.ns, good))
    if mid:
        out.append("Between 1/1023 and 1/255 for %s." % ranges(d.ns, mid))
    if bad:
        out.append("<b>Exceeds 1/255</b> for %s." % ranges(d.ns, bad))
    worst_n = max(d.ns, key=lambda n: errs[n])
    acc = d.accuracy[(m, worst_n)]
    out.append("Largest measured error %s at n = %s (x = %.6g); smallest %s." %
               (fmt_e(errs[worst_n]), fmt_n(worst_n), float(acc["x_at_max"]), fmt_e(min(errs.values()))))
    bounds = {n: float(d.accuracy[(m, n)]["bound"]) for n in d.ns}
    exceeded = [n for n in d.ns if errs[n] > bounds[n]]
    out.append("prepare(n) bound (%s): %s..%s over the measured n%s." %
               (acc["bound_kind"], fmt_e(min(bounds.values())), fmt_e(max(bounds.values())),
                "; <b>the measured error exceeds it at %s</b>" % ranges(d.ns, set(exceeded)) if exceeded
                else ", never below the measured error"))
    if stab["cells"]:
        if stab["cells_over_1_255"]:
            out.append("Stability grid (n 0.25..10000, x dense near 0 and 1): error &gt; 1/255 in %d of %d "
                       "cells (%.1f%%), for n in [%.3g, %.3g] and x in [%.3g, %.7g]; worst %s." %
                       (stab["cells_over_1_255"], stab["cells"], 100.0 * stab["cells_over_1_255"] / stab["cells"],
                        stab["n_min"], stab["n_max"], stab["x_min"], stab["x_max"], fmt_e(stab["max_error"])))
        else:
            out.append("Stability grid (n 0.25..10000): error &le; 1/255 in every cell (worst %s)." %
                       fmt_e(stab["max_error"]))
    costs = []
    for inp, mode in [("lobe", "ftz"), ("lobe", "ieee"), ("uniform", "ieee")]:
        ts = [d.cost[(m, n, inp, mode)] for n in d.ns if (m, n, inp, mode) in d.cost]
        if ts:
            costs.append("%.3g..%.3g (%s, %s)" % (min(ts), max(ts), inp, "FTZ" if mode == "ftz" else "IEEE"))
    if costs:
        out.append("Cost, ns per eight lanes over the measured n: %s." % "; ".join(costs))
    ref = next((p for p in ["sleef-u10", "mvec", "powf"] if p in d.peers), None)
    if ref:
        sp = [d.cost[(ref, n, "lobe", "ftz")] / d.cost[(m, n, "lobe", "ftz")] for n in d.ns
              if (m, n, "lobe", "ftz") in d.cost]
        if sp:
            out.append("Speed-up over %s (its ns / this ns, lobe, FTZ): %.2g..%.2gx." % (ref, min(sp), max(sp)))
    yes = [n for n in pareto_ns if m in on_front[n]]
    no = [n for n in pareto_ns if m not in on_front[n]]
    if yes and not no:
        out.append("On the Pareto front at every charted n (%s)." % ", ".join(map(fmt_n, yes)))
    elif yes:
        out.append("On the Pareto front at n = %s; not at n = %s." % (", ".join(map(fmt_n, yes)), ", ".join(map(fmt_n, no))))
    else:
        out.append("Not on the Pareto front at any charted n (%s)." % ", ".join(map(fmt_n, no)))
    return out


def machine():
    model = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    load = "%.2f %.2f %.2f" % os.getloadavg() if hasattr(os, "getloadavg") else "?"
    return "%s, %d logical CPUs, load average %s (1/5/15 min) when the charts were drawn" % (
        model, os.cpu_count() or 0, load)


def write_html(d, folder, lanes, min_time, command, pareto, texts, stab):
    e = html.escape
    now = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    parts = ["""<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>specula cos^n report</title>
<style>
body { font-family: sans-serif; max-width: 1250px; margin: 1em auto; padding: 0 1em; color: #222; }
img { max-width: 100%%; border: 1px solid #ddd; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 2px 6px; text-align: right; }
td:first-child, th:first-child { text-align: left; }
.method { margin: 1em 0; padding: 0.5em 1em; background: #f6f6f6; display: flex; flex-wrap: wrap; gap: 1em; }
.method .text { flex: 1 1 380px; }
.heat { flex: 0 1 620px; text-align: center; font-size: 0.85em; }
code { background: #eee; padding: 0 3px; }
</style></head><body>
<h1>specula: the cos^n method library</h1>
<p>Measured %s on %s; %s lanes, one thread. Command: <code>%s</code>
(Google Benchmark min time %s s per entry). Errors are max abs errors over x in [0, 1]
(2<sup>20</sup>+1 uniform points plus every float in [0.99, 1)) against double <code>std::pow</code>
with the cosn rule, in IEEE mode; costs are ns per eight lanes, 1024 inputs per iteration in L1
(our methods through the span entry, one call for all 1024 values, the <code>ns_per_8</code> column
of bench.csv; the pow peers as a loop of eight-lane calls, which is their API).
Timings on a shared machine vary by tens of percent between runs; compare within one report.</p>
<p>Data: <a href="accuracy.csv">accuracy.csv</a>, <a href="bench.csv">bench.csv</a>,
<a href="pow_peers_accuracy.csv">pow_peers_accuracy.csv</a>, <a href="methods.csv">methods.csv</a>,
<a href="stability_summary.csv">stability_summary.csv</a>, the printed tables
<a href="measurements.txt">measurements.txt</a>. The full stability grid:
<code>specula cosn stability --csv FILE</code>.</p>
""" % (e(now), e(machine()), e(lanes), e(command), e(min_time))]
    parts.append("<h2>Pow peers (exact library pows)</h2><table><tr><th>peer</th><th>what it calls</th>"
                 "<th>max abs error, measured n</th></tr>")
    for p in d.peers:
        errs = [d.peer_error[(p, n)] for n in d.ns if (p, n) in d.peer_error]
        parts.append("<tr><td>%s</td><td>%s</td><td>%s..%s</td></tr>" % (
            e(p), e(d.peer_detail.get(p, "")), fmt_e(min(errs)), fmt_e(max(errs))) if errs else "")
    parts.append("</table><p>Peers compute plain powf (no cosn rule, no flush of tiny results); their "
                 "error is measured over the same x except x = 0. Their cost comes from the speed-up "
                 "columns of bench.csv.</p>")
    parts.append("<h2>Cost against error (Pareto fronts)</h2><p>One point per method (circles) and per "
                 "pow peer (squares); the red steps join the points that no other is both cheaper and "
                 "more accurate than. Cost: lobe inputs, FTZ+DAZ (the renderer's mode).</p>")
    for n, (name, _) in pareto.items():
        parts.append('<p><img src="%s" alt="cost against error at n = %s"></p>' % (e(name), fmt_n(n)))
    parts.append('<h2>Cost against n</h2><p><img src="cost_vs_n.png" alt="cost against n"></p>')
    parts.append('<h2>Error against n</h2><p><img src="error_vs_n.png" alt="error against n"></p>')
    parts.append("<h2>Summary</h2><table><tr><th>method</th><th>max abs error (min..max over n)</th>"
                 "<th>ns/8 lobe FTZ (min..max)</th><th>on the Pareto front at n</th></tr>")
    for m in d.methods:
        errs = [d.error(m, n) for n in d.ns]
        ts = [d.cost[(m, n, "lobe", "ftz")] for n in d.ns if (m, n, "lobe", "ftz") in d.cost]
        front = [fmt_n(n) for n in pareto if m in pareto[n][1]]
        parts.append("<tr><td>%s</td><td>%s..%s</td><td>%s</td><td>%s</td></tr>" % (
            e(m), fmt_e(min(errs)), fmt_e(max(errs)),
            "%.3g..%.3g" % (min(ts), max(ts)) if ts else "", ", ".join(front) or "none"))
    parts.append("</table>")
    parts.append("<h2>Methods</h2><p>Each text is generated from the measurements above. Beside it, the "
                 "method's stability heatmap: the error over the (n, x) grid of <code>cosn stability</code>, "
                 "blue where it is &le; 1/255, red to yellow above, the failure region outlined.</p>")
    for m in d.methods:
        info = d.info[m]
        parts.append('<div class="method" id="method-%s"><div class="text"><h3>%s</h3><p><code>%s</code> '
                     '&mdash; %s</p><ul>%s</ul></div>'
                     % (e(m), e(m), e(info["formula"]), e(info["source"]),
                        "".join("<li>%s</li>" % t for t in texts[m])))
        parts.append('<div class="heat"><img src="cosn-stability-%s.png" alt="stability of %s"><br>'
                     '%d cells &gt; 1/255</div></div>' % (e(m), e(m), stab[m]["cells_over_1_255"]))
    parts.append("</body></html>\n")
    with open(os.path.join(folder, "report.html"), "w") as f:
        f.write("\n".join(parts))


def main():
    if len(sys.argv) != 6:
        sys.exit(__doc__)
    folder, grid, lanes, min_time, command = sys.argv[1:]
    d = Data(folder, grid)
    col = colours(d.everyone())
    for p in d.peers:
        col[p] = ["black", "dimgray", "gray", "darkgray", "silver"][d.peers.index(p) % 5]
    pareto_ns = [n for n in d.ns if n in PARETO_N] or d.ns
    pareto = {n: pareto_chart(d, n, col, folder) for n in pareto_ns}
    cost_chart(d, col, folder)
    error_chart(d, col, folder)
    stab = stability_summary(d, folder)
    for m in d.methods:
        heatmap(m, d.grid[m], os.path.join(folder, "cosn-stability-%s.png" % m))
    on_front = {n: pareto[n][1] for n in pareto}
    texts = {m: method_text(d, m, on_front, pareto_ns, stab[m]) for m in d.methods}
    write_html(d, folder, lanes, min_time, command, pareto, texts, stab)


if __name__ == "__main__":
    main()
