//! One table of the input quantities: the field path as the case writes
//! it, the allowed range, the default, the SI unit, a label, and how the
//! page shows it (display unit, slider range). Every range check of the
//! library, the CLI and the page goes through [`Limit::check`] (or
//! [`Limit::check_count`]) of an entry here, and the page reads the same
//! entries through the wasm module ([`page_fields`]), so a range is
//! written once.
//!
//! ```
//! use railcontact::limits::FRICTION;
//! assert_eq!(FRICTION.check(0.3), Ok(0.3));
//! let e = FRICTION.check(3.0).unwrap_err();
//! assert_eq!(e.to_string(), "friction = 3 is out of range: allowed 1e-4 <= mu <= 2");
//! ```

use crate::error::InputError;
use serde::Serialize;

/// How the bounds of a [`Limit`] apply.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Bounds {
    /// min <= v <= max.
    Closed,
    /// min < v <= max.
    OpenBelow,
    /// min <= |v| <= max, either sign (a radius: convex > 0, concave < 0).
    Magnitude,
}

/// How the page shows a quantity: its display unit and slider.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Display {
    /// Display unit, e.g. `kN` (empty for a pure number).
    pub unit: &'static str,
    /// SI value of one display unit (kN: 1e3).
    pub factor: f64,
    /// Slider start, in display units.
    pub slider_min: f64,
    /// Slider end, in display units.
    pub slider_max: f64,
    /// Slider step, in display units (ignored for a log slider).
    pub step: f64,
    /// True for a logarithmic slider.
    pub log: bool,
}

/// One input quantity.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Limit {
    /// Dotted path in the case, e.g. `creepage.spin`.
    pub field: &'static str,
    /// What it is, for labels and messages.
    pub label: &'static str,
    /// The symbol of the allowed-range text, e.g. `mu`.
    pub symbol: &'static str,
    /// SI unit (empty for a pure number).
    pub unit: &'static str,
    /// Lower bound (SI).
    pub min: f64,
    /// Upper bound (SI).
    pub max: f64,
    /// How the bounds apply.
    pub bounds: Bounds,
    /// True for a whole number (grid sizes, point counts).
    pub integer: bool,
    /// The value a case gets when it leaves the field out (None: required,
    /// or a section whose absence means something else, see the schema).
    pub default: Option<f64>,
    /// True when the field may be null (a flat surface).
    pub nullable: bool,
    /// How the page shows it, for the quantities the page has an input for.
    pub display: Option<Display>,
}

/// Writes a bound the way the allowed-range texts do: `0.5`, `2`, `150`,
/// `1e-4`, `1e7`.
pub fn format_bound(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 {
        "0".into()
    } else if (1e-2..1e4).contains(&a) {
        // Shortest round-trip text, trimmed of float noise.
        let s = format!("{v}");
        if s.len() > 12 {
            format!("{v:.6}")
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string()
        } else {
            s
        }
    } else {
        format!("{v:e}")
    }
}

impl Limit {
    const fn base(field: &'static str, label: &'static str, symbol: &'static str) -> Limit {
        Limit {
            field,
            label,
            symbol,
            unit: "",
            min: 0.0,
            max: 0.0,
            bounds: Bounds::Closed,
            integer: false,
            default: None,
            nullable: false,
            display: None,
        }
    }

    /// The allowed range in words, e.g. `1e-3 N <= N <= 1e7 N`.
    pub fn allowed(&self) -> String {
        let u = if self.unit.is_empty() {
            String::new()
        } else {
            format!(" {}", self.unit)
        };
        let (lo, hi) = (format_bound(self.min), format_bound(self.max));
        let s = self.symbol;
        let mut text = match self.bounds {
            Bounds::Closed => format!("{lo}{u} <= {s} <= {hi}{u}"),
            Bounds::OpenBelow => format!("{lo}{u} < {s} <= {hi}{u}"),
            Bounds::Magnitude => {
                format!("{lo}{u} <= |{s}| <= {hi}{u} (convex > 0, concave < 0)")
            }
        };
        if self.integer {
            text.push_str(", a whole number");
        }
        if self.nullable {
            text.push_str(", or null for flat");
        }
        text
    }

