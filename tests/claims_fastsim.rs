//! The accuracy figures that README.md and the `fastsim` module docs
//! state, each checked at the stated tolerance; in particular the grid
//! convergence order, measured from grid sequences. Computed through the
//! JSON case (`railcontact::case::parse_case(..)?.evaluate()`).

use railcontact::case::parse_case;
use serde_json::{json, Value};

const G: f64 = 8.2e10;

/// The `fastsim` section of the report: circle a = b = 6 mm unless given,
/// Kalker's table at nu = 1/4 (tabulated rows: c11 = 4.12, c22 = 3.67,
/// c23 = 1.47 for the circle), N = 1e5 N, mu = 0.3, n x n elements.
fn fastsim(a: f64, b: f64, creepage: [f64; 3], n: usize, bound: &str, flexibility: &str) -> Value {
    let case = json!({
        "material": { "shear_modulus": G, "poisson_ratio": 0.25 },
        "normal_load": 1e5,
        "friction": 0.3,
        "contact": { "semi_axes": { "a": a, "b": b } },
        "creepage": { "longitudinal": creepage[0], "lateral": creepage[1], "spin": creepage[2] },
        "kalker": { "method": "table" },
        "fastsim": { "nx": n, "ny": n, "bound": bound, "flexibility": flexibility },
    });
    let report = parse_case(&case.to_string()).unwrap().evaluate().unwrap();
    let v = serde_json::to_value(report).unwrap();
    v["fastsim"].clone()
}

fn get(v: &Value, k: &str) -> f64 {
    v[k].as_f64().unwrap_or_else(|| panic!("{k} in {v}"))
}

/// Observed order from three grids n, 2n, 4n: p = log2(|f_n - f_2n| /
/// |f_2n - f_4n|) (the Richardson estimate, no reference value needed).
fn order3(f: [f64; 3]) -> f64 {
    ((f[0] - f[1]).abs() / (f[1] - f[2]).abs()).log2()
}

/// Richardson orders over the grids 50, 100, 200, 400 (two estimates).
fn orders(label: &str, cr: [f64; 3], bound: &str, key: &str) -> [f64; 2] {
    let f: Vec<f64> = [50, 100, 200, 400]
        .iter()
        .map(|&n| get(&fastsim(0.006, 0.006, cr, n, bound, "three"), key))
        .collect();
    let p = [order3([f[0], f[1], f[2]]), order3([f[1], f[2], f[3]])];
    println!("{label} {key}: {f:?}, observed orders {p:.2?}");
    p
}

/// The `fastsim` docs (Discretisation): with the tractions exact at the
/// element centres, the totals of the midpoint rule are second-order
/// accurate. That holds without slip: the error is the midpoint rule's
/// 1/(2 n^2) alone, and the observed order of Fx(xi), Fy(phi) and
/// Mz(phi) is 2.00 (measured 2.00 to 2.05). Band 1.9..2.1: a smooth
/// O(h^2) error gives 2 up to its O(h^4) term, which is far below 0.1
/// here; first order would give 1.
#[test]
fn totals_converge_at_second_order_without_slip() {
    for (cr, key) in [
        ([1e-7, 0.0, 0.0], "fx"),
        ([0.0, 0.0, 1e-5], "fy"),
        ([0.0, 0.0, 1e-5], "mz"),
    ] {
        for p in orders("no slip", cr, "elliptic", key) {
            assert!((1.9..=2.1).contains(&p), "{key}: order {p}");
        }
    }
}

/// The `fastsim` docs: in partial slip (the reference case of the
/// convergence table, b/a = 1, xi = 1e-3, eta = 5e-4, phi = 0.3 rad/m,
/// elliptic bound) Fy and W/V converge at FIRST order: observed 1.06,
/// 1.08 (Fy) and 0.97, 1.05 (W/V) from 50..400 (the stick-slip line cuts
/// the elements irregularly and the Hertz bound has a square-root edge).
/// Band 0.8..1.3: around 1 with the fluctuation of the stick-slip
/// resolution (up to 0.25 on these grids), and excluding 2.
#[test]
fn partial_slip_converges_at_first_order() {
    for key in ["fy", "friction_power_per_speed"] {
        for p in orders("partial slip", [1e-3, 5e-4, 0.3], "elliptic", key) {
            assert!((0.8..=1.3).contains(&p), "{key}: order {p}");
        }
    }
}

