#!/usr/bin/env python3
"""Fits the polynomials and constants of specula's cos^n methods and writes
shading/cosn/cosn_coefficients.h.  Run with Debian's python3 (needs numpy):

    /usr/bin/python3 scripts/fit_cosn.py            # rewrites the header
    /usr/bin/python3 scripts/fit_cosn.py --check    # exit 1 if the header would change

Method: the Remez exchange algorithm for weighted minimax polynomials (E. Remez, 1934; see
e.g. J.-M. Muller, "Elementary Functions", 3rd ed. 2016, ch. 3).
 - log2: log2(m) = r * Q(r), r = m - 1, m in [sqrt(1/2), sqrt(2)); Q fitted in RELATIVE
   error, because the error of n*log2(x) is multiplied by n and only a relative error keeps
   the final error independent of n (see exp2_poly.h).
 - exp2: 2^f = P(f), f in [-1/2, 1/2], relative error.
 - exp2, constrained (the exp2-poly methods): P(f) = 1 + f R(f), so P(0) = 1 exactly and
   x = 1 gives exactly 1 with no select; fitted in WEIGHTED ABSOLUTE error W(f) |P(f) - 2^f|,
   W = 1 on [-1/2, 0] and 1/2 on (0, 1/2], because 2^t = 2^i P(f) with i = round(t) <= 0 sees
   f > 0 only with i <= -1 (see pow_exp2_log2_bound in shading/cosn/exp2_poly.cpp).
 - sg: the a(n) of exp2(a*(x - 1)) that minimises max |2^(a(x-1)) - x^n| over x in [0, 1],
   tabulated as a(n)/n at log-spaced n and interpolated linearly in log n.
Coefficients are rounded to float; the errors written are those of the rounded polynomials,
measured in double on a dense grid (the float evaluation error is checked exhaustively by
tests/test_cosn_polynomials.cpp against the bounds the C++ code adds on top).
Deterministic: same numpy, same output.
"""
import argparse
import os
import pathlib
import sys
import warnings

# numpy sends float64 exp2, log1p, expm1 and cos to Intel SVML on AVX-512 CPUs, whose last bits
# differ from glibc's; the ill-conditioned degree-7 exp2 fit then rounds to other floats, and
# the header would depend on the machine that ran the script. With AVX-512 dispatch off every
# x86-64 machine takes the same paths (AVX2 and baseline give identical output, checked).
# numpy warns where the machine has no AVX-512 to disable: that warning is expected.
os.environ.setdefault("NPY_DISABLE_CPU_FEATURES",
                      "AVX512F AVX512CD AVX512_KNL AVX512_KNM AVX512_SKX AVX512_CLX "
                      "AVX512_CNL AVX512_ICL")
with warnings.catch_warnings():
    warnings.simplefilter("ignore", RuntimeWarning)
    import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
HEADER = ROOT / "shading" / "cosn" / "cosn_coefficients.h"

LOG_LO, LOG_HI = np.sqrt(0.5) - 1.0, np.sqrt(2.0) - 1.0
EXP_LO, EXP_HI = -0.5, 0.5


def log2_ratio(r):
    """g(r) = log2(1 + r) / r, with its limit 1/ln 2 at r = 0."""
    r = np.asarray(r, dtype=np.float64)
    out = np.empty_like(r)
    small = np.abs(r) < 1e-8
    out[~small] = np.log1p(r[~small]) / r[~small] / np.log(2.0)
    out[small] = (1.0 - r[small] / 2.0) / np.log(2.0)
    return out


def remez(func, lo, hi, degree, iterations=40):
    """Minimax polynomial (coefficients c0..cd, low first) of func in relative error."""
    grid = np.linspace(lo, hi, 200001)
    k = np.arange(degree + 2)
    nodes = 0.5 * (lo + hi) - 0.5 * (hi - lo) * np.cos(np.pi * k / (degree + 1))
    coeffs = None
    for _ in range(iterations):
        f = func(nodes)
        a = np.vander(nodes, degree + 1, increasing=True)
        # p(x_i) - f(x_i) = (-1)^i E f(x_i)  (relative error equioscillates)
        a = np.hstack([a, (-(-1.0) ** k * f)[:, None]])
        sol = np.linalg.solve(a, f)
        coeffs = sol[:-1]
        err = np.polynomial.polynomial.polyval(grid, coeffs) / func(grid) - 1.0
        # New nodes: the extremum of each run of equal sign (keep degree+2 alternating).
        sign = np.sign(err)
        breaks = np.flatnonzero(np.diff(sign) != 0) + 1
        runs = np.split(np.arange(grid.size), breaks)
        ext = [run[np.argmax(np.abs(err[run]))] for run in runs]
        while len(ext) > degree + 2:  # drop the smallest end extremum
            if abs(err[ext[0]]) < abs(err[ext[-1]]):
                ext = ext[1:]
            else:
                ext = ext[:-1]
        if len(ext) < degree + 2:
            break
        nodes = grid[ext]
    return coeffs


