"""Reference values for tests/kinematics_reference.rs,
seed003_yaw_angle_range_eq2: seed 003 eq. 2, the range of the yaw angle of
a rigid wheelset pair (bogie wheelbase a_p) in a curve of radius R with the
lateral offset y_c, with mpmath at 30 digits:

    alpha_c = asin(a_p / (2 R))
    alpha_s = asin((a_p^2 + 2 R y_c - y_c^2) / (2 R a_p))

for the seed's example a_p = 2 m, y_c = 1 mm, R = 200 m and 400 m.

Run: python3 tests/data/kinematics_reference.py
It prints the values and checks the numbers pasted in the test to 1e-17
absolute (the test's tolerance).
"""
import os
import re

import mpmath as mp

mp.mp.dps = 30


def yaw_range(ap, r, y):
    ap, r, y = mp.mpf(ap), mp.mpf(r), mp.mpf(y)
    return mp.asin(ap / (2 * r)), mp.asin((ap**2 + 2 * r * y - y**2) / (2 * r * ap))


if __name__ == "__main__":
    ac, as_ = yaw_range("2", "200", "0.001")
    _, as4 = yaw_range("2", "400", "0.001")
    vals = [ac, as_, as4]
    for name, v in zip(["alpha_c (R = 200)", "alpha_s (R = 200)", "alpha_s (R = 400)"], vals):
        print(f"{name}: {mp.nstr(v, 20)}")
    src = open(os.path.join(os.path.dirname(__file__), "..", "kinematics_reference.rs")).read()
    body = src[src.index("fn seed003_yaw_angle_range_eq2"):]
    body = body[:body.index("assert_eq!")]
    pasted = [float(v.replace("_", "")) for v in re.findall(r"- (0\.[0-9_]+)\)\.abs\(\)", body)]
    assert len(pasted) == 3, pasted
    worst = max(abs(float(v) - p) for v, p in zip(vals, pasted))
    print(f"pasted values reproduced: worst {worst:.1e} absolute")
    assert worst < 1e-17
