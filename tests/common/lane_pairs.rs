// FASTSIM's solve marches blocks of strips two per instruction (SSE2
// natively, WebAssembly SIMD in the browser). Marched again one by one,
// element by element (`FastsimSolver::march_strip`), the strips must give
// the solve's totals to the bit, in adhesion, partial and full slip, for
// either bound and every block size (eight, four, two and one strips).
// Included by tests/fastsim_reference.rs (natively) and tests/web.rs (in
// headless Chromium), so both builds are held to the same check.

/// Runs the check; panics naming the case that differs.
pub fn lane_pairs_give_the_strip_march_to_the_bit() {
    use railcontact::contact::Contact;
    use railcontact::creepage::Creepage;
    use railcontact::fastsim::{FastsimOptions, FastsimSolver, StripElement, TractionBound};
    use railcontact::hertz::ContactEllipse;
    use railcontact::kalker::kalker_coefficients_tabulated;
    use railcontact::map::GridMethod;
    use railcontact::material::Material;
    let m = Material::from_shear(8.2e10, 0.25).unwrap();
    let k = kalker_coefficients_tabulated(1.0, 0.25).unwrap();
    let e = ContactEllipse::new(0.006, 0.004).unwrap();
    let c = Contact::with_coefficients(m, e, k, 1e5, 0.3).unwrap();
    let creepages = [
        (0.0, 0.0, 0.0),
        (1e-5, 0.0, 0.0),
        (1e-3, 5e-4, 0.3),
        (-2e-3, 1e-3, -1.5),
        (0.0, 0.0, 4.0),
        (5e-2, -5e-2, 3.0),
    ];
    let mut s = FastsimSolver::new();
    let mut slipping_cases = 0;
    for bound in [TractionBound::Elliptic, TractionBound::Parabolic] {
        for &(xi, eta, phi) in &creepages {
            for (nx, ny) in [(20, 16), (13, 15), (8, 30), (40, 40), (2, 2)] {
                let o = FastsimOptions {
                    nx,
                    ny,
                    bound,
                    ..FastsimOptions::default()
                };
                let creepage = Creepage::new(xi, eta, phi).unwrap();
                let r = s.solve(&c, &creepage, &o).unwrap();
                let (mut fx, mut fy, mut mz, mut pow, mut slipping) = (0.0, 0.0, 0.0, 0.0, 0);
                for j in 0..ny {
                    let t = s.march_strip(j, &mut |_: usize, e: &StripElement| {
                        slipping += e.slipping as usize;
                    });
                    (fx, fy, mz, pow) = (fx + t.fx, fy + t.fy, mz + t.mz, pow + t.power);
                }
                let at = format!("{bound:?} {xi} {eta} {phi} {nx}x{ny}");
                assert_eq!(
                    [fx, fy, mz, pow].map(f64::to_bits),
                    [r.fx, r.fy, r.mz, r.friction_power_per_speed].map(f64::to_bits),
                    "{at}"
                );
                // The slipping elements, counted by the map's march, and
                // their share of the area: the solve's slip fraction.
                let map = s.map();
                assert_eq!(
                    map.slip.iter().map(|&v| v as usize).sum::<usize>(),
                    slipping,
                    "{at}"
                );
                let area: f64 = (0..map.len())
                    .map(|k| map.slip[k] as f64 * map.dx[k] * map.dy[k])
                    .sum();
                let total: f64 = (0..map.len()).map(|k| map.dx[k] * map.dy[k]).sum();
                assert!(
                    (area / total - r.slip_fraction).abs() < 1e-12,
                    "{at}: {} {}",
                    area / total,
                    r.slip_fraction
                );
                if (xi, eta, phi) == (0.0, 0.0, 0.0) {
                    assert_eq!(r.slip_fraction, 0.0, "{at}");
                }
                if (xi, eta, phi) == (5e-2, -5e-2, 3.0) && nx >= 8 {
                    assert!(r.slip_fraction > 0.9, "{at}: {}", r.slip_fraction);
                }
                slipping_cases += (slipping > 0) as usize;
            }
        }
    }
    // Half the cases or more slip somewhere (38 of 60 when written): the
    // saturation's lanes are exercised, not only the adhesion path.
    assert!(slipping_cases >= 30, "{slipping_cases}");
}
