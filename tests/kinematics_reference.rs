//! Reference checks for wheelset kinematics (creepages), friction power and
//! the constant-coefficient model: closed forms, sign checks against an
//! independent rigid-body computation written here with plain vectors, and
//! the few numbers the seeds publish.

use railcontact::constant_coefficient::{
    creep_force_constant_coefficient, creep_force_constant_coefficient_wheelset,
    normal_load_at_adhesion_limit, ConstantCoefficients,
};
use railcontact::contact::Contact;
use railcontact::creepage::{
    creepage_from_wheel_speeds, creepage_in_curve, creepage_in_curve_seed003,
    creepage_straight_track, lateral_creepage_both_families, lateral_creepage_with_contact_angle,
    total_creepage, yaw_angle_range_in_curve, Creepage, CurveKinematics, LateralFamily, LeftRight,
    RollingRadii, Seed003CurveInput, WheelSpeedKinematics, WheelsetKinematics,
};
use railcontact::hertz::ContactEllipse;
use railcontact::kalker::kalker_coefficients_tabulated;
use railcontact::linear::{creep_force_linear, CreepForces};
use railcontact::material::Material;
use railcontact::power::{friction_power, friction_power_dimensionless};

/// The contact a x b, shear modulus g, with Kalker's nu = 1/4 coefficients
/// of the row `b_over_a` (N = 1e5, mu = 0.3; the linear theory and the
/// power do not use them).
fn contact(a: f64, b: f64, g: f64, b_over_a: f64) -> Contact {
    let m = Material::from_shear(g, 0.25).unwrap();
    let k = kalker_coefficients_tabulated(b_over_a, 0.25).unwrap();
    Contact::with_coefficients(m, ContactEllipse::new(a, b).unwrap(), k, 1e5, 0.3).unwrap()
}

type V3 = [f64; 3];

fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Independent rigid-body creepages of one wheel (rail at rest): the wheel's
/// material velocity at the contact point v = v_centre + Omega x p, with
/// Omega = omega * axle + roll_rate x + psi' z, projected on the track-fixed contact frame
/// x = (1,0,0), n = (0, -+sin g, cos g), y = n x x; spin = Omega . n / V.
/// `side` = +1 left, -1 right. Only the planar (cosine) projection: no
/// normal-velocity constraint.
#[allow(clippy::too_many_arguments)]
fn rigid_body_creepage(
    side: f64,
    v: f64,
    yd: f64,
    psi: f64,
    psid: f64,
    roll_rate: f64,
    omega: f64,
    l0: f64,
    r: f64,
    g: f64,
) -> (f64, f64, f64) {
    let axle = [-psi.sin(), psi.cos(), 0.0];
    let omega_vec = [omega * axle[0] + roll_rate, omega * axle[1], psid];
    let p = [side * l0 * axle[0], side * l0 * axle[1], -r];
    let w = cross(omega_vec, p);
    // The vertical slip w[2] (= +-l0 roll_rate) is dropped, as seed 001
    // eq. 21 does for the cosine family ("~").
    let vel = [v + w[0], yd + w[1], 0.0];
    let x = [1.0, 0.0, 0.0];
    let n = [0.0, -side * g.sin(), g.cos()];
    let y = cross(n, x);
    (dot(vel, x) / v, dot(vel, y) / v, dot(omega_vec, n) / v)
}

#[test]
fn straight_track_matches_rigid_body_vectors_to_second_order() {
    // Small angles: the linearised formulas differ from the exact vector
    // result by O(psi^2, psi * xi) ~ 1e-6 here; tolerance 5e-6 on xi, eta
    // and 5e-6 rad/m on phi, measured against the vector computation.
    let (v, r0, l0, lambda) = (25.0, 0.45, 0.75, 0.15);
    let (y, psi, yd, psid, roll) = (0.003, 1e-3, 0.02, 0.05, 0.03);
    let k = WheelsetKinematics {
        speed: v,
        nominal_rolling_radius: r0,
        half_contact_distance: l0,
        lateral_displacement: y,
        yaw_angle: psi,
        lateral_velocity: yd,
        yaw_rate: psid,
        roll_rate: roll,
        radii: RollingRadii::Conical { conicity: lambda },
        contact_angle: None,
        lateral_family: Some(LateralFamily::Cosine),
        contact_c: None,
    };
    let c = creepage_straight_track(&k).unwrap();
    let g = lambda.atan();
    let omega = v / r0;
    let l = rigid_body_creepage(1.0, v, yd, psi, psid, roll, omega, l0, r0 + lambda * y, g);
    let r = rigid_body_creepage(-1.0, v, yd, psi, psid, roll, omega, l0, r0 - lambda * y, g);
    for (got, want) in [(c.left, l), (c.right, r)] {
        assert!((got.longitudinal - want.0).abs() < 5e-6, "{got:?} {want:?}");
        assert!((got.lateral - want.1).abs() < 5e-6, "{got:?} {want:?}");
        assert!((got.spin - want.2).abs() < 5e-6, "{got:?} {want:?}");
    }
}

