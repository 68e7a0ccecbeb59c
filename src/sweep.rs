//! Saturation curves: F / (mu N) of every model against one creepage, for
//! the page's chart and the CLI's `sweep` (CSV).

use crate::case::{Case, Problem};
use crate::contact::Contact;
use crate::creepage::Creepage;
use crate::error::InputError;
use crate::fastrip::{FastripOptions, FastripSolver};
use crate::fastsim::{fastsim_curve, FastsimOptions, FastsimSolver};
use crate::fmath::Libm;
use crate::laws::{creep_force_law, LawParams};
use crate::limits::{self, Limit};
use crate::linear::creep_force_linear;
use crate::map::GridMethod;
use crate::model::{self, ModelKind};
use serde::{Deserialize, Serialize};

/// Which creepage the curve runs along.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SweepDirection {
    /// xi from `from` to `to`, eta = phi = 0; value -Fx / (mu N).
    Longitudinal,
    /// eta from `from` to `to`, xi = phi = 0; value -Fy / (mu N).
    Lateral,
    /// phi [rad/m] from `from` to `to`, xi = eta = 0; value -Fy / (mu N).
    Spin,
    /// The case's creepage (xi, eta, phi) times a factor s from `from` to
    /// `to`; value sign(s) |(Fx, Fy)| / (mu N).
    Combined,
}

impl SweepDirection {
    /// The name of the swept quantity with its unit, for column headers
    /// and axis labels.
    pub fn axis_label(&self) -> &'static str {
        match self {
            SweepDirection::Longitudinal => "longitudinal creepage xi [-]",
            SweepDirection::Lateral => "lateral creepage eta [-]",
            SweepDirection::Spin => "spin creepage phi [rad/m]",
            SweepDirection::Combined => "factor s on the case's creepage [-]",
        }
    }
}

/// A sweep: direction, range and number of points.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepSpec {
    /// The swept creepage.
    pub direction: SweepDirection,
    /// First value (creepage [-], spin [rad/m] or factor [-]).
    pub from: f64,
    /// Last value.
    pub to: f64,
    /// Number of points, 2..=2000.
    pub points: usize,
}

/// One model's curve.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Series {
    /// Model key: `linear` or a law's [`crate::laws::Law::name`].
    pub name: String,
    /// Human label with the source.
    pub label: String,
    /// F / (mu N) at each point [-] (the signed projection described by
    /// [`SweepDirection`]; `linear` is not limited to 1).
    pub values: Vec<f64>,
}

/// Saturation curves of every model along one direction.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Curves {
    /// The swept direction.
    pub direction: SweepDirection,
    /// The swept values.
    pub x: Vec<f64>,
    /// One series per model: linear theory, every law, FASTSIM.
    pub series: Vec<Series>,
}

impl Curves {
    /// The curves as CSV: a header line, then one line per point. Every
    /// header carries its unit: the swept creepage in per mille
    /// (`xi_permille`, `eta_permille`), the spin in `spin_rad_per_m`, the
    /// factor of a combined sweep as `factor_on_case` (a pure number),
    /// and each model's column `<model>_f_over_mu_n` (F / (mu N) in the
    /// swept direction, see [`curve_value`]).
    pub fn to_csv(&self) -> String {
        self.to_csv_with(&[])
    }