    /// True when `v` is finite and within the bounds.
    pub fn contains(&self, v: f64) -> bool {
        if !v.is_finite() {
            return false;
        }
        match self.bounds {
            Bounds::Closed => v >= self.min && v <= self.max,
            Bounds::OpenBelow => v > self.min && v <= self.max,
            Bounds::Magnitude => v.abs() >= self.min && v.abs() <= self.max,
        }
    }

    /// The error for the value `v` of this field.
    pub fn error(&self, v: f64) -> InputError {
        InputError::OutOfRange {
            field: self.field.into(),
            value: v,
            allowed: self.allowed().into(),
        }
    }

    /// Checks a value.
    ///
    /// # Errors
    /// [`InputError::OutOfRange`] naming [`Limit::field`] when `v` is NaN,
    /// infinite or outside the bounds.
    pub fn check(&self, v: f64) -> Result<f64, InputError> {
        if self.contains(v) && (!self.integer || v.fract() == 0.0) {
            Ok(v)
        } else {
            Err(self.error(v))
        }
    }

    /// Checks a count (a grid size or a number of points).
    ///
    /// # Errors
    /// As [`Limit::check`].
    pub fn check_count(&self, n: usize) -> Result<usize, InputError> {
        self.check(n as f64).map(|_| n)
    }

    /// The default as a count (for integer quantities).
    pub fn default_count(&self) -> usize {
        self.default.unwrap_or(0.0) as usize
    }
}

const fn display(unit: &'static str, factor: f64, min: f64, max: f64, step: f64) -> Display {
    Display {
        unit,
        factor,
        slider_min: min,
        slider_max: max,
        step,
        log: false,
    }
}

const fn range(mut l: Limit, unit: &'static str, min: f64, max: f64) -> Limit {
    l.unit = unit;
    l.min = min;
    l.max = max;
    l
}

const fn with_default(mut l: Limit, v: f64) -> Limit {
    l.default = Some(v);
    l
}

const fn shown(mut l: Limit, d: Display) -> Limit {
    l.display = Some(d);
    l
}

const fn open_below(mut l: Limit) -> Limit {
    l.bounds = Bounds::OpenBelow;
    l
}

const fn integer(mut l: Limit) -> Limit {
    l.integer = true;
    l
}

const fn radius(field: &'static str, label: &'static str, d: Display) -> Limit {
    let mut l = range(Limit::base(field, label, "R"), "m", 1e-3, 1e4);
    l.bounds = Bounds::Magnitude;
    l.nullable = true;
    l.display = Some(d);
    l
}

// ---- material ----

/// Shear modulus G \[Pa\] (both bodies).
pub const SHEAR_MODULUS: Limit = shown(
    range(
        Limit::base("material.shear_modulus", "Shear modulus G", "G"),
        "Pa",
        1e6,
        1e12,
    ),
    display("GPa", 1e9, 20.0, 120.0, 0.5),
);
/// Young's modulus E \[Pa\] (both bodies), instead of G. The range keeps
/// G = E / (2 (1 + nu)) within [`SHEAR_MODULUS`] for every nu.
pub const YOUNGS_MODULUS: Limit = shown(
    with_default(
        range(
            Limit::base("material.youngs_modulus", "Young's modulus E", "E"),
            "Pa",
            3e6,
            2e12,
        ),
        2.1e11,
    ),
    display("GPa", 1e9, 50.0, 300.0, 1.0),
);
/// Poisson's ratio nu [-].
pub const POISSON_RATIO: Limit = shown(
    with_default(
        range(
            Limit::base("material.poisson_ratio", "Poisson's ratio ν", "nu"),
            "",
            0.0,
            0.5,
        ),
        0.28,
    ),
    display("", 1.0, 0.0, 0.5, 0.01),
);

// ---- load, friction, speed ----