#[test]
fn centred_free_rolling_wheelset_has_only_conicity_spin() {
    // Seed 000 eq. 4.16: phi = -+ sin(g) / r0, opposite on the two wheels.
    let k = WheelsetKinematics {
        radii: RollingRadii::Conical { conicity: 0.2 },
        ..WheelsetKinematics::default()
    };
    let c = creepage_straight_track(&k).unwrap();
    let s = 0.2f64.atan().sin() / 0.46;
    assert_eq!(c.left.longitudinal, 0.0);
    assert_eq!(c.left.lateral, 0.0);
    assert!((c.left.spin + s).abs() < 1e-15 && (c.right.spin - s).abs() < 1e-15);
}

#[test]
fn lateral_shift_gives_a_restoring_yaw_moment_klingel() {
    // Shift to the left: the left wheel rolls on a larger radius, is driven
    // (xi < 0) and pushed forward; the right one is braked. The couple
    // -l0 (Fx_L - Fx_R) about z turns the wheelset to the right, back to
    // the centre (Klingel's kinematic oscillation).
    let k = WheelsetKinematics {
        lateral_displacement: 0.004,
        radii: RollingRadii::Conical { conicity: 0.1 },
        ..WheelsetKinematics::default()
    };
    let c = creepage_straight_track(&k).unwrap();
    assert!(c.left.longitudinal < 0.0 && c.right.longitudinal > 0.0);
    let contact = contact(0.006, 0.005, 8.2e10, 1.0);
    let fl = creep_force_linear(&contact, &c.left);
    let fr = creep_force_linear(&contact, &c.right);
    assert!(fl.fx > 0.0 && fr.fx < 0.0);
    let yaw_moment = -0.75 * fl.fx + 0.75 * fr.fx;
    assert!(yaw_moment < 0.0);
}

#[test]
fn given_radius_difference_reproduces_the_conical_case() {
    let y = 0.002;
    let lambda = 0.05;
    let a = creepage_straight_track(&WheelsetKinematics {
        lateral_displacement: y,
        radii: RollingRadii::Conical { conicity: lambda },
        contact_angle: Some(LeftRight::both(0.0)),
        ..WheelsetKinematics::default()
    })
    .unwrap();
    let b = creepage_straight_track(&WheelsetKinematics {
        lateral_displacement: y,
        radii: RollingRadii::Given(LeftRight {
            left: lambda * y,
            right: -lambda * y,
        }),
        ..WheelsetKinematics::default()
    })
    .unwrap();
    assert_eq!(a.left, b.left);
    assert_eq!(a.right, b.right);
}

#[test]
fn dimensionless_spin_is_c_times_phi() {
    // Seed 000 eq. 4.18.
    let k = WheelsetKinematics {
        contact_c: Some(LeftRight {
            left: 0.006,
            right: 0.004,
        }),
        ..WheelsetKinematics::default()
    };
    let c = creepage_straight_track(&k).unwrap();
    let d = c.dimensionless_spin.unwrap();
    assert_eq!(d.left, c.left.spin * 0.006);
    assert_eq!(d.right, c.right.spin * 0.004);
}

#[test]
fn contact_angle_families_differ_by_one_over_cos_squared() {
    // Seed 001 eq. 8: v_y / v'_y = 1 / cos^2(gamma); at 45 degrees the
    // difference "is up to 2".
    for g in [0.0, 0.1, 0.5, std::f64::consts::FRAC_PI_4, 1.2] {
        let (cos_f, inv_f) = lateral_creepage_both_families(-0.003, g).unwrap();
        let ratio = inv_f / cos_f;
        assert!((ratio - 1.0 / (g.cos() * g.cos())).abs() < 1e-13 * ratio);
    }
    let (c, i) = lateral_creepage_both_families(0.01, std::f64::consts::FRAC_PI_4).unwrap();
    assert!((i / c - 2.0).abs() < 1e-14);
    // Both are even in gamma (the sign convention of gamma does not matter).
    let a = lateral_creepage_with_contact_angle(0.01, 0.7, LateralFamily::InverseCosine).unwrap();
    let b = lateral_creepage_with_contact_angle(0.01, -0.7, LateralFamily::InverseCosine).unwrap();
    assert_eq!(a, b);
}

