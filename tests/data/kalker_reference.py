"""Reference values for tests/kalker_reference.rs:

1. table_method_matches_scipy_reimplementation: the library's Table method
   (src/kalker.rs, `kalker_coefficients`) re-implemented with scipy, to
   check the implementation (not the physics): for each of the 12 columns
   (c11..c33 x nu = 0, 1/4, 1/2) a natural cubic spline
   (scipy.interpolate.CubicSpline, bc_type="natural") of ln c against
   s = ln(b/a) through the 19 rows; in nu the quadratic through
   c (1 - nu) at nu = 0, 1/4, 1/2, divided by (1 - nu); outside
   0.1 <= b/a <= 10 Kalker's slender-ellipse asymptote A(g) times
   1 + alpha u + beta u^2, u = g/0.1, with alpha, beta matching value and
   slope d ln c / d ln g of the table at g = 0.1 (the asymptote's slope by
   a central difference with step 1e-6). Compared to 1e-8 relative in the
   test.
2. closed_form_matches_quadrature_of_seed_003: seed 003's closed forms
   (after its eq. 11) with the integrals B, C, D (Jahnke & Emde) by
   scipy.integrate.quad (epsabs 1e-16, epsrel 1e-14), e = a/b:
   B = int cos^2/Delta, D = int sin^2/Delta, C = int sin^2 cos^2/Delta^3,
   Delta^2 = cos^2 + e^2 sin^2, over 0..pi/2;
   c11 = pi/(B - nu (D - C)), c22 = pi/(B - nu e^2 C), c23 = c22 sqrt(e)/3,
   and c33 by the seed's unsimplified formula with its L(e) (for nu = 0,
   where it is 0/0, its limit pi^2/(16 e)). Compared to 1e-10 relative.

The table values are read from src/kalker.rs (this checks the
interpolation; the table itself is checked against an independent
transcription in tests/kalker_table_e3.rs).

Run: python3 tests/data/kalker_reference.py
It prints both tables and checks the numbers pasted in
tests/kalker_reference.rs to the test's tolerances.
"""
import math
import os
import re

import numpy as np
from scipy.integrate import quad
from scipy.interpolate import CubicSpline

HERE = os.path.dirname(os.path.abspath(__file__))
PI = math.pi


def library_table():
    """Rows (b/a, [[c11 x3], [c22 x3], [c23 x3], [c33 x3]]) in increasing b/a."""
    src = open(os.path.join(HERE, "..", "..", "src", "kalker.rs")).read()

    def block(name):
        body = src[src.index(f"pub const {name}"):]
        body = body[:body.index("];")]
        rows = []
        for m in re.finditer(r"row\(\s*([0-9.]+),((?:\s*\[[^\]]*\],?){4})\s*\)", body):
            cols = [[float(v) for v in c.split(",")] for c in re.findall(r"\[([^\]]*)\]", m.group(2))]
            rows.append((float(m.group(1)), cols))
        assert len(rows) == 10, name
        return rows

    ab = block("TABLE_A_OVER_B")  # g = a/b, 0.1 .. 1
    ba = block("TABLE_B_OVER_A")  # g = b/a, 1 .. 0.1
    rows = [(g, c) for g, c in reversed(ba)]  # b/a = 0.1 .. 1
    rows += [(1.0 / g, c) for g, c in reversed(ab[:-1])]  # b/a = 1/0.9 .. 10
    return rows


def asymptote(k, long_rolling, g, nu):
    if long_rolling:
        L = math.log(16.0 / g**2)
        if k == 0:
            return 2 * PI / ((L - 2 * nu) * g) * (1 + (3 - math.log(4)) / (L - 2 * nu))
        if k == 1:
            d = (1 - nu) * L + 2 * nu
            return 2 * PI / (d * g) * (1 + (1 - nu) * (3 - math.log(4)) / d)
        if k == 2:
            return 2 * PI / (3 * g**1.5 * ((1 - nu) * L - 2 + 4 * nu))
        return PI / 4 * (1 - nu * (L - 2) / ((1 - nu) * L - 2 + 4 * nu))
    if k == 0:
        return PI**2 / (4 * (1 - nu))
    if k == 1:
        return PI**2 / 4
    if k == 2:
        return PI * math.sqrt(g) / (3 * (1 - nu)) * (1 + nu * (math.log(16 / g) - 5))
    return PI**2 / (16 * (1 - nu) * g)


ROWS = library_table()
S = np.log([r[0] for r in ROWS])
SPL = [[CubicSpline(S, np.log([r[1][k][j] for r in ROWS]), bc_type="natural") for j in range(3)]
       for k in range(4)]


