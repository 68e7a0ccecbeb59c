// The figures of issue 14, measured the same way natively
// (benches/figures.rs) and in headless Chromium (tests/web_timing.rs):
// this file is included by both, with a clock `now()` in ms.
//
// Each figure: the median of `reps` timed runs, one line
// `FIGURE <key> <value>` for benches/figures/report.py.

use railcontact::contact::Contact;
use railcontact::creepage::Creepage;
use railcontact::exact::{ExactOptions, ExactScheme, ExactSolver};
use railcontact::fastsim::{FastsimOptions, FastsimSolver};
use railcontact::hertz::ContactEllipse;
use railcontact::kalker::kalker_coefficients_tabulated;
use railcontact::map::GridMethod;
use railcontact::material::Material;

/// The partial-slip reference case (b/a = 1, nu = 1/4 table point,
/// N = 1e5 N, mu = 0.3, xi = 1e-3, eta = 5e-4, phi = 0.3 rad/m).
fn figure_case() -> (Contact, Creepage) {
    let m = Material::from_shear(8.2e10, 0.25).unwrap();
    let e = ContactEllipse::new(0.006, 0.006).unwrap();
    let k = kalker_coefficients_tabulated(1.0, 0.25).unwrap();
    (
        Contact::with_coefficients(m, e, k, 1e5, 0.3).unwrap(),
        Creepage::new(1e-3, 5e-4, 0.3).unwrap(),
    )
}

fn figure_median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Every figure as (key, value); `log` prints each line as it is done.
fn figures(now: &dyn Fn() -> f64, log: &dyn Fn(&str)) {
    let (contact, creepage) = figure_case();
    // Each timed run long enough for the browser's clock (performance.now
    // is coarsened to 0.1 ms without cross-origin isolation) and the
    // pauses of its page: 1000 solves of 100 x 100, about 25 ms.
    for (n, reps, inner) in [(100usize, 15, 1000), (1000, 15, 1)] {
        let o = FastsimOptions {
            nx: n,
            ny: n,
            ..FastsimOptions::default()
        };
        let mut s = FastsimSolver::new();
        // Warm up for 300 ms: the browser runs a function in its baseline
        // compiler until the optimised code is ready, which on a loaded
        // machine took part of the timed runs (100 x 100 read 3.1 to 5.9
        // ns in three rounds of one `make bench`, natively 1.93 to 1.95).
        let t0 = now();
        while now() - t0 < 300.0 {
            s.solve(&contact, &creepage, &o).unwrap();
        }
        let mut t = Vec::new();
        for _ in 0..reps {
            let t0 = now();
            for _ in 0..inner {
                s.solve(&contact, &creepage, &o).unwrap();
            }
            t.push((now() - t0) / inner as f64 * 1e6 / (n * n) as f64);
        }
        log(&format!("FIGURE fastsim_{n} {:.3}", figure_median(t)));
    }
    for (n, scheme, key, reps) in [
        (40usize, ExactScheme::SecondOrder, "exact_40_second", 9),
        (40, ExactScheme::FirstOrder, "exact_40_first", 9),
        (60, ExactScheme::SecondOrder, "exact_60_second", 5),
    ] {
        let o = ExactOptions {
            n,
            scheme,
            ..ExactOptions::default()
        };
        let mut t = Vec::new();
        for _ in 0..reps {
            // A new solver: the kernel build is included, as on the page.
            let mut s = ExactSolver::new();
            let t0 = now();
            let r = s.solve(&contact, &creepage, &o).unwrap();
            t.push(now() - t0);
            assert!(r.converged);
        }
        log(&format!("FIGURE {key} {:.2}", figure_median(t)));
    }
}