def exp2_weight(f):
    """W(f) of the constrained exp2 fit: 1 for f <= 0, 1/2 for f > 0."""
    return np.where(f <= 0.0, 1.0, 0.5)


def exp2_ratio(f):
    """(2^f - 1) / f, with its limit ln 2 at f = 0."""
    f = np.asarray(f, dtype=np.float64)
    out = np.empty_like(f)
    small = np.abs(f) < 1e-9
    out[~small] = np.expm1(f[~small] * np.log(2.0)) / f[~small]
    out[small] = np.log(2.0) * (1.0 + f[small] * np.log(2.0) / 2.0)
    return out


def fit_exp2_constrained(degree, iterations=60):
    """P = 1 + f R(f) of the given degree minimising max W(f) |P(f) - 2^f| on [-1/2, 1/2]:
    R ~ exp2_ratio with weight |f| W(f) (weighted Remez on a grid that skips f = 0).
    Returns the float coefficients of P (low first) and the weighted error in exact arithmetic."""
    def weight(f):
        return np.abs(f) * exp2_weight(f)

    grid = np.linspace(EXP_LO, EXP_HI, 400001)
    grid = grid[grid != 0.0]
    d = degree - 1  # degree of R
    k = np.arange(d + 2)
    nodes = 0.5 * (EXP_LO + EXP_HI) - 0.5 * (EXP_HI - EXP_LO) * np.cos(np.pi * (k + 0.5) / (d + 2))
    coeffs = None
    for _ in range(iterations):
        f = exp2_ratio(nodes)
        a = np.vander(nodes, d + 1, increasing=True)
        # R(x_i) - g(x_i) = (-1)^i E / w(x_i)
        a = np.hstack([a, (-(-1.0) ** k / weight(nodes))[:, None]])
        coeffs = np.linalg.solve(a, f)[:-1]
        err = weight(grid) * (np.polynomial.polynomial.polyval(grid, coeffs) - exp2_ratio(grid))
        sign = np.sign(err)
        breaks = np.flatnonzero(np.diff(sign) != 0) + 1
        runs = np.split(np.arange(grid.size), breaks)
        ext = [run[np.argmax(np.abs(err[run]))] for run in runs]
        while len(ext) > d + 2:
            if abs(err[ext[0]]) < abs(err[ext[-1]]):
                ext = ext[1:]
            else:
                ext = ext[:-1]
        if len(ext) < d + 2:
            break
        nodes = grid[ext]
    c = np.concatenate([[1.0], coeffs]).astype(np.float32)
    x = np.linspace(EXP_LO, EXP_HI, 2000001)
    p = np.polynomial.polynomial.polyval(x, c.astype(np.float64))
    return c, float(np.max(exp2_weight(x) * np.abs(p - np.exp2(x))))


def rel_error(func, coeffs, lo, hi):
    x = np.linspace(lo, hi, 2000001)
    c = np.asarray(coeffs, dtype=np.float64)
    return float(np.max(np.abs(np.polynomial.polynomial.polyval(x, c) / func(x) - 1.0)))


def fit(func, lo, hi, degree):
    c = remez(func, lo, hi, degree).astype(np.float32)
    return c, rel_error(func, c, lo, hi)


def sg_best_a(n):
    """a minimising max_x |2^(a(x-1)) - x^n| on x in [0, 1] (golden section on a)."""
    u = np.concatenate([np.linspace(0.0, 1.0, 4001), 1.0 - np.logspace(-9, 0, 2001)])
    x = np.unique(np.clip(u, 0.0, 1.0))
    xn = x ** n

    def worst(a):
        return np.max(np.abs(np.exp2(a * (x - 1.0)) - xn))

    lo, hi = 0.3 * n / np.log(2.0), 2.0 * n / np.log(2.0) + 2.0
    g = 0.5 * (np.sqrt(5.0) - 1.0)
    c, d = hi - g * (hi - lo), lo + g * (hi - lo)
    wc, wd = worst(c), worst(d)
    for _ in range(80):
        if wc < wd:
            hi, d, wd = d, c, wc
            c = hi - g * (hi - lo)
            wc = worst(c)
        else:
            lo, c, wc = c, d, wd
            d = lo + g * (hi - lo)
            wd = worst(d)
    a = 0.5 * (lo + hi)
    return a, worst(a)


