#!/usr/bin/env python3
"""Writes the README's cos^n accuracy table from the committed measurements.

The one source of the figures is docs/data/cosn_accuracy.csv, the output of
`specula cosn accuracy --csv FILE` (columns method, n, max_abs_error, mean_abs_error, x_at_max,
bound, bound_kind). This script replaces the lines between
    <!-- cosn-accuracy-table:begin -->  and  <!-- cosn-accuracy-table:end -->
in README.md with a Markdown table: per method, its bound kind, its max abs error at the
exponents of COLUMNS, and its largest bound for n in [1, 1000].

    scripts/cosn_tables.py            rewrite README.md
    scripts/cosn_tables.py --check    exit 1 (printing a diff) if README.md differs from what it
                                      would write; a ctest test runs this
Standard library only.
"""
import argparse
import csv
import difflib
import os
import sys

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
BEGIN = "<!-- cosn-accuracy-table:begin -->"
END = "<!-- cosn-accuracy-table:end -->"
COLUMNS = [0.5, 1, 2, 5, 8, 32, 128, 512, 1000]


def fmt(v):
    """An error or bound in two significant digits: 0, 0.37, 6.0e-8."""
    if v == 0:
        return "0"
    if v >= 0.095:
        return "%.2f" % v
    mantissa, exponent = ("%.1e" % v).split("e")
    return "%se%d" % (mantissa, int(exponent))


def fmt_n(n):
    return "%g" % n


def table(rows):
    methods = []  # in the CSV's order (the registry's)
    by_key = {}
    for r in rows:
        if r["method"] not in methods:
            methods.append(r["method"])
        by_key[(r["method"], float(r["n"]))] = r
    head = ["method", "bound kind"] + ["n=" + fmt_n(n) for n in COLUMNS] + ["bound, n in [1, 1000]"]
    lines = ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for m in methods:
        cells = [m]
        kinds = {r["bound_kind"] for (name, _), r in by_key.items() if name == m}
        if len(kinds) != 1:
            sys.exit("cosn_tables.py: method %s has bound kinds %s" % (m, sorted(kinds)))
        cells.append(kinds.pop())
        for n in COLUMNS:
            r = by_key.get((m, float(n)))
            if r is None:
                sys.exit("cosn_tables.py: no row for %s at n = %s" % (m, fmt_n(n)))
            cells.append(fmt(float(r["max_abs_error"])))
        bounds = [(float(r["bound"]), n) for (name, n), r in by_key.items() if name == m and 1 <= n <= 1000]
        if not bounds:
            sys.exit("cosn_tables.py: no row for %s with n in [1, 1000]" % m)
        bound, at = max(bounds)
        low = min(b for b, _ in bounds)
        cells.append(fmt(bound) + ("" if bound <= 1.1 * low else " (n=%s)" % fmt_n(at)))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def render(readme_text, rows):
    lines = readme_text.split("\n")
    try:
        b, e = lines.index(BEGIN), lines.index(END)
    except ValueError:
        sys.exit("cosn_tables.py: README lacks the markers %s ... %s" % (BEGIN, END))
    if e < b:
        sys.exit("cosn_tables.py: README's end marker comes before its begin marker")
    return "\n".join(lines[: b + 1] + table(rows) + lines[e:])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csv", default=os.path.join(ROOT, "docs", "data", "cosn_accuracy.csv"))
    ap.add_argument("--readme", default=os.path.join(ROOT, "README.md"))
    ap.add_argument("--check", action="store_true", help="only compare; exit 1 when README differs")
    a = ap.parse_args()
    with open(a.csv, newline="") as f:
        rows = list(csv.DictReader(f))
    with open(a.readme) as f:
        old = f.read()
    new = render(old, rows)
    if a.check:
        if new != old:
            sys.stdout.writelines(difflib.unified_diff(
                old.splitlines(True), new.splitlines(True), a.readme, "generated from " + a.csv))
            print("\nREADME's cos^n table differs from %s: run scripts/cosn_tables.py" % a.csv)
            return 1
        return 0
    if new != old:
        tmp = a.readme + ".tmp"
        with open(tmp, "w") as f:
            f.write(new)
        os.replace(tmp, a.readme)
    return 0


if __name__ == "__main__":
    sys.exit(main())