    /// As [`Curves::to_csv`], with further curves given at their own
    /// points (the exact theory's, computed point by point): two columns
    /// each, `<name>_<x header>` and `<name>_f_over_mu_n`, left empty past
    /// their last point.
    pub fn to_csv_with(&self, extra: &[(&str, &[(f64, f64)])]) -> String {
        let (x_name, shift) = match self.direction {
            SweepDirection::Longitudinal => ("xi_permille", 3),
            SweepDirection::Lateral => ("eta_permille", 3),
            SweepDirection::Spin => ("spin_rad_per_m", 0),
            SweepDirection::Combined => ("factor_on_case", 0),
        };
        let mut out = String::from(x_name);
        for s in &self.series {
            out.push_str(&format!(",{}_f_over_mu_n", s.name));
        }
        for (name, _) in extra {
            out.push_str(&format!(",{name}_{x_name},{name}_f_over_mu_n"));
        }
        out.push('\n');
        let rows = extra
            .iter()
            .map(|(_, p)| p.len())
            .fold(self.x.len(), usize::max);
        for i in 0..rows {
            if let Some(&x) = self.x.get(i) {
                out.push_str(&shifted(x, shift));
            }
            for s in &self.series {
                match s.values.get(i) {
                    Some(&v) => out.push_str(&format!(",{}", nine(v))),
                    None => out.push(','),
                }
            }
            for (_, points) in extra {
                match points.get(i) {
                    Some(&(x, v)) => out.push_str(&format!(",{},{}", shifted(x, shift), nine(v))),
                    None => out.push_str(",,"),
                }
            }
            out.push('\n');
        }
        out
    }
}

/// A value of F / (mu N) with nine decimals; one that rounds to zero is
/// `0.000000000`, never `-0.000000000`.
fn nine(v: f64) -> String {
    let v = if v.abs() < 5e-10 { 0.0 } else { v };
    format!("{v:.9}")
}

/// `v` times 10^shift as text, the shift done on the decimal digits of
/// its shortest text (so 0.0003 is `3e-1` per mille, not
/// 0.30000000000000004).
fn shifted(v: f64, shift: i32) -> String {
    let s = format!("{v:e}");
    match s.split_once('e') {
        Some((m, e)) if shift != 0 && v != 0.0 => match e.parse::<i32>() {
            Ok(e) => format!("{m}e{}", e + shift),
            Err(_) => s,
        },
        _ => s,
    }
}

/// The creepage at sweep value `t` (a creepage [-], a spin [rad/m] or
/// the factor on `base` of a combined sweep).
pub fn creepage_at(direction: SweepDirection, base: &Creepage, t: f64) -> Creepage {
    match direction {
        SweepDirection::Longitudinal => Creepage {
            longitudinal: t,
            lateral: 0.0,
            spin: 0.0,
        },
        SweepDirection::Lateral => Creepage {
            longitudinal: 0.0,
            lateral: t,
            spin: 0.0,
        },
        SweepDirection::Spin => Creepage {
            longitudinal: 0.0,
            lateral: 0.0,
            spin: t,
        },
        SweepDirection::Combined => Creepage {
            longitudinal: base.longitudinal * t,
            lateral: base.lateral * t,
            spin: base.spin * t,
        },
    }
}

/// F / (mu N) as the curve shows it (see [`SweepDirection`]).
pub fn curve_value(direction: SweepDirection, fx: f64, fy: f64, t: f64, mu_n: f64) -> f64 {
    let v = match direction {
        SweepDirection::Longitudinal => -fx / mu_n,
        SweepDirection::Lateral | SweepDirection::Spin => -fy / mu_n,
        SweepDirection::Combined => fx.hypot_libm(fy) / mu_n * t.signum(),
    };
    // No "-0" in tables and CSV.
    v + 0.0
}

/// The range of a sweep's ends, as a [`Limit`] naming `field`: the
/// creepage's own range, or +/-1000 for the factor of a combined sweep.
pub fn end_limit(direction: SweepDirection, field: &'static str) -> Limit {
    let base = match direction {
        SweepDirection::Longitudinal => limits::LONGITUDINAL_CREEPAGE,
        SweepDirection::Lateral => limits::LATERAL_CREEPAGE,
        SweepDirection::Spin => limits::SPIN_CREEPAGE,
        SweepDirection::Combined => Limit {
            symbol: "factor",
            unit: "",
            min: -1e3,
            max: 1e3,
            ..limits::SPIN_CREEPAGE
        },
    };
    Limit { field, ..base }
}

