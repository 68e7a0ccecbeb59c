"""Reference values for tests/laws_reference.rs (the REFERENCE table of
reference_values_match_mpmath_transcription_of_the_papers).

An independent transcription of the published saturation laws with mpmath
at 40 digits (nothing shared with src/laws/): Handbook eqs 4.23-4.26 for
the heuristic laws (Vermeulen-Johnson cubic, 1 - exp(-u), tanh, arctan),
Shen-Hedrick-Elkins 1983 (the cubic on the linear force with spin),
Polach 1999 with the published delta-form of K_M and the spin force
-(9/16) a Q mu K_M [1 + 6.3 (1 - e^(-a/b))] phi / s_C, Polach 2005 with
1 + (kA eps)^2 and mu = mu0 ((1 - A) exp(-B w) + A), and the mu Q guard.

Contact: G = 8.2e10 Pa, a = 6 mm, b = 4 mm, c11 = 4.54, c22 = 4.21,
c23 = 1.95 (Kalker's b/a = 0.7, nu = 1/4 row, used as given numbers),
N = 8e4 N, mu = 0.35, V = 20 m/s. Rows: (xi, eta, phi [rad/m], Fx, Fy [N]).

Run: python3 tests/data/laws_reference.py
It prints the table in the test's layout and, when the test file is found,
checks that every pasted number agrees to 1e-13 relative to the row's
resultant (the test's tolerance is 1e-12).
"""
import os
import re

from mpmath import mp, mpf, sqrt, exp, atan, pi, hypot

mp.dps = 40
G = mpf("8.2e10")
a = mpf("0.006")
b = mpf("0.004")
c = sqrt(a * b)
c11 = mpf("4.54")
c22 = mpf("4.21")
c23 = mpf("1.95")
N = mpf("8e4")
mu0 = mpf("0.35")
V = 20


def lin(xi, eta, phi):
    return (-G * c * c * c11 * xi, -G * c * c * c22 * eta, -G * c**3 * c23 * phi)


def heur(g, xi, eta, phi, spin=False):
    """F = mu N g(|l| / mu N) along the linear force l (spin only for SHE)."""
    lx, ly, ls = lin(xi, eta, phi)
    if spin:
        ly = ly + ls
    l = hypot(lx, ly)
    if not l:
        return (mpf(0), mpf(0))
    F = mu0 * N * g(l / (mu0 * N))
    return (F * lx / l, F * ly / l)


def vj(u):
    return u - u**2 / 3 + u**3 / 27 if u < 3 else mpf(1)


def ex(u):
    return 1 - exp(-u)


def th(u):
    return mp.tanh(u)


def at(u):
    return 2 / pi * atan(pi * u / 2)


def KM(e):
    d = (e * e - 1) / (e * e + 1)
    return e * (d**3 / 3 - d**2 / 2 + mpf(1) / 6) - sqrt((1 - d * d) ** 3) / 3


def polach(xi, eta, phi, kA=1, kS=1, A=1, B=0):
    xi, eta, phi = mpf(xi), mpf(eta), mpf(phi)
    kA, kS, A, B = mpf(kA), mpf(kS), mpf(A), mpf(B)
    s = hypot(xi, eta)
    mu = mu0 * ((1 - A) * exp(-B * V * s) + A)
    Q = N
    fx = fy = mpf(0)
    if s:
        cjj = sqrt((c11 * xi / s) ** 2 + (c22 * eta / s) ** 2)
        eps = G * pi * a * b * cjj * s / (4 * Q * mu)
        F = 2 * Q * mu / pi * (kA * eps / (1 + (kA * eps) ** 2) + atan(kS * eps))
        fx, fy = -F * xi / s, -F * eta / s
    if phi:
        syc = eta + phi * a if abs(eta + phi * a) > abs(eta) else eta
        sC = hypot(xi, syc)
        K = 1 + mpf("6.3") * (1 - exp(-a / b))
        epsM = mpf(8) / 3 * G * b * sqrt(a * b) / (Q * mu) * c23 * sC / K
        fy = fy + mpf(9) / 16 * a * Q * mu * KM(abs(epsM)) * K * phi / sC  # minus Polach's F_yS
    m = hypot(fx, fy)
    if m > mu * Q:
        return (fx * mu * Q / m, fy * mu * Q / m)
    return (fx, fy)


POINTS = [("0.002", "-0.001", "0.5"), ("0.01", "0.004", "-2.0"),
          ("-0.0003", "0.0", "0.0"), ("0.0", "0.0005", "3.0")]

LAWS = [
    ("vermeulen_johnson", lambda x, e, p: heur(vj, x, e, p)),
    ("shen_hedrick_elkins", lambda x, e, p: heur(vj, x, e, p, spin=True)),
    ("exponential", lambda x, e, p: heur(ex, x, e, p)),
    ("tanh", lambda x, e, p: heur(th, x, e, p)),
    ("arctan", lambda x, e, p: heur(at, x, e, p)),
    ("polach2000", lambda x, e, p: polach(x, e, p)),
    ("polach2005_dry", lambda x, e, p: polach(x, e, p, 1, "0.4", "0.4", "0.6")),
    ("polach2005_wet", lambda x, e, p: polach(x, e, p, "0.3", "0.1", "0.4", "0.2")),
]


def table():
    out = {}
    for key, f in LAWS:
        rows = []
        for xi, eta, phi in POINTS:
            fx, fy = f(mpf(xi), mpf(eta), mpf(phi))
            rows.append((float(xi), float(eta), float(phi), fx, fy))
        out[key] = rows
    return out


def pasted():
    """The REFERENCE table as pasted in tests/laws_reference.rs."""
    path = os.path.join(os.path.dirname(__file__), "..", "laws_reference.rs")
    if not os.path.exists(path):
        return None
    src = open(path).read()
    block = src[src.index("const REFERENCE"):src.index("];", src.index("const REFERENCE"))]
    out = {}
    for m in re.finditer(r'\("(\w+)", \[(.*?)\]\)', block, re.S):
        rows = re.findall(r"\(([^()]*)\)", m.group(2))
        out[m.group(1)] = [tuple(float(v) for v in r.split(",")) for r in rows]
    return out


if __name__ == "__main__":
    t = table()
    for key, rows in t.items():
        print(f'    ("{key}", [')
        for xi, eta, phi, fx, fy in rows:
            print(f"        ({xi!r}, {eta!r}, {phi!r}, {float(fx)!r}, {float(fy)!r}),")
        print("    ]),")
    p = pasted()
    if p is not None:
        worst = 0.0
        for key, rows in t.items():
            for (xi, eta, phi, fx, fy), q in zip(rows, p[key]):
                scale = max(float(hypot(fx, fy)), 1.0)
                err = max(abs(float(fx) - q[3]), abs(float(fy) - q[4])) / scale
                worst = max(worst, err)
                assert err < 1e-13, (key, xi, eta, phi, err)
        print(f"pasted values in tests/laws_reference.rs reproduced: worst {worst:.1e} of |F|")