/// Normal load N \[N\] (required). Below 1e-3 N, mu N underflows.
pub const NORMAL_LOAD: Limit = shown(
    range(
        Limit::base("normal_load", "Normal load N", "N"),
        "N",
        1e-3,
        1e7,
    ),
    display("kN", 1e3, 1.0, 300.0, 1.0),
);
/// Friction coefficient mu [-]: one range for every model.
pub const FRICTION: Limit = shown(
    with_default(
        range(
            Limit::base("friction", "Friction coefficient μ", "mu"),
            "",
            1e-4,
            2.0,
        ),
        0.3,
    ),
    display("", 1.0, 0.01, 1.0, 0.01),
);
/// Rolling speed V [m/s] (the rail speed record is about 160 m/s).
pub const SPEED: Limit = shown(
    with_default(
        range(Limit::base("speed", "Rolling speed V", "V"), "m/s", 0.0, 200.0),
        20.0,
    ),
    display("m/s", 1.0, 0.0, 160.0, 0.5),
);

// ---- creepages ----

/// Longitudinal creepage xi [-].
pub const LONGITUDINAL_CREEPAGE: Limit = shown(
    with_default(
        range(
            Limit::base("creepage.longitudinal", "Longitudinal creepage ξ", "xi"),
            "",
            -1.0,
            1.0,
        ),
        0.0,
    ),
    display("‰", 1e-3, -20.0, 20.0, 0.05),
);
/// Lateral creepage eta [-].
pub const LATERAL_CREEPAGE: Limit = shown(
    with_default(
        range(
            Limit::base("creepage.lateral", "Lateral creepage η", "eta"),
            "",
            -1.0,
            1.0,
        ),
        0.0,
    ),
    display("‰", 1e-3, -20.0, 20.0, 0.05),
);
/// Spin creepage phi [rad/m].
pub const SPIN_CREEPAGE: Limit = shown(
    with_default(
        range(
            Limit::base("creepage.spin", "Spin creepage φ", "phi"),
            "rad/m",
            -1000.0,
            1000.0,
        ),
        0.0,
    ),
    display("rad/m", 1.0, -10.0, 10.0, 0.01),
);

// ---- the contact ----

/// Semi-axis a along the rolling direction \[m\].
pub const SEMI_AXIS_A: Limit = shown(
    range(
        Limit::base("contact.semi_axes.a", "Semi-axis a (rolling direction)", "a"),
        "m",
        1e-6,
        1.0,
    ),
    display("mm", 1e-3, 0.5, 30.0, 0.1),
);
/// Lateral semi-axis b \[m\].
pub const SEMI_AXIS_B: Limit = shown(
    range(
        Limit::base("contact.semi_axes.b", "Semi-axis b (lateral)", "b"),
        "m",
        1e-6,
        1.0,
    ),
    display("mm", 1e-3, 0.5, 30.0, 0.1),
);
/// Gap curvature A along x [1/m].
pub const CURVATURE_A: Limit = range(
    Limit::base("contact.curvatures.a", "Gap curvature A (rolling direction)", "A"),
    "1/m",
    1e-3,
    1e4,
);
/// Gap curvature B along y [1/m].
pub const CURVATURE_B: Limit = range(
    Limit::base("contact.curvatures.b", "Gap curvature B (lateral)", "B"),
    "1/m",
    1e-3,
    1e4,
);
/// Wheel rolling radius \[m\].
pub const WHEEL_ROLLING_RADIUS: Limit = radius(
    "contact.radii.wheel_rolling",
    "Wheel rolling radius",
    display("mm", 1e-3, 200.0, 700.0, 1.0),
);
/// Wheel profile radius in the lateral plane \[m\].
pub const WHEEL_TRANSVERSE_RADIUS: Limit = radius(
    "contact.radii.wheel_transverse",
    "Wheel profile radius (empty: flat; concave < 0)",
    display("mm", 1e-3, -1000.0, 1000.0, 1.0),
);
/// Rail head profile radius \[m\].
pub const RAIL_TRANSVERSE_RADIUS: Limit = radius(
    "contact.radii.rail_transverse",
    "Rail head radius (empty: flat)",
    display("mm", 1e-3, 10.0, 1000.0, 1.0),
);
/// Rail radius along the track \[m\].
pub const RAIL_LONGITUDINAL_RADIUS: Limit = radius(
    "contact.radii.rail_longitudinal",
    "Rail radius along the track (empty: straight)",
    display("mm", 1e-3, 1e4, 1e7, 1000.0),
);
/// The ratio b/a [-] of the shape description.
pub const B_OVER_A: Limit = shown(
    range(
        Limit::base("contact.shape.b_over_a", "b/a: lateral over rolling semi-axis", "b/a"),
        "",
        0.01,
        100.0,
    ),
    Display {
        unit: "",
        factor: 1.0,
        slider_min: 0.1,
        slider_max: 10.0,
        step: 0.001,
        log: true,
    },
);
/// The curvature sum A + B [1/m] of the shape description.
pub const CURVATURE_SUM: Limit = shown(
    range(
        Limit::base("contact.shape.curvature_sum", "Curvature sum A + B", "A + B"),
        "1/m",
        2e-3,
        2e4,
    ),
    display("1/m", 1.0, 0.5, 50.0, 0.01),
);