/// The `fastsim` docs (Outputs): the friction power with the trailing-edge
/// half step satisfies the energy identity; its sum converges at first
/// order with the elliptic bound even without slip in the interior
/// (measured 0.98, 0.99 at xi = 1e-7: the energy released at the
/// trailing edge is resolved to one element), at second order with the
/// parabolic bound in pure xi (measured 1.94, 1.95 at xi = 1e-3), whose
/// Fx is second order too (2.09, 2.10). Bands as in the tests above.
#[test]
fn friction_power_order_depends_on_the_bound() {
    for p in orders(
        "no slip",
        [1e-7, 0.0, 0.0],
        "elliptic",
        "friction_power_per_speed",
    ) {
        assert!((0.8..=1.3).contains(&p), "elliptic W/V: order {p}");
    }
    for key in ["fx", "friction_power_per_speed"] {
        for p in orders("parabolic", [1e-3, 0.0, 0.0], "parabolic", key) {
            assert!((1.8..=2.2).contains(&p), "parabolic {key}: order {p}");
        }
    }
}

/// The convergence table of the `fastsim` docs (reference case, three
/// flexibilities, elliptic bound): every printed entry, to its printed
/// digits, and the sentences under it: Fx within 1e-4 of the n = 400
/// value from n = 50 on, Fy within 0.1 % from n = 100 on, Mz changing by
/// 0.06 % from 200 to 400 (to the half unit: 0.055..0.065 %).
#[test]
fn convergence_table_entries_are_as_printed() {
    #[rustfmt::skip]
    let table: [(usize, f64, f64, f64, f64, f64); 6] = [
        (10, -9771.4, -12428.3, -18.631, 0.1954, 22.145),
        (20, -9740.4, -12336.4, -18.350, 0.1932, 22.209),
        (50, -9729.9, -12290.2, -18.380, 0.1919, 22.272),
        (100, -9728.7, -12278.1, -18.410, 0.1914, 22.294),
        (200, -9728.7, -12272.3, -18.431, 0.1914, 22.306),
        (400, -9728.9, -12269.6, -18.442, 0.1914, 22.311),
    ];
    let rows: Vec<Value> = table
        .iter()
        .map(|t| fastsim(0.006, 0.006, [1e-3, 5e-4, 0.3], t.0, "elliptic", "three"))
        .collect();
    for (t, r) in table.iter().zip(&rows) {
        let close = |k: &str, want: f64, half: f64| {
            let got = get(r, k);
            assert!(
                (got - want).abs() <= half * (1.0 + 1e-9),
                "n {}: {k} {got} vs {want}",
                t.0
            );
        };
        close("fx", t.1, 0.05);
        close("fy", t.2, 0.05);
        close("mz", t.3, 5e-4);
        close("slip_fraction", t.4, 5e-5);
        close("friction_power_per_speed", t.5, 5e-4);
    }
    let last = &rows[5];
    let rel = |r: &Value, k: &str| (get(r, k) / get(last, k) - 1.0).abs();
    for r in &rows[2..] {
        assert!(rel(r, "fx") < 1e-4, "Fx {}", rel(r, "fx"));
    }
    for r in &rows[3..] {
        assert!(rel(r, "fy") < 1e-3, "Fy {}", rel(r, "fy"));
    }
    let mz = 100.0 * rel(&rows[4], "mz");
    assert!((0.055..0.065).contains(&mz), "Mz 200 -> 400: {mz} %");
}

