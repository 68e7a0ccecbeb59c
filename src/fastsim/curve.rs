//! Saturation curves by FASTSIM: one geometry, many creepages.

use super::{FastsimOptions, FastsimResult, FastsimSolver};
use crate::contact::Contact;
use crate::creepage::Creepage;
use crate::error::{out_of_range, InputError};
use crate::map::{CheckedOptions, GridMethod};
use serde::{Deserialize, Serialize};

/// One point of a saturation curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct FastsimCurvePoint {
    /// The factor applied to the input creepage [-].
    pub scale: f64,
    /// The creepage solved (input creepage times `scale`).
    pub creepage: Creepage,
    /// The totals.
    pub result: FastsimResult,
}

/// Largest number of points of [`fastsim_curve`].
pub const MAX_CURVE_POINTS: usize = 100_000;

/// A saturation curve: FASTSIM at the creepages `unit * s` for each s in
/// `scales`, reusing the workspace (the geometry is built once; the map
/// holds the last point).
///
/// ```
/// use railcontact::contact::Contact;
/// use railcontact::creepage::Creepage;
/// use railcontact::fastsim::{fastsim_curve, FastsimOptions, FastsimSolver};
/// use railcontact::hertz::ContactEllipse;
/// use railcontact::material::Material;
/// let m = Material::from_shear(8.2e10, 0.25).unwrap();
/// let contact = Contact::new(m, ContactEllipse::new(0.006, 0.006).unwrap(), 1e5, 0.3).unwrap();
/// let unit = Creepage::new(1e-2, 0.0, 0.0).unwrap();
/// let scales: Vec<f64> = (0..=10).map(|k| k as f64 / 10.0).collect();
/// let mut solver = FastsimSolver::new();
/// let curve = fastsim_curve(&mut solver, &contact, &unit, &FastsimOptions::default(), &scales)
///     .unwrap();
/// assert_eq!(curve.len(), 11);
/// assert!(curve[10].result.fx.abs() <= 0.3 * 1e5);
/// ```
///
/// # Errors
/// [`InputError::OutOfRange`] naming `fastsim.nx` or `fastsim.ny` for a
/// bad grid, `curve.points` for more than 100000 scales, or
/// `curve.scales[i]` when a scale is not finite or takes a creepage out of
/// its range.
pub fn fastsim_curve(
    solver: &mut FastsimSolver,
    contact: &Contact,
    unit: &Creepage,
    options: &FastsimOptions,
    scales: &[f64],
) -> Result<Vec<FastsimCurvePoint>, InputError> {
    let options = options.validated()?;
    if scales.len() > MAX_CURVE_POINTS {
        return Err(out_of_range(
            "curve.points",
            scales.len() as f64,
            "at most 100000 points",
        ));
    }
    let c = *unit;
    let mut creepages = Vec::with_capacity(scales.len());
    for (i, &s) in scales.iter().enumerate() {
        let scaled = Creepage {
            longitudinal: c.longitudinal * s,
            lateral: c.lateral * s,
            spin: c.spin * s,
        };
        if !s.is_finite() || scaled.validated().is_err() {
            return Err(InputError::OutOfRange {
                field: format!("curve.scales[{i}]").into(),
                value: s,
                allowed: "finite, keeping -1 <= xi, eta <= 1 and |phi| <= 1000 rad/m".into(),
            });
        }
        creepages.push(scaled);
    }
    Ok(scales
        .iter()
        .zip(creepages)
        .map(|(&scale, creepage)| FastsimCurvePoint {
            scale,
            creepage,
            result: solver.solve_checked(contact, &creepage, &options),
        })
        .collect())
}