// ---- grids and solver options ----

/// FASTSIM elements per strip along x.
pub const FASTSIM_NX: Limit = shown(
    integer(with_default(
        range(
            Limit::base("fastsim.nx", "FASTSIM elements per strip", "nx"),
            "",
            1.0,
            1000.0,
        ),
        50.0,
    )),
    display("", 1.0, 10.0, 200.0, 1.0),
);
/// FASTSIM strips across y.
pub const FASTSIM_NY: Limit = integer(with_default(
    range(
        Limit::base("fastsim.ny", "FASTSIM strips", "ny"),
        "",
        1.0,
        1000.0,
    ),
    50.0,
));
/// Exact theory: elements per side.
pub const EXACT_N: Limit = shown(
    integer(with_default(
        range(
            Limit::base("exact.n", "Exact theory elements per side", "n"),
            "",
            2.0,
            120.0,
        ),
        40.0,
    )),
    display("", 1.0, 10.0, 80.0, 1.0),
);
/// Exact theory: largest number of Gauss-Seidel sweeps.
pub const EXACT_MAX_ITERATIONS: Limit = integer(with_default(
    range(
        Limit::base("exact.max_iterations", "Largest number of sweeps", "max_iterations"),
        "",
        1.0,
        1e5,
    ),
    500.0,
));
/// Exact theory: stopping tolerance (largest traction change over mu p0).
pub const EXACT_TOLERANCE: Limit = with_default(
    range(
        Limit::base("exact.tolerance", "Stopping tolerance", "tolerance"),
        "",
        1e-15,
        0.1,
    ),
    1e-5,
);
/// Points of the surface-stress profile.
pub const STRESS_POINTS: Limit = integer(with_default(
    range(
        Limit::base("stress.points", "Points of the stress profile", "points"),
        "",
        2.0,
        401.0,
    ),
    41.0,
));

// ---- saturation-law constants ----

/// Polach 2005: reduction kA of the initial slope [-].
pub const POLACH_K_A: Limit = open_below(with_default(
    range(
        Limit::base("laws.polach2005.k_a", "Polach kA", "kA"),
        "",
        0.0,
        1.0,
    ),
    1.0,
));
/// Polach 2005: reduction kS in the slip area [-] (also kS <= kA).
pub const POLACH_K_S: Limit = open_below(with_default(
    range(
        Limit::base("laws.polach2005.k_s", "Polach kS", "kS"),
        "",
        0.0,
        1.0,
    ),
    0.4,
));
/// Polach 2005: the ratio A = mu_inf / mu0 [-].
pub const POLACH_A_RATIO: Limit = open_below(with_default(
    range(
        Limit::base("laws.polach2005.a_ratio", "Polach A = μ∞/μ0", "A"),
        "",
        0.0,
        1.0,
    ),
    0.4,
));
/// Polach 2005: the decay B of the friction with slip velocity [s/m].
pub const POLACH_B: Limit = with_default(
    range(
        Limit::base("laws.polach2005.b", "Polach B", "B"),
        "s/m",
        0.0,
        100.0,
    ),
    0.6,
);