/// The `fastsim` docs (Measured accuracy): the simplified theory's moment
/// ratios to linear theory on 200 x 200, nu = 1/4, printed to 4 digits:
/// b/a = 1: 0.7353 (Mz-eta coupling / c23) and 0.8389 (spin / c33);
/// b/a = 0.5: 0.7790 and 0.7681; b/a = 2: 0.6748 and 0.9246; hence "8 to
/// 23 % below c33" and "22 to 33 % below c23" (rounded to whole per cent).
#[test]
fn moment_ratios_are_as_printed() {
    let mut below33 = Vec::new();
    let mut below23 = Vec::new();
    for (ba, r23, r33) in [
        (1.0, 0.7353, 0.8389),
        (0.5, 0.7790, 0.7681),
        (2.0, 0.6748, 0.9246),
    ] {
        let (a, b) = (0.006 / f64::sqrt(ba), 0.006 * f64::sqrt(ba));
        let c = (a * b).sqrt();
        let case = json!({
            "material": { "shear_modulus": G, "poisson_ratio": 0.25 },
            "normal_load": 1e5, "friction": 0.3,
            "contact": { "semi_axes": { "a": a, "b": b } },
            "creepage": { "longitudinal": 0.0, "lateral": 1e-7, "spin": 0.0 },
        });
        let k = serde_json::to_value(parse_case(&case.to_string()).unwrap().evaluate().unwrap())
            .unwrap()["kalker"]
            .clone();
        let (c23, c33) = (get(&k, "c23"), get(&k, "c33"));
        let m_eta = get(
            &fastsim(a, b, [0.0, 1e-7, 0.0], 200, "elliptic", "three"),
            "mz",
        );
        let m_phi = get(
            &fastsim(a, b, [0.0, 0.0, 1e-5], 200, "elliptic", "three"),
            "mz",
        );
        let g23 = m_eta / (G * c.powi(3) * c23 * 1e-7);
        let g33 = -m_phi / (G * c.powi(4) * c33 * 1e-5);
        println!("b/a {ba}: {g23:.5} {g33:.5}");
        assert!((g23 - r23).abs() <= 5e-5, "b/a {ba}: Mz(eta) ratio {g23}");
        assert!((g33 - r33).abs() <= 5e-5, "b/a {ba}: Mz(phi) ratio {g33}");
        below23.push(100.0 * (1.0 - g23));
        below33.push(100.0 * (1.0 - g33));
    }
    let range = |v: &[f64]| {
        let lo = v.iter().copied().fold(f64::INFINITY, f64::min).round();
        let hi = v.iter().copied().fold(0.0, f64::max).round();
        (lo, hi)
    };
    assert_eq!(range(&below33), (8.0, 23.0));
    assert_eq!(range(&below23), (22.0, 33.0));
}

/// The `fastsim` docs (Discretisation): the factor that scales the
/// element pressures to carry N exactly is 0.9855 at n = 10, 0.9989 at 50,
/// 0.99964 at 100, 0.99996 at 400 (elliptic bound). It is N over the
/// midpoint sum of the Hertz pressure at the element centres of the grid
/// the docs describe (strip j at y_j = b (2j + 1 - n)/n, half-length
/// a_j = a sqrt(1 - (y_j/b)^2), element centres x = a_j (n - 2i - 1)/n);
/// computed here from that description, to the printed digits.
#[test]
fn pressure_scale_factor_is_as_printed() {
    for (n, want, half) in [
        (10, 0.9855, 5e-5),
        (50, 0.9989, 5e-5),
        (100, 0.99964, 5e-6),
        (400, 0.99996, 5e-6),
    ] {
        let nf = n as f64;
        let mut sum = 0.0; // sum of sqrt(1 - x^2/a^2 - y^2/b^2) dx dy / (a b)
        for j in 0..n {
            let y = (2.0 * j as f64 + 1.0 - nf) / nf;
            let aj = (1.0 - y * y).sqrt();
            for i in 0..n {
                let x = aj * (nf - 2.0 * i as f64 - 1.0) / nf;
                sum += (1.0 - x * x - y * y).max(0.0).sqrt() * (2.0 * aj / nf) * (2.0 / nf);
            }
        }
        // N = p0 * (2 pi / 3) a b, so the factor is (2 pi / 3) / sum.
        let factor = 2.0 * std::f64::consts::PI / 3.0 / sum;
        println!("n {n}: factor {factor:.6}");
        assert!((factor - want).abs() <= half, "n {n}: {factor} vs {want}");
    }
}