#[test]
fn inverse_cosine_family_is_the_no_penetration_slip() {
    // Seed 001 eqs. 18-23 rebuilt with vectors: a planar slip velocity
    // (0, w_y, w_z) with w_z chosen so that it is tangent to the contact
    // plane (n . w = 0) has the in-plane lateral component w_y / cos(g).
    let g = 0.6f64;
    let n = [0.0, -g.sin(), g.cos()];
    let yc = cross(n, [1.0, 0.0, 0.0]);
    let wy = -0.004;
    let wz = wy * g.tan();
    let w = [0.0, wy, wz];
    assert!(dot(w, n).abs() < 1e-18);
    let eta = lateral_creepage_with_contact_angle(wy, g, LateralFamily::InverseCosine).unwrap();
    assert!((dot(w, yc) - eta).abs() < 1e-17);
    // and dropping w_z gives the cosine family
    let eta_c = lateral_creepage_with_contact_angle(wy, g, LateralFamily::Cosine).unwrap();
    assert!((dot([0.0, wy, 0.0], yc) - eta_c).abs() < 1e-17);
}

#[test]
fn curve_pure_rolling_line_and_curve_spin() {
    // Closed form: a centred-yaw wheelset rolls without longitudinal creep
    // at y = -l0 r0 / (lambda R) (Wickens 2003, ch. 2: pure rolling line).
    for r in [150.0, -400.0, 2000.0] {
        let (l0, r0, lambda) = (0.75, 0.46, 0.3);
        let k = CurveKinematics {
            wheelset: WheelsetKinematics {
                lateral_displacement: -l0 * r0 / (lambda * r),
                radii: RollingRadii::Conical { conicity: lambda },
                contact_angle: Some(LeftRight::both(0.0)),
                ..WheelsetKinematics::default()
            },
            curve_radius: r,
        };
        let c = creepage_in_curve(&k).unwrap();
        assert!(c.left.longitudinal.abs() < 1e-15 && c.right.longitudinal.abs() < 1e-15);
        // gamma = 0: the spin is the track's turning rate 1/R on both wheels
        assert!((c.left.spin - 1.0 / r).abs() < 1e-15);
        assert!((c.right.spin - 1.0 / r).abs() < 1e-15);
    }
    // Centred wheelset in a left curve: the inner (left) wheel is driven.
    let c = creepage_in_curve(&CurveKinematics {
        wheelset: WheelsetKinematics::default(),
        curve_radius: 300.0,
    })
    .unwrap();
    assert!((c.left.longitudinal + 0.75 / 300.0).abs() < 1e-16);
    assert!((c.right.longitudinal - 0.75 / 300.0).abs() < 1e-16);
}

#[test]
fn curve_with_huge_radius_tends_to_straight_track() {
    let w = WheelsetKinematics {
        lateral_displacement: 0.001,
        yaw_angle: 0.002,
        ..WheelsetKinematics::default()
    };
    let s = creepage_straight_track(&w).unwrap();
    let c = creepage_in_curve(&CurveKinematics {
        wheelset: w,
        curve_radius: 1e6,
    })
    .unwrap();
    assert!((s.left.longitudinal - c.left.longitudinal).abs() < 1e-6);
    assert_eq!(s.left.lateral, c.left.lateral);
}

#[test]
fn seed003_yaw_angle_range_eq2() {
    // Values from mpmath (30 digits) of seed 003 eq. 2 with the seed's
    // example a_p = 2 m, y_c = 1 mm, R = 200 m and 400 m.
    let (ac, as_) = yaw_angle_range_in_curve(2.0, 200.0, 0.001).unwrap();
    assert!((ac - 0.005_000_020_833_567_712).abs() < 1e-17);
    assert!((as_ - 0.005_500_026_479_525_23).abs() < 1e-17);
    let (_, as4) = yaw_angle_range_in_curve(2.0, 400.0, 0.001).unwrap();
    assert!((as4 - 0.003_000_003_875_015_413).abs() < 1e-17);
    assert_eq!(yaw_angle_range_in_curve(2.0, 10.0, 0.1).map(|_| ()), Ok(()));
    assert_eq!(
        yaw_angle_range_in_curve(30.0, 10.0, 0.0)
            .unwrap_err()
            .field(),
        "alpha_s"
    );
}