def hexf(v):
    """A float as an exact C hex literal without trailing zeros, e.g. 0x1.71b596p+0f."""
    mantissa, exponent = float(np.float32(v)).hex().split("p")
    if "." in mantissa:
        mantissa = mantissa.rstrip("0").rstrip(".")
    return f"{mantissa}p{exponent}f"


def generate():
    out = []
    out.append("// GENERATED by scripts/fit_cosn.py -- do not edit; rerun the script.\n")
    out.append("// Minimax (Remez) coefficients for the cos^n methods, rounded to float, lowest order\n")
    out.append("// first, and the max relative error of each rounded polynomial in exact arithmetic\n")
    out.append("// (dense grid of 2e6 points over the reduced range).\n")
    out.append("#pragma once\n\nnamespace specula::cosn::coefficients {\n\n")
    out.append("// log2(m) = r * Q(r), r = m - 1, m in [sqrt(1/2), sqrt(2)): relative error.\n")
    for deg in range(2, 10):
        c, e = fit(log2_ratio, LOG_LO, LOG_HI, deg)
        out.append(f"inline constexpr float kLog2Q{deg}[] = {{{', '.join(hexf(v) for v in c)}}};\n")
        out.append(f"inline constexpr double kLog2Q{deg}RelError = {e:.6e};\n")
    out.append("\n// 2^f = P(f), f in [-1/2, 1/2]: relative error.\n")
    for deg in range(2, 8):
        c, e = fit(np.exp2, EXP_LO, EXP_HI, deg)
        out.append(f"inline constexpr float kExp2P{deg}[] = {{{', '.join(hexf(v) for v in c)}}};\n")
        out.append(f"inline constexpr double kExp2P{deg}RelError = {e:.6e};\n")
    out.append("\n// 2^f = P(f) = 1 + f R(f), f in [-1/2, 1/2], P(0) = 1 exactly: weighted absolute error\n")
    out.append("// max W(f) |P(f) - 2^f|, W = 1 for f <= 0 and 1/2 for f > 0.\n")
    for deg in range(3, 6):
        c, e = fit_exp2_constrained(deg)
        out.append(f"inline constexpr float kExp2C{deg}[] = {{{', '.join(hexf(v) for v in c)}}};\n")
        out.append(f"inline constexpr double kExp2C{deg}WeightedError = {e:.6e};\n")
    out.append("\n// Spherical Gaussian exp2(a (x - 1)): best a(n)/n at n = 2^(kSgLog2NFirst + i * kSgLog2NStep),\n")
    out.append("// i = 0 .. kSgCount - 1 (n from 1/4 to 16384); linear in log2 n between entries.\n")
    first, step, count = -2.0, 0.25, 65
    ratios, errs = [], []
    for i in range(count):
        n = 2.0 ** (first + i * step)
        a, e = sg_best_a(n)
        ratios.append(a / n)
        errs.append(e)
    out.append(f"inline constexpr double kSgLog2NFirst = {first};\n")
    out.append(f"inline constexpr double kSgLog2NStep = {step};\n")
    out.append(f"inline constexpr int kSgCount = {count};\n")
    out.append(f"inline constexpr double kSgRatio[] = {{{', '.join(f'{r:.9g}' for r in ratios)}}};\n")
    out.append("// max abs error at each tabulated n, for the docs\n")
    out.append(f"inline constexpr double kSgError[] = {{{', '.join(f'{e:.3e}' for e in errs)}}};\n")
    out.append("\n}  // namespace specula::cosn::coefficients\n")
    return "".join(out)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the header is stale")
    args = parser.parse_args()
    text = generate()
    if args.check:
        if HEADER.read_text() != text:
            print(f"{HEADER} differs from what the script generates", file=sys.stderr)
            return 1
        print(f"{HEADER} is up to date")
        return 0
    tmp = HEADER.with_suffix(".h.tmp")
    tmp.write_text(text)
    tmp.replace(HEADER)
    print(f"wrote {HEADER}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
