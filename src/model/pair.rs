//! One idler-gear pair (paper section 2, docs/model.md section 1): the driving gear's pitch radius, the
//! idler's equivalent mass, the backlash, the restitution and the drag, all in SI units.

use crate::error::{in_range, non_negative, positive, ParamError};

/// A validated idler-gear pair. Build it with [`GearPair::new`], which rejects bad values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GearPair {
    /// Pitch radius of the driving gear R_d (the paper's R_b1), m.
    pub(crate) driver_radius: f64,
    /// Equivalent mass of the idler on its pitch line, m = I_g / R_i², kg.
    pub(crate) mass: f64,
    /// Backlash j, the width of the gap the idler tooth moves in, m.
    pub(crate) backlash: f64,
    /// Coefficient of restitution r, dimensionless, in [0, 1].
    pub(crate) restitution: f64,
    /// Drag force F on the idler tooth, F = C / R_i, N (always ≥ 0, decelerating the idler).
    pub(crate) drag_force: f64,
}

impl GearPair {
    /// Pitch radius of the driving gear R_d (the paper's R_b1), m.
    pub fn driver_radius(&self) -> f64 {
        self.driver_radius
    }

    /// Equivalent mass of the idler on its pitch line, m = I_g / R_i², kg.
    pub fn mass(&self) -> f64 {
        self.mass
    }

    /// Backlash j, the width of the gap the idler tooth moves in, m.
    pub fn backlash(&self) -> f64 {
        self.backlash
    }

    /// Coefficient of restitution r, dimensionless, in [0, 1].
    pub fn restitution(&self) -> f64 {
        self.restitution
    }

    /// Drag force F on the idler tooth, F = C / R_i, N (always ≥ 0, decelerating the idler).
    pub fn drag_force(&self) -> f64 {
        self.drag_force
    }
}

impl GearPair {
    /// Validates and builds a pair. Field names in errors are scenario paths (`pair.mass`).
    ///
    /// Units: `driver_radius` m, `mass` kg, `backlash` m, `restitution` dimensionless,
    /// `drag_force` N.
    pub fn new(
        driver_radius: f64,
        mass: f64,
        backlash: f64,
        restitution: f64,
        drag_force: f64,
    ) -> Result<Self, ParamError> {
        Ok(Self {
            driver_radius: check_driver_radius("pair.driver_radius", driver_radius)?,
            mass: check_mass("pair.mass", mass)?,
            backlash: check_backlash("pair.backlash", backlash)?,
            restitution: check_restitution("pair.restitution", restitution)?,
            drag_force: check_drag_force("pair.drag_force", drag_force)?,
        })
    }

    /// Drag deceleration F/m of the idler in free flight, m/s².
    pub fn drag_deceleration(&self) -> f64 {
        self.drag_force / self.mass
    }
}

// The pair's rules, each written once: used by [`GearPair::new`] (and so by every document that
// holds a pair or a gearbox stage) and by the optimiser's check of a design variable's bounds.
// `field` names the value in the error.

/// Driver pitch radius R_d: finite and > 0 m.
pub(crate) fn check_driver_radius(field: &str, v: f64) -> Result<f64, ParamError> {
    positive(field, v, "m")
}

/// Equivalent mass m: finite and > 0 kg.
pub(crate) fn check_mass(field: &str, v: f64) -> Result<f64, ParamError> {
    positive(field, v, "kg")
}

/// Backlash j: finite and > 0 m.
pub(crate) fn check_backlash(field: &str, v: f64) -> Result<f64, ParamError> {
    positive(field, v, "m")
}

/// Coefficient of restitution r: in [0, 1].
pub(crate) fn check_restitution(field: &str, v: f64) -> Result<f64, ParamError> {
    in_range(field, v, 0.0, 1.0, "")
}

/// Drag force F: finite and >= 0 N.
pub(crate) fn check_drag_force(field: &str, v: f64) -> Result<f64, ParamError> {
    non_negative(field, v, "N")
}