#[test]
fn seed003_form_at_t0_agrees_with_derivation_except_the_yaw_rate_sign() {
    // Shows which form the code follows: seed 003 eqs. 3, 7 at t = 0 against
    // creepage_in_curve. The radius (conicity) and camber spin terms agree,
    // eq. 7's yaw-rate spin term matches psi' = alpha_v, and eq. 3's
    // yaw-rate longitudinal term then has the opposite sign.
    let (r, g, yc, ec, v, a_v) = (0.4, 0.05, 0.001, 0.75, 10.0, 0.1);
    let s = creepage_in_curve_seed003(&Seed003CurveInput {
        nominal_rolling_radius: r,
        gamma: g,
        rolling_circle_shift: yc,
        half_contact_distance: ec,
        speed: v,
        time: 0.0,
        yaw_angle: 0.0,
        yaw_rate: a_v,
        lateral_velocity: 0.0,
    })
    .unwrap();
    let ours = creepage_straight_track(&WheelsetKinematics {
        speed: v,
        nominal_rolling_radius: r,
        half_contact_distance: ec,
        lateral_displacement: yc,
        yaw_rate: a_v,
        radii: RollingRadii::Conical { conicity: g },
        contact_angle: Some(LeftRight::both(g)),
        ..WheelsetKinematics::default()
    })
    .unwrap();
    // spin: identical
    assert!((s.left.spin - ours.left.spin).abs() < 1e-15);
    assert!((s.right.spin - ours.right.spin).abs() < 1e-15);
    // longitudinal: conicity term identical, yaw-rate term of opposite sign
    let cone = -g * yc / r;
    assert!((ours.left.longitudinal - (cone - ec * a_v / v)).abs() < 1e-15);
    assert!((s.left.longitudinal - (cone + (yc + ec) * a_v / v)).abs() < 1e-15);
}

#[test]
fn wheel_speeds_at_free_rolling_equal_the_straight_track_result() {
    let (v, r0, lambda, y, psid): (f64, f64, f64, f64, f64) = (30.0, 0.46, 0.1, 0.003, 0.2);
    let g = lambda.atan();
    let st = creepage_straight_track(&WheelsetKinematics {
        speed: v,
        nominal_rolling_radius: r0,
        lateral_displacement: y,
        yaw_rate: psid,
        yaw_angle: 0.001,
        radii: RollingRadii::Conical { conicity: lambda },
        ..WheelsetKinematics::default()
    })
    .unwrap();
    let ws = creepage_from_wheel_speeds(&WheelSpeedKinematics {
        speed: v,
        angular_speed: LeftRight::both(v / r0),
        rolling_radius: LeftRight {
            left: r0 + lambda * y,
            right: r0 - lambda * y,
        },
        half_contact_distance: 0.75,
        lateral_velocity: 0.0,
        yaw_angle: 0.001,
        yaw_rate: psid,
        contact_angle: LeftRight::both(g),
    })
    .unwrap();
    for (a, b) in [(st.left, ws.left), (st.right, ws.right)] {
        assert!((a.longitudinal - b.longitudinal).abs() < 1e-15);
        assert!((a.lateral - b.lateral).abs() < 1e-18);
        assert!((a.spin - b.spin).abs() < 1e-14);
    }
}

#[test]
fn seed002_longitudinal_sign_and_zero_lateral_creepage() {
    // Seed 002 eq. 4: lambda_x = (r0 w - v)/v; ours xi = -lambda_x.
    // Seed 002 eq. 5 with y' = v Psi, Psi = 0.925 rad: lambda_y = 0.
    let (v, r0, w) = (10.0, 0.5, 20.5);
    let c = creepage_from_wheel_speeds(&WheelSpeedKinematics {
        speed: v,
        angular_speed: LeftRight::both(w),
        rolling_radius: LeftRight::both(r0),
        half_contact_distance: 0.75,
        lateral_velocity: v * 0.925,
        yaw_angle: 0.925,
        yaw_rate: 0.0,
        contact_angle: LeftRight::both(0.0),
    })
    .unwrap();
    let lambda_x = (r0 * w - v) / v;
    assert!((c.left.longitudinal + lambda_x).abs() < 1e-15);
    assert!(c.left.lateral.abs() < 1e-15 && c.right.lateral.abs() < 1e-15);
    // Seed 002 eq. 7: F_x = f11 lambda_x; ours -f11 xi: same force.
    let k = ConstantCoefficients::seed004();
    let f = creep_force_constant_coefficient(&k, &c.left, 1e5, 1.0).unwrap();
    assert!((f.unlimited.fx - 6.728e6 * lambda_x).abs() < 1e-6);
}