/// Checks a sweep against the creepage of the case it runs on.
///
/// # Errors
/// [`InputError::OutOfRange`] naming `sweep.from`, `sweep.to` or
/// `sweep.points`; [`InputError::Invalid`] naming `creepage` for a combined
/// sweep of a zero creepage.
pub fn check_sweep(spec: &SweepSpec, base: &Creepage) -> Result<(), InputError> {
    end_limit(spec.direction, "sweep.from").check(spec.from)?;
    end_limit(spec.direction, "sweep.to").check(spec.to)?;
    limits::SWEEP_POINTS.check_count(spec.points)?;
    if spec.direction == SweepDirection::Combined {
        if base.longitudinal == 0.0 && base.lateral == 0.0 && base.spin == 0.0 {
            return Err(InputError::Invalid {
                field: "creepage".into(),
                message: "a combined sweep scales the case's creepage, which is zero".into(),
            });
        }
        for (t, field) in [(spec.from, "sweep.from"), (spec.to, "sweep.to")] {
            if creepage_at(spec.direction, base, t).validated().is_err() {
                return Err(InputError::OutOfRange {
                    field: field.into(),
                    value: t,
                    allowed: "a factor keeping -1 <= xi, eta <= 1 and |phi| <= 1000 rad/m".into(),
                });
            }
        }
    }
    Ok(())
}

/// The sweep values: `points` from `from` to `to`.
pub fn sweep_values(spec: &SweepSpec) -> Vec<f64> {
    let n = spec.points.max(2);
    (0..n)
        .map(|i| spec.from + (spec.to - spec.from) * i as f64 / (n - 1) as f64)
        .collect()
}

/// The saturation curves of linear theory, every law and FASTSIM (on the
/// case's grid) for `case`.
///
/// # Errors
/// Any error of [`Case::resolve`] or [`check_sweep`].
pub fn saturation_curves(case: &Case, spec: &SweepSpec) -> Result<Curves, InputError> {
    curves(&case.resolve()?, spec, &mut FastsimSolver::new())
}

/// As [`saturation_curves`] for a validated problem, reusing a FASTSIM
/// workspace.
///
/// # Errors
/// [`check_sweep`]'s.
pub fn curves(
    problem: &Problem,
    spec: &SweepSpec,
    solver: &mut FastsimSolver,
) -> Result<Curves, InputError> {
    curves_cached(problem, spec, solver, &mut CurveCache::default())
}

/// What the curves are computed from. Each model's curve depends on a
/// part of it only: every one on the contact and the sweep, a combined
/// sweep's on the case's creepage too (a pure sweep sets the other two
/// creepages to zero), a law's on the rolling speed and the law
/// constants, FASTSIM's on its grid, FaStrip's on its options.
#[derive(Debug, Clone, PartialEq)]
struct CurveInputs {
    contact: Contact,
    spec: SweepSpec,
    base: Option<Creepage>,
    speed: f64,
    laws: LawParams,
    fastsim: FastsimOptions,
    fastrip: Option<FastripOptions>,
}

impl CurveInputs {
    fn of(problem: &Problem, spec: &SweepSpec) -> Self {
        CurveInputs {
            contact: *problem.contact(),
            spec: *spec,
            base: (spec.direction == SweepDirection::Combined).then(|| *problem.creepage()),
            speed: problem.speed(),
            laws: *problem.laws(),
            fastsim: *problem.fastsim(),
            fastrip: problem.fastrip().copied(),
        }
    }

    /// Whether model `kind`'s curve for `self` is the one for `other`.
    fn same_for(&self, other: &CurveInputs, kind: ModelKind) -> bool {
        let common =
            self.contact == other.contact && self.spec == other.spec && self.base == other.base;
        common
            && match kind {
                ModelKind::Linear | ModelKind::Exact => true,
                ModelKind::Law(_) => self.speed == other.speed && self.laws == other.laws,
                ModelKind::Fastsim => self.fastsim == other.fastsim,
                ModelKind::Fastrip => self.fastrip == other.fastrip,
            }
    }
}