// ---- sweeps ----

/// Points of a saturation curve.
pub const SWEEP_POINTS: Limit = integer(with_default(
    range(
        Limit::base("sweep.points", "Points per curve", "points"),
        "",
        2.0,
        2000.0,
    ),
    100.0,
));

/// Every quantity of this table, for the page and for tests.
pub const ALL: &[Limit] = &[
    SHEAR_MODULUS,
    YOUNGS_MODULUS,
    POISSON_RATIO,
    NORMAL_LOAD,
    FRICTION,
    SPEED,
    LONGITUDINAL_CREEPAGE,
    LATERAL_CREEPAGE,
    SPIN_CREEPAGE,
    SEMI_AXIS_A,
    SEMI_AXIS_B,
    CURVATURE_A,
    CURVATURE_B,
    WHEEL_ROLLING_RADIUS,
    WHEEL_TRANSVERSE_RADIUS,
    RAIL_TRANSVERSE_RADIUS,
    RAIL_LONGITUDINAL_RADIUS,
    B_OVER_A,
    CURVATURE_SUM,
    FASTSIM_NX,
    FASTSIM_NY,
    EXACT_N,
    EXACT_MAX_ITERATIONS,
    EXACT_TOLERANCE,
    STRESS_POINTS,
    POLACH_K_A,
    POLACH_K_S,
    POLACH_A_RATIO,
    POLACH_B,
    SWEEP_POINTS,
];

/// The entry of a field path, if the table has one.
pub fn limit(field: &str) -> Option<&'static Limit> {
    ALL.iter().find(|l| l.field == field)
}

/// The quantities the page has an input for (those with a [`Display`]).
pub fn page_fields() -> impl Iterator<Item = &'static Limit> {
    ALL.iter().filter(|l| l.display.is_some())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn allowed_texts_read_as_before() {
        assert_eq!(POISSON_RATIO.allowed(), "0 <= nu <= 0.5");
        assert_eq!(NORMAL_LOAD.allowed(), "1e-3 N <= N <= 1e7 N");
        assert_eq!(SPEED.allowed(), "0 m/s <= V <= 200 m/s");
        assert_eq!(EXACT_N.allowed(), "2 <= n <= 120, a whole number");
        assert!(WHEEL_ROLLING_RADIUS.allowed().contains("or null for flat"));
    }

    #[test]
    fn non_finite_values_are_out_of_range() {
        for l in ALL {
            for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
                let e = l.check(v).unwrap_err();
                assert_eq!(e.field(), l.field);
            }
        }
    }

    #[test]
    fn bounds_are_inclusive_as_stated() {
        assert!(FRICTION.check(1e-4).is_ok() && FRICTION.check(2.0).is_ok());
        assert!(FRICTION.check(0.0).is_err());
        assert!(POLACH_K_A.check(0.0).is_err() && POLACH_K_A.check(1.0).is_ok());
        assert!(WHEEL_TRANSVERSE_RADIUS.check(-0.5).is_ok());
        assert!(WHEEL_TRANSVERSE_RADIUS.check(1e-4).is_err());
        assert!(FASTSIM_NX.check(2.5).is_err());
    }

    #[test]
    fn defaults_and_sliders_lie_in_range() {
        for l in ALL {
            if let Some(d) = l.default {
                assert!(l.contains(d), "{}: default {d}", l.field);
            }
            if let Some(d) = l.display {
                for s in [d.slider_min, d.slider_max] {
                    assert!(l.contains(s * d.factor), "{}: slider end {s}", l.field);
                }
            }
        }
        let mut fields: Vec<_> = ALL.iter().map(|l| l.field).collect();
        fields.sort_unstable();
        fields.dedup();
        assert_eq!(fields.len(), ALL.len(), "one entry per field");
    }
}
