"""Reference values for tests/fastsim_reference.rs.

1. CONTINUUM (continuum_simplified_theory_pure_longitudinal): Kalker's
   simplified theory on the circle a = b = 6 mm in the continuum (no grid),
   pure longitudinal creepage xi, G = 8.2e10 Pa, c11 = 4.12, N = 1e5 N,
   mu = 0.3, L1 = 8a/(3 G c11), g = xi/L1. In every strip y (half-length
   a_y = a sqrt(1 - y^2/b^2)) the traction is adhesive,
   p_x = -g (a_y - x), from the leading edge x = a_y back to the
   stick-slip point x = t_y a_y, and on the bound -mu p_n behind it:
   - elliptic bound p_n = p0 sqrt(1 - x^2/a^2 - y^2/b^2), p0 = 3N/(2 pi a b):
     t_y = r = (g^2 a^2 - mu^2 p0^2)/(g^2 a^2 + mu^2 p0^2) for every strip;
   - parabolic bound p_n = P (1 - x^2/a^2 - y^2/b^2), P = 2N/(pi a b):
     t_y = g a^2/(mu P a_y) - 1 (a strip with t_y >= 1 adheres wholly).
   Fx is the integral of p_x (the strip integrals in closed form, then
   mpmath.quad over y), the slip fraction the slipping share of the area,
   and W/V = integral over the slip zone of mu p_n s with the slip
   s = xi + L1 mu dp_n/dx (quadrature in x and y). The script also checks
   the continuum energy identity W/V = -Fx xi.
2. Full sliding with spin (large_spin_creepage_approaches_coulomb_full_sliding):
   F = -mu integral of p_n w/|w| dA, w = (xi - phi y, eta + phi x), on the
   Hertz pressure of the same circle; Mz = integral of (x p_y - y p_x) dA;
   scipy.integrate.dblquad (epsabs 0, epsrel 1e-10) in polar coordinates
   (r, theta) about the contact centre.

Run: python3 tests/data/fastsim_reference.py
It prints both tables and checks the numbers pasted in
tests/fastsim_reference.rs (CONTINUUM to 1e-10 relative, the full-sliding
values to 1e-9 relative; the tests' tolerances are 1e-3 and larger).
"""
import math
import os
import re

import mpmath as mp
from scipy.integrate import dblquad

mp.mp.dps = 30
HERE = os.path.dirname(os.path.abspath(__file__))

G = mp.mpf("8.2e10")
A = mp.mpf("0.006")
B = mp.mpf("0.006")
C11 = mp.mpf("4.12")
N = mp.mpf("1e5")
MU = mp.mpf("0.3")
L1 = 8 * A / (3 * G * C11)


def continuum(xi, bound):
    xi = mp.mpf(xi)
    g = xi / L1
    if bound == "Elliptic":
        p0 = 3 * N / (2 * mp.pi * A * B)
        pn = lambda x, y: p0 * mp.sqrt(max(0, 1 - x**2 / A**2 - y**2 / B**2))
        dpn = lambda x, y: -p0 * x / A**2 / mp.sqrt(max(mp.mpf("1e-60"), 1 - x**2 / A**2 - y**2 / B**2))
        r = (g**2 * A**2 - MU**2 * p0**2) / (g**2 * A**2 + MU**2 * p0**2)
        t = lambda ay: r
        # Strip integral of p_x: adhesion -g ay^2 (1-r)^2/2, slip
        # -(mu p0/a) ay^2 ((r sqrt(1-r^2) + asin r)/2 + pi/4).
        strip = lambda ay: -(g * ay**2 * (1 - r) ** 2 / 2
                             + MU * p0 / A * ay**2 * ((r * mp.sqrt(1 - r * r) + mp.asin(r)) / 2 + mp.pi / 4))
    else:
        P = 2 * N / (mp.pi * A * B)
        pn = lambda x, y: P * max(0, 1 - x**2 / A**2 - y**2 / B**2)
        dpn = lambda x, y: -2 * P * x / A**2
        t = lambda ay: min(mp.mpf(1), g * A**2 / (MU * P * ay) - 1)

        def strip(ay):
            ty = t(ay)
            adh = g * ay**2 * (1 - ty) ** 2 / 2
            slip = MU * P * ay**3 / A**2 * ((ty - ty**3 / 3) + mp.mpf(2) / 3)
            return -(adh + slip)

    ay = lambda y: A * mp.sqrt(1 - y**2 / B**2)
    # Breakpoint where a parabolic strip starts to slip (t_y = 1).
    pts = [-B, B]
    if bound == "Parabolic":
        k = g * A**2 / (MU * (2 * N / (mp.pi * A * B)))
        if k / 2 < A:
            yb = B * mp.sqrt(1 - (k / 2 / A) ** 2)
            pts = [-B, -yb, yb, B]
    fx = mp.quad(lambda y: strip(ay(y)), pts)
    slip_area = mp.quad(lambda y: ay(y) * (1 + t(ay(y))), pts)
    slip_fraction = slip_area / (mp.pi * A * B)

    def power_strip(y):
        a_y = ay(y)
        lo, hi = -a_y, t(a_y) * a_y
        if hi <= lo:
            return mp.mpf(0)
        return mp.quad(lambda x: MU * pn(x, y) * (xi + L1 * MU * dpn(x, y)), [lo, hi])

    power = mp.quad(power_strip, pts)
    return fx, slip_fraction, power