def combine_nu(nu, v):
    l0 = (nu - 0.25) * (nu - 0.5) * 8
    l1 = -nu * (nu - 0.5) * 16
    l2 = nu * (nu - 0.25) * 8
    return (l0 * v[0] + l1 * 0.75 * v[1] + l2 * 0.5 * v[2]) / (1 - nu)


def table_method(ba, nu):
    out = []
    for k in range(4):
        if 0.1 <= ba <= 10:
            out.append(combine_nu(nu, [math.exp(SPL[k][j](math.log(ba))) for j in range(3)]))
            continue
        long_rolling = ba < 0.1
        g = ba if long_rolling else 1 / ba
        edge = 0.1 if long_rolling else 10.0
        s = math.log(edge)
        vals = [math.exp(SPL[k][j](s)) for j in range(3)]
        ders = [vals[j] * SPL[k][j](s, 1) for j in range(3)]
        c_edge = combine_nu(nu, vals)
        slope_t = (1 if long_rolling else -1) * combine_nu(nu, ders) / c_edge
        h = 1e-6
        slope_a = (math.log(asymptote(k, long_rolling, 0.1 * math.exp(h), nu))
                   - math.log(asymptote(k, long_rolling, 0.1 * math.exp(-h), nu))) / (2 * h)
        r1 = c_edge / asymptote(k, long_rolling, 0.1, nu)
        beta = r1 * (slope_t - slope_a) - (r1 - 1)
        alpha = (r1 - 1) - beta
        u = g / 0.1
        out.append(asymptote(k, long_rolling, g, nu) * (1 + alpha * u + beta * u * u))
    return out


def bcd(e):
    q = lambda f: quad(f, 0, PI / 2, epsabs=1e-16, epsrel=1e-14, limit=200)[0]
    delta = lambda t: math.sqrt(math.cos(t) ** 2 + e * e * math.sin(t) ** 2)
    B = q(lambda t: math.cos(t) ** 2 / delta(t))
    D = q(lambda t: math.sin(t) ** 2 / delta(t))
    C = q(lambda t: math.sin(t) ** 2 * math.cos(t) ** 2 / delta(t) ** 3)
    return B, C, D


def closed_form(ba, nu):
    e = 1 / ba
    B, C, D = bcd(e)
    c11 = PI / (B - nu * (D - C))
    c22 = PI / (B - nu * e * e * C)
    c23 = c22 * math.sqrt(e) / 3
    if nu == 0:
        c33 = PI**2 / (16 * e)
    else:
        L = ((2 - 4 * nu) * PI - 8 * (1 - 3 * nu) * (1 - nu) * e) / (
            PI * (1 - nu) - 4 * (1 - nu) * (1 - 2 * nu) * e)
        c33 = PI / 4 * (1 - nu * (L - 2) / ((1 - nu) * L - 2 + 4 * nu))
    return [c11, c22, c23, c33]


TABLE_POINTS = [(0.35, 0.28), (2.7, 0.1), (0.15, 0.45), (7.3, 0.33), (1.0, 0.28),
                (0.05, 0.28), (0.01, 0.0), (0.02, 0.5), (30.0, 0.4), (100.0, 0.28)]
CLOSED_POINTS = [(0.1, 0.0), (0.5, 0.25), (1.0, 0.28), (1.0, 0.5), (3.0, 0.3),
                 (10.0, 0.5), (100.0, 0.25), (0.01, 0.5)]


def pasted(test_name):
    src = open(os.path.join(HERE, "..", "kalker_reference.rs")).read()
    body = src[src.index(f"fn {test_name}"):]
    body = body[:body.index("for (b_over_a")]
    out = []
    for m in re.finditer(r"\(\s*([0-9.]+),\s*([0-9.]+),\s*\[([^\]]*)\]", body):
        out.append((float(m.group(1)), float(m.group(2)),
                    [float(v) for v in m.group(3).split(",") if v.strip()]))
    return out


def check(name, f, points, tol):
    print(f"{name}:")
    ref = pasted(name)
    assert [(r[0], r[1]) for r in ref] == points, "points differ from the test"
    worst = 0.0
    for (ba, nu), (_, _, want) in zip(points, ref):
        got = f(ba, nu)
        print(f"  ({ba}, {nu}, [" + ", ".join(f"{v:.12e}" for v in got) + "]),")
        for g, w in zip(got, want):
            worst = max(worst, abs(g / w - 1))
    assert worst < tol, (name, worst)
    print(f"  pasted values reproduced: worst {worst:.1e} relative (test tolerance {tol:g})")


if __name__ == "__main__":
    check("table_method_matches_scipy_reimplementation", table_method, TABLE_POINTS, 1e-8)
    check("closed_form_matches_quadrature_of_seed_003", closed_form, CLOSED_POINTS, 1e-10)
