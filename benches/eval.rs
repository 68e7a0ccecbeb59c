//! One full `eval` (contact, Kalker, linear theory, every law, power,
//! stress, and FASTSIM on its default 50 x 50 grid, which every report
//! holds) natively. Target: under 20 microseconds.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use railcontact::case::parse_case;

fn bench_eval(c: &mut Criterion) {
    let case = parse_case(
        r#"{"material": {"shear_modulus": 8.2e10, "poisson_ratio": 0.28},
            "normal_load": 1e5, "friction": 0.3,
            "contact": {"shape": {"b_over_a": 0.8, "curvature_sum": 2.7}},
            "creepage": {"longitudinal": 0.001, "lateral": 0.0005, "spin": 0.2}}"#,
    )
    .unwrap();
    c.bench_function("eval (every law, FASTSIM 50x50)", |b| {
        b.iter(|| black_box(&case).evaluate().unwrap())
    });
}

criterion_group!(benches, bench_eval);
criterion_main!(benches);