/// The last curves and what they were computed from, so that a model's
/// curve whose inputs did not change is taken over instead of computed
/// again (the page's update: a creepage slider leaves every curve of a
/// pure sweep as it was, a FASTSIM grid change every curve but FASTSIM's).
/// The curves are the ones [`curves`] computes, bit for bit.
#[derive(Debug, Default)]
pub struct CurveCache {
    last: Option<(CurveInputs, Curves)>,
    reused: usize,
}

impl CurveCache {
    /// How many curves the last call took over unchanged.
    pub fn reused(&self) -> usize {
        self.reused
    }
}

/// As [`curves`], taking over from `cache` every curve whose inputs did
/// not change since the call that filled it.
///
/// # Errors
/// [`check_sweep`]'s.
pub fn curves_cached(
    problem: &Problem,
    spec: &SweepSpec,
    solver: &mut FastsimSolver,
    cache: &mut CurveCache,
) -> Result<Curves, InputError> {
    let base = problem.creepage();
    check_sweep(spec, base)?;
    let contact = problem.contact();
    let inputs = CurveInputs::of(problem, spec);
    let x = sweep_values(spec);
    let mu_n = contact.mu_n();
    let mut reused = 0;
    let mut series = Vec::with_capacity(model::MODELS.len());
    for m in &model::MODELS {
        let kept = cache.last.as_ref().and_then(|(was, curves)| {
            inputs
                .same_for(was, m.kind)
                .then(|| curves.series.iter().find(|s| s.name == m.key))
                .flatten()
        });
        if let Some(s) = kept {
            reused += 1;
            series.push(s.clone());
            continue;
        }
        let values = match m.kind {
            ModelKind::Linear => x
                .iter()
                .map(|&t| {
                    let f = creep_force_linear(contact, &creepage_at(spec.direction, base, t));
                    curve_value(spec.direction, f.fx, f.fy, t, mu_n)
                })
                .collect(),
            ModelKind::Law(law) => x
                .iter()
                .map(|&t| {
                    let c = creepage_at(spec.direction, base, t);
                    creep_force_law(law, contact, &c, problem.speed(), problem.laws())
                        .map(|f| curve_value(spec.direction, f.fx, f.fy, t, mu_n))
                })
                .collect::<Result<Vec<f64>, InputError>>()?,
            // FASTSIM: the curve scales a unit creepage in the swept
            // direction (or the case's creepage for a combined sweep) by
            // each x.
            ModelKind::Fastsim => {
                let unit = creepage_at(spec.direction, base, 1.0);
                fastsim_curve(solver, contact, &unit, problem.fastsim(), &x)?
                    .iter()
                    .zip(&x)
                    .map(|(pt, &t)| {
                        curve_value(spec.direction, pt.result.fx, pt.result.fy, t, mu_n)
                    })
                    .collect()
            }
            // FaStrip when the case asks for it (its `fastrip` section):
            // one solve per point, on one workspace.
            ModelKind::Fastrip => match problem.fastrip() {
                Some(options) => {
                    let mut fastrip = FastripSolver::new();
                    x.iter()
                        .map(|&t| {
                            let c = creepage_at(spec.direction, base, t);
                            let r = fastrip.solve_checked(contact, &c, options);
                            curve_value(spec.direction, r.fx, r.fy, t, mu_n)
                        })
                        .collect()
                }
                None => continue,
            },
            // The exact theory's curve is computed point by point on
            // request (the page's worker), not here.
            ModelKind::Exact => continue,
        };
        series.push(Series {
            name: m.key.into(),
            label: m.label.into(),
            values,
        });
    }
    let curves = Curves {
        direction: spec.direction,
        x,
        series,
    };
    cache.last = Some((inputs, curves.clone()));
    cache.reused = reused;
    Ok(curves)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::case::parse_case;

    fn case() -> Case {
        parse_case(
            r#"{"normal_load": 1e5, "friction": 0.3,
                "material": {"shear_modulus": 8.2e10, "poisson_ratio": 0.25},
                "contact": {"semi_axes": {"a": 0.006, "b": 0.006}},
                "creepage": {"longitudinal": 0.001, "lateral": 0.0005}}"#,
        )
        .unwrap()
    }

    /// The cache hands back exactly what a fresh computation gives, and
    /// takes over just the curves whose inputs did not change.
    #[test]
    fn cached_curves_are_the_fresh_ones_and_reuse_only_unchanged_inputs() {
        let pure = SweepSpec {
            direction: SweepDirection::Longitudinal,
            from: 0.0,
            to: 0.01,
            points: 21,
        };
        let combined = SweepSpec {
            direction: SweepDirection::Combined,
            from: 0.0,
            to: 3.0,
            points: 21,
        };
        let with = |edit: &dyn Fn(&mut Case)| {
            let mut c = case();
            edit(&mut c);
            c.resolve().unwrap()
        };
        let n = crate::laws::ALL_LAWS.len() + 2;
        let laws = crate::laws::ALL_LAWS.len();
        // (problem, sweep, curves taken over from the call before)
        let steps: Vec<(Problem, SweepSpec, usize)> = vec![
            (with(&|_| {}), pure, 0),
            // A pure sweep does not see the case's creepage.
            (with(&|c| c.creepage.longitudinal = 0.004), pure, n),
            (with(&|c| c.creepage.spin = 0.2), pure, n),
            // A finer FASTSIM grid: every curve but FASTSIM's.
            (
                with(&|c| {
                    c.creepage.spin = 0.2;
                    c.fastsim = FastsimOptions {
                        nx: 30,
                        ny: 30,
                        ..FastsimOptions::default()
                    }
                }),
                pure,
                n - 1,
            ),
            // The load changes the contact: nothing is taken over.
            (with(&|c| c.normal_load = 8e4), pure, 0),
            // The speed: every curve but the laws'.
            (
                with(&|c| {
                    c.normal_load = 8e4;
                    c.speed = 30.0
                }),
                pure,
                n - laws,
            ),
            // Another sweep, then a combined sweep's creepage.
            (with(&|c| c.normal_load = 8e4), combined, 0),
            (
                with(&|c| {
                    c.normal_load = 8e4;
                    c.creepage.lateral = 0.001
                }),
                combined,
                0,
            ),
        ];
        let mut cache = CurveCache::default();
        let mut cached_solver = FastsimSolver::new();
        for (k, (problem, spec, reused)) in steps.iter().enumerate() {
            let cached = curves_cached(problem, spec, &mut cached_solver, &mut cache).unwrap();
            let fresh = curves(problem, spec, &mut FastsimSolver::new()).unwrap();
            assert_eq!(cached, fresh, "step {k}");
            assert_eq!(cache.reused(), *reused, "step {k}");
        }
    }

    #[test]
    fn curves_start_at_zero_follow_linear_theory_and_saturate() {
        let spec = SweepSpec {
            direction: SweepDirection::Longitudinal,
            from: 0.0,
            to: 0.05,
            points: 101,
        };
        let c = saturation_curves(&case(), &spec).unwrap();
        assert_eq!(c.series.len(), crate::laws::ALL_LAWS.len() + 2);
        let lin = &c.series[0];
        for s in &c.series {
            assert_eq!(s.values[0], 0.0, "{}", s.name);
            // Slope at the first step: within 5% of linear theory (the laws
            // bend over already at xi = 5e-4, u = 0.2).
            if s.name != "polach2005" {
                let ratio = s.values[1] / lin.values[1];
                assert!((ratio - 1.0).abs() < 0.1, "{}: {ratio}", s.name);
            }
            if s.name != "linear" {
                assert!(s.values.iter().all(|&v| v <= 1.0 + 1e-12), "{}", s.name);
            }
            // Polach 2005's friction falls with the slip velocity (1 m/s
            // here), so it ends lower; the others approach mu N.
            if s.name != "linear" && s.name != "polach2005" {
                assert!(
                    s.values[100] > 0.8,
                    "{} saturates: {}",
                    s.name,
                    s.values[100]
                );
            }
        }
    }

    #[test]
    fn combined_sweep_is_odd_and_needs_a_creepage() {
        let spec = SweepSpec {
            direction: SweepDirection::Combined,
            from: -4.0,
            to: 4.0,
            points: 9,
        };
        let c = saturation_curves(&case(), &spec).unwrap();
        for s in &c.series {
            assert!((s.values[0] + s.values[8]).abs() < 1e-12, "{}", s.name);
        }
        let mut zero = case();
        zero.creepage = Creepage::default();
        assert_eq!(
            saturation_curves(&zero, &spec).unwrap_err().field(),
            "creepage"
        );
    }

    #[test]
    fn bad_sweeps_name_their_field() {
        let mut spec = SweepSpec {
            direction: SweepDirection::Lateral,
            from: 0.0,
            to: 2.0,
            points: 10,
        };
        assert_eq!(
            saturation_curves(&case(), &spec).unwrap_err().field(),
            "sweep.to"
        );
        spec.to = 0.01;
        spec.points = 1;
        assert_eq!(
            saturation_curves(&case(), &spec).unwrap_err().field(),
            "sweep.points"
        );
        spec.points = 10;
        spec.from = f64::NAN;
        assert_eq!(
            saturation_curves(&case(), &spec).unwrap_err().field(),
            "sweep.from"
        );
    }

    #[test]
    fn csv_has_one_column_per_model() {
        let spec = SweepSpec {
            direction: SweepDirection::Spin,
            from: 0.0,
            to: 2.0,
            points: 5,
        };
        let csv = saturation_curves(&case(), &spec).unwrap().to_csv();
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 6);
        assert!(
            lines[0].starts_with("spin_rad_per_m,linear_f_over_mu_n,vermeulen_johnson_f_over_mu_n")
        );
        assert_eq!(lines[1].split(',').count(), crate::laws::ALL_LAWS.len() + 3);
        assert!(lines[0].ends_with(",fastsim_f_over_mu_n"));
    }

    /// Per mille by a decimal shift of the text: the CSV's creepages read
    /// back to the SI values divided by 1000 exactly as typed.
    #[test]
    fn csv_gives_creepages_in_per_mille_and_extra_curves_their_own_points() {
        assert_eq!(shifted(0.0003, 3), "3e-1");
        assert_eq!(shifted(0.0, 3), "0e0");
        assert_eq!(shifted(1.2345e-3, 3), "1.2345e0");
        assert_eq!(nine(-1e-12), "0.000000000");
        assert_eq!(nine(-0.25), "-0.250000000");
        let spec = SweepSpec {
            direction: SweepDirection::Longitudinal,
            from: 0.0,
            to: 0.01,
            points: 3,
        };
        let c = saturation_curves(&case(), &spec).unwrap();
        let csv = c.to_csv_with(&[("exact", &[(0.0, 0.0), (0.01, 0.9)])]);
        let lines: Vec<&str> = csv.lines().collect();
        assert!(lines[0].starts_with("xi_permille,linear_f_over_mu_n,"));
        assert!(lines[0].ends_with(",fastsim_f_over_mu_n,exact_xi_permille,exact_f_over_mu_n"));
        assert!(lines[1].starts_with("0e0,"));
        assert!(lines[2].starts_with("5e0,"), "{}", lines[2]);
        assert!(lines[2].ends_with(",1e1,0.900000000"), "{}", lines[2]);
        assert!(
            lines[3].ends_with(",,"),
            "no third exact point: {}",
            lines[3]
        );
        let n = lines[0].split(',').count();
        assert!(lines.iter().all(|l| l.split(',').count() == n));
    }
}
