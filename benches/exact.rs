//! Timing of the exact steady rolling solver: the partial-slip reference
//! case (b/a = 1, xi = 1e-3, eta = 5e-4, phi = 0.3 rad/m, mu = 0.3,
//! N = 1e5 N, about a third of the area slips) on 40 x 40 and 60 x 60,
//! default tolerance (1e-5 mu p0), both schemes (second order, the
//! default, and Kalker's first order), kernel and geometry cached (a
//! repeated solve, as along a curve or while a slider moves).
//!
//! `cargo bench --bench exact` (about 20 s).

use criterion::{black_box, criterion_group, criterion_main, Criterion};
use railcontact::contact::Contact;
use railcontact::creepage::Creepage;
use railcontact::exact::{ExactOptions, ExactScheme, ExactSolver};
use railcontact::hertz::ContactEllipse;
use railcontact::map::GridMethod;
use railcontact::material::Material;
use std::time::Duration;

fn contact() -> Contact {
    let m = Material::from_shear(8.2e10, 0.28).unwrap();
    Contact::new(m, ContactEllipse::new(0.006, 0.006).unwrap(), 1e5, 0.3).unwrap()
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("exact");
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(6))
        .sample_size(10);
    let i = contact();
    let w = Creepage::new(1e-3, 5e-4, 0.3).unwrap();
    for (scheme, name) in [
        (ExactScheme::SecondOrder, "second_order"),
        (ExactScheme::FirstOrder, "first_order"),
    ] {
        for n in [40, 60] {
            let o = ExactOptions {
                n,
                scheme,
                ..ExactOptions::default()
            };
            let mut s = ExactSolver::new();
            s.solve(&i, &w, &o).unwrap();
            g.bench_function(format!("solve_{n}x{n}_partial_slip_{name}"), |b| {
                b.iter(|| {
                    s.solve(black_box(&i), black_box(&w), black_box(&o))
                        .unwrap()
                })
            });
        }
    }
    // First solve on a new grid (second order): builds the kernel as well.
    let o = ExactOptions {
        n: 40,
        ..ExactOptions::default()
    };
    g.bench_function("solve_40x40_cold", |b| {
        b.iter(|| {
            ExactSolver::new()
                .solve(black_box(&i), black_box(&w), black_box(&o))
                .unwrap()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
