"""Joins the native and browser figures of `make bench` into one table
with the goals of issue 14: per figure the median over the rounds of each
round's median (native-R.txt, wasm-R.txt in the given folder), and the
ratio wasm / native of those; then the page's and the CLI's figures
(page-R.txt, benches/page.mjs) with theirs."""
import glob
import re
import statistics
import sys

GOALS = [
    ("fastsim_100", "FASTSIM 100x100 [ns/element]", None, 1.2),
    ("fastsim_1000", "FASTSIM 1000x1000 [ns/element]", 3.0, 1.2),
    ("exact_40_second", "exact 40x40 second order [ms]", None, None),
    ("exact_40_first", "exact 40x40 first order [ms]", None, None),
    ("exact_60_second", "exact 60x60 second order [ms]", 250.0, None),
]
WASM_GOALS = {"exact_40_second": 50.0}


def read(pattern):
    rounds = {}
    for path in sorted(glob.glob(pattern)):
        for line in open(path, encoding="utf-8", errors="replace"):
            m = re.search(r"FIGURE (\w+) ([0-9.eE+-]+)", line)
            if m:
                rounds.setdefault(m.group(1), []).append(float(m.group(2)))
    return {k: statistics.median(v) for k, v in rounds.items()}, max(
        (len(v) for v in rounds.values()), default=0)


(native, rn), (wasm, rw) = read(sys.argv[1] + "/native-*.txt"), read(sys.argv[1] + "/wasm-*.txt")
print(f"medians over {rn} native and {rw} browser rounds (each a median of its runs)")
print(f"{'figure':34} {'native':>9} {'goal':>7} {'wasm':>9} {'goal':>7} {'ratio':>6} {'goal':>5}")
for key, label, goal_native, goal_ratio in GOALS:
    n, w = native.get(key), wasm.get(key)
    gw = WASM_GOALS.get(key)
    fmt = lambda v: "-" if v is None else f"{v:.3g}"
    ratio = w / n if n and w else None
    print(f"{label:34} {fmt(n):>9} {fmt(goal_native):>7} {fmt(w):>9} {fmt(gw):>7} "
          f"{fmt(ratio):>6} {fmt(goal_ratio):>5}")

PAGE = [
    ("page_update_xi_median", "page update, xi slider, median [ms]", 8.0),
    ("page_update_xi_p90", "page update, xi slider, p90 [ms]", 12.0),
    ("page_update_load_median", "page update, load slider, median [ms]", 8.0),
    ("page_update_load_p90", "page update, load slider, p90 [ms]", 12.0),
    ("input_to_paint_median", "load drag, input to paint, median [ms]", None),
    ("input_to_paint_p90", "load drag, input to paint, p90 [ms]", None),
    ("first_render", "first complete render, cold [ms]", 250.0),
    ("first_render_instantiated", "  module instantiated, document parsed [ms]", None),
    ("first_render_form_built", "  form built, first update starts [ms]", None),
    ("page_weight", "page weight, gzip [KiB]", 150.0),
    ("cli_fastsim_1000", "CLI eval FASTSIM 1000x1000 [ns/element]", 3.0),
    ("cli_eval_10", "CLI eval FASTSIM 10x10, process [ms]", None),
]
page, rp = read(sys.argv[1] + "/page-*.txt")
if page:
    print(f"\nthe page (headless Chromium) and the CLI: medians over {rp} rounds")
    print(f"{'figure':42} {'value':>9} {'goal':>7}")
    for key, label, goal in PAGE:
        v = page.get(key)
        fmt = lambda v: "-" if v is None else f"{v:.3g}"
        print(f"{label:42} {fmt(v):>9} {fmt(goal):>7}")