CONTINUUM_POINTS = [(x, b) for b in ("Elliptic", "Parabolic")
                    for x in ("1e-4", "5e-4", "1e-3", "2e-3", "4e-3")]


def full_sliding(xi, eta, phi):
    a = 0.006
    mu = 0.3
    n = 1e5
    p0 = 3 * n / (2 * math.pi * a * a)

    def integrand(comp):
        def f(r, th):
            x, y = r * math.cos(th), r * math.sin(th)
            pn = p0 * math.sqrt(max(0.0, 1 - (r / a) ** 2))
            wx, wy = xi - phi * y, eta + phi * x
            w = math.hypot(wx, wy)
            px, py = -mu * pn * wx / w, -mu * pn * wy / w
            v = {"fx": px, "fy": py, "mz": x * py - y * px}[comp]
            return v * r
        return f

    return [dblquad(integrand(c), 0, 2 * math.pi, 0, a, epsabs=0, epsrel=1e-10)[0]
            for c in ("fx", "fy", "mz")]


SLIDING_POINTS = [(0.0, 0.8, 50.0), (0.9, 0.9, 90.0)]


def pasted_continuum():
    src = open(os.path.join(HERE, "..", "fastsim_reference.rs")).read()
    body = src[src.index("const CONTINUUM"):]
    body = body[:body.index("];")]
    rows = re.findall(r"\(\s*([-0-9.e]+),\s*TractionBound::(\w+),\s*([-0-9.e]+),\s*([-0-9.e]+),\s*([-0-9.e]+),\s*\)", body)
    return [(float(x), b, float(f), float(s), float(w)) for x, b, f, s, w in rows]


def pasted_sliding():
    src = open(os.path.join(HERE, "..", "fastsim_reference.rs")).read()
    body = src[src.index("let cases: [(Triple, Triple); 2]"):]
    body = body[:body.index("];")]
    nums = [float(v) for v in re.findall(r"-?[0-9]+\.[0-9]+(?:e-?[0-9]+)?", body)]
    return [(nums[0:3], nums[3:6]), (nums[6:9], nums[9:12])]


if __name__ == "__main__":
    print("CONTINUUM: (xi, bound, Fx [N], slip fraction, W/V [N])")
    ref = pasted_continuum()
    assert len(ref) == 10
    worst = 0.0
    for (x, b), want in zip(CONTINUUM_POINTS, ref):
        fx, sf, w = continuum(x, b)
        assert abs(w / (-fx * mp.mpf(x)) - 1) < 1e-12, "energy identity"
        print(f"  ({x}, {b}, {mp.nstr(fx, 12)}, {mp.nstr(sf, 12)}, {mp.nstr(w, 12)})")
        assert (float(x), b) == want[:2]
        for got, pv in zip((fx, sf, w), want[2:]):
            worst = max(worst, abs(float(got) / pv - 1))
    print(f"  pasted CONTINUUM reproduced: worst {worst:.1e} relative")
    assert worst < 1e-10
    print("Full sliding: (xi, eta, phi) -> (Fx, Fy [N], Mz [N m])")
    worst = 0.0
    for pt, (p_in, p_out) in zip(SLIDING_POINTS, pasted_sliding()):
        got = full_sliding(*pt)
        print(f"  {pt}: {got}")
        assert list(pt) == p_in
        scale = math.hypot(got[0], got[1])
        worst = max(worst, max(abs(g - w) / scale for g, w in zip(got[:2], p_out[:2])),
                    abs(got[2] / p_out[2] - 1))
    print(f"  pasted full-sliding values reproduced: worst {worst:.1e} relative")
    assert worst < 1e-9