#[test]
fn seed002_total_creepage() {
    // Seed 002 eqs. 13-16: sums and root-sum-square, spin length 1 m (SI).
    let w = railcontact::creepage::WheelsetCreepages {
        left: Creepage::new(0.002, -0.001, 0.3).unwrap(),
        right: Creepage::new(-0.001, -0.001, -0.1).unwrap(),
        dimensionless_spin: None,
    };
    let t = total_creepage(&w, 1.0).unwrap();
    assert!((t.longitudinal - 0.001).abs() < 1e-18);
    assert!((t.lateral + 0.002).abs() < 1e-18);
    assert!((t.spin - 0.2).abs() < 1e-15);
    let want = (0.001f64.powi(2) + 0.002f64.powi(2) + 0.04).sqrt();
    assert!((t.magnitude - want).abs() < 1e-15);
}

#[test]
fn seed002_normal_force_at_the_coulomb_limit() {
    // Seed 002 sec. IV: mu = 0.15, f_t = -8.5622e5 -> f_n = f_t / mu, printed
    // -5.7082e6; the quotient of the printed inputs is 5.708133e6, so the
    // tolerance is the seed's rounding (2e-5 relative).
    let n = normal_load_at_adhesion_limit(-8.5622e5, 0.15).unwrap();
    assert!((n - 5.7082e6).abs() / 5.7082e6 < 2e-5);
    // At that load the same force sits exactly at the limit: mu N = |f_t|.
    let k = ConstantCoefficients::new(6.728e6, 6.728e6, 0.0, 0.0).unwrap();
    let xi = 8.5622e5 / 6.728e6;
    let r = creep_force_constant_coefficient(&k, &Creepage::new(xi, 0.0, 0.0).unwrap(), n, 0.15)
        .unwrap();
    assert!((r.adhesion_demand - 0.15).abs() < 1e-12);
}

#[test]
fn constant_coefficients_from_kalker_equal_linear_theory() {
    let contact = contact(0.007, 0.0042, 8.0e10, 0.6);
    let k = ConstantCoefficients::from_kalker(&contact).unwrap();
    let c = Creepage::new(2e-4, -3e-4, 0.4).unwrap();
    let lin = creep_force_linear(&contact, &c);
    let cc = creep_force_constant_coefficient(&k, &c, 1e5, 1.0).unwrap();
    assert!(cc.in_adhesion);
    for (a, b) in [
        (lin.fx, cc.forces.fx),
        (lin.fy, cc.forces.fy),
        (lin.mz, cc.forces.mz),
    ] {
        assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "{a} {b}");
    }
}

#[test]
fn coulomb_limit_caps_the_force_and_keeps_its_direction() {
    let k = ConstantCoefficients::seed004();
    let c = Creepage::new(0.01, 0.02, 0.0).unwrap();
    let r = creep_force_constant_coefficient(&k, &c, 1e5, 0.3).unwrap();
    assert!(!r.in_adhesion);
    let mag = r.forces.fx.hypot(r.forces.fy);
    assert!((mag - 3e4).abs() < 1e-8);
    assert!((r.adhesion_used - 0.3).abs() < 1e-15);
    let demand = 6.728e6 * (0.01f64.hypot(0.02)) / 1e5;
    assert!((r.adhesion_demand - demand).abs() < 1e-12);
    assert!((r.forces.fy / r.forces.fx - 2.0).abs() < 1e-12);
    assert!(r.forces.fx < 0.0 && r.forces.fy < 0.0);
}

#[test]
fn wheelset_constant_coefficient_errors_name_the_wheel() {
    let k = ConstantCoefficients::seed004();
    let w = railcontact::creepage::WheelsetCreepages::default();
    let e = creep_force_constant_coefficient_wheelset(
        &k,
        &w,
        LeftRight {
            left: 1e5,
            right: -1.0,
        },
        0.3,
    )
    .unwrap_err();
    assert_eq!(e.field(), "right.normal_load");
}

#[test]
fn linear_friction_power_is_the_positive_quadratic_form() {
    // Kalker's linear theory: P / V = G c^2 (c11 xi^2 + c22 eta^2 +
    // c^2 c33 phi^2); the c23 terms cancel. Relative tolerance 1e-12
    // (rounding only).
    let g = 8.2e10;
    let contact = contact(0.006, 0.0042, g, 0.7);
    let (e, kc) = (*contact.ellipse(), *contact.kalker());
    let cc = e.c();
    for (xi, eta, phi) in [
        (1e-3, 0.0, 0.0),
        (-2e-3, 1e-3, 0.5),
        (0.0, -3e-3, -1.2),
        (4e-4, 2e-4, 2.0),
    ] {
        let c = Creepage::new(xi, eta, phi).unwrap();
        let f = creep_force_linear(&contact, &c);
        let p = friction_power(&contact, &f, &c, 30.0);
        let q =
            g * cc * cc * (kc.c11 * xi * xi + kc.c22 * eta * eta + cc * cc * kc.c33 * phi * phi);
        assert!(
            (p.per_distance - q).abs() <= 1e-12 * q,
            "{} {q}",
            p.per_distance
        );
        assert!(p.power >= 0.0);
        assert!((p.power - 30.0 * q).abs() <= 1e-12 * 30.0 * q);
        assert!((p.specific - p.power / e.area()).abs() <= 1e-12 * p.specific);
    }
}

#[test]
fn saturated_longitudinal_power_is_mu_n_times_slip_speed() {
    // Full sliding: Fx = -mu N sign(xi), so P = mu N |xi| V.
    let k = ConstantCoefficients::seed004();
    let c = Creepage::new(0.05, 0.0, 0.0).unwrap();
    let r = creep_force_constant_coefficient(&k, &c, 1e5, 0.3).unwrap();
    let p = friction_power(&contact(0.006, 0.005, 8.2e10, 1.0), &r.forces, &c, 20.0);
    assert!((p.power - 0.3 * 1e5 * 0.05 * 20.0).abs() < 1e-7);
}

#[test]
fn friction_power_is_nonnegative_for_opposing_forces() {
    let k = ConstantCoefficients::new(6e6, 7e6, 2e4, 50.0).unwrap();
    let contact = contact(0.006, 0.005, 8.2e10, 1.0);
    let mut s = 0.37f64;
    for _ in 0..200 {
        // deterministic pseudo-random creepages
        s = (s * 9301.0 + 0.4927).fract();
        let xi = (s - 0.5) * 0.02;
        s = (s * 9301.0 + 0.4927).fract();
        let eta = (s - 0.5) * 0.02;
        s = (s * 9301.0 + 0.4927).fract();
        let phi = (s - 0.5) * 4.0;
        let c = Creepage::new(xi, eta, phi).unwrap();
        // -(Fx xi + Fy eta + Mz phi) = f11 xi^2 + f22 eta^2 + f33 phi^2: the
        // antisymmetric f23 coupling cancels, and the Coulomb scaling is a
        // positive factor.
        let r = creep_force_constant_coefficient(&k, &c, 1e5, 0.3).unwrap();
        let p = friction_power(&contact, &r.forces, &c, 10.0);
        assert!(p.power >= 0.0, "{c:?} {p:?}");
    }
    let p = friction_power(
        &contact,
        &CreepForces::default(),
        &Creepage::default(),
        10.0,
    );
    assert_eq!(p.power, 0.0);
}

#[test]
fn seed003_dimensionless_power_relations() {
    // Seed 003 eqs. 12-13 with the seed's example contact a = 3 mm,
    // e_e = b/a = 0.2, v = 36 km/h: P_afs = P_af / (pi e_e).
    let seed003 = contact(0.003, 0.0006, 8e10, 0.2);
    let (paf, pafs) = friction_power_dimensionless(&seed003, 500.0, 10.0).unwrap();
    assert!((paf - 500.0 / (0.003f64.powi(2) * 8e10 * 10.0)).abs() < 1e-15);
    assert!((pafs - paf / (std::f64::consts::PI * 0.2)).abs() < 1e-15 * pafs.max(1.0));
}
