//! The engine-order form of an excitation (docs/model.md section 1, "Excitation"; docs/formats.md
//! "Engine orders"), shared by the gearbox document (`engine`) and the scenario document
//! (`excitation.engine`): an engine speed, its cylinders and strokes, and the speed fluctuation by
//! engine order (per crankshaft revolution), in rad/s or in % of the mean speed. It converts
//! exactly to the harmonics of one base period: the common period of the orders, one cycle of
//! `strokes / 2` revolutions, `T = 60 · (strokes / 2) / rpm` s, so engine order o is harmonic
//! `o · strokes / 2` (half orders only for four strokes). Errors name the engine's own fields under
//! the prefix the document gives them (`engine.orders[1].order`, `excitation.engine.rpm`).

use crate::error::{finite, non_negative, positive, Allowed, ParamError};
use crate::model::excitation::{MAX_ORDER, MAX_PERIOD, MIN_PERIOD};
use crate::model::{Excitation, Harmonic};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Strokes of an engine when the document does not say: four.
pub const DEFAULT_STROKES: u32 = 4;

/// One engine order of the speed fluctuation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineOrderFile {
    /// Engine order per crankshaft revolution: a positive multiple of 0.5 for a four-stroke
    /// engine, a positive whole number for a two-stroke one.
    pub order: f64,
    /// Angular-velocity amplitude, rad/s (or give `amplitude_percent`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<f64>,
    /// Amplitude in % of the mean angular speed `2π · rpm / 60` rad/s (alternative to
    /// `amplitude`): 2 % at 1500 rpm is π rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_percent: Option<f64>,
    /// Phase, rad (default 0), as a harmonic's: Ω = Σ H sin(ω t + φ).
    #[serde(default)]
    pub phase: f64,
}

/// The excitation built from the engine.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EngineFile {
    /// Engine speed, rpm.
    pub rpm: f64,
    /// Number of cylinders: the firing order per revolution is `cylinders · 2 / strokes`.
    pub cylinders: f64,
    /// Strokes per working cycle, 2 or 4 (default 4): the cycle, and the base period, is
    /// `strokes / 2` revolutions.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strokes: Option<f64>,
    /// The engine orders. Default: the firing order alone with `firing_amplitude`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub orders: Option<Vec<EngineOrderFile>>,
    /// Amplitude of the firing order when `orders` is not given, rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub firing_amplitude: Option<f64>,
}

impl EngineFile {
    /// The strokes, validated: 2 or 4 (default 4); `p` is the engine's path (`engine`).
    pub fn strokes(&self, p: &str) -> Result<u32, ParamError> {
        let s = self.strokes.unwrap_or(f64::from(DEFAULT_STROKES));
        if s == 2.0 || s == 4.0 {
            return Ok(s as u32);
        }
        Err(ParamError::OutOfRange {
            field: format!("{p}.strokes"),
            value: s,
            allowed: Allowed::words("2 or 4 (a two- or four-stroke engine)")
                .with_lower(2.0, true, "")
                .with_upper(4.0, true, "")
                .whole_number(),
        })
    }

    /// The engine as its normalised document: `strokes` spelled out, everything else as given.
    pub fn normalised(&self) -> Self {
        Self {
            strokes: Some(self.strokes.unwrap_or(f64::from(DEFAULT_STROKES))),
            ..self.clone()
        }
    }

    /// The excitation the engine gives: base period `T = 60 · (strokes / 2) / rpm` s, engine order
    /// o as harmonic `o · strokes / 2`, amplitudes in rad/s (a `%` one times `2π · rpm / 60 / 100`).
    /// `p` is the engine's path in the document (`engine`, `excitation.engine`); every error names
    /// a field under it.
    pub fn excitation(&self, p: &str) -> Result<Excitation, ParamError> {
        let rpm = positive(&format!("{p}.rpm"), self.rpm, "rpm")?;
        let cyl = crate::error::whole(&format!("{p}.cylinders"), self.cylinders, 1.0, 1e6)?;
        let strokes = self.strokes(p)?;
        let revs = f64::from(strokes / 2); // revolutions per cycle
        let orders = self.orders(p, cyl * 2.0 / f64::from(strokes))?;
        let mean_speed = TAU * rpm / 60.0;
        let mut harmonics = Vec::with_capacity(orders.len());
        for (i, o) in orders.iter().enumerate() {
            let f = format!("{p}.orders[{i}].order");
            let n = finite(&f, o.order)? * revs;
            if n.fract() != 0.0 || n < 1.0 {
                return Err(ParamError::OutOfRange {
                    field: f,
                    value: o.order,
                    allowed: order_rule(strokes, None),
                });
            }
            let amplitude = match (o.amplitude, o.amplitude_percent) {
                (Some(_), Some(_)) => {
                    return Err(ParamError::Conflict {
                        first: format!("{p}.orders[{i}].amplitude"),
                        second: format!("{p}.orders[{i}].amplitude_percent"),
                    })
                }
                (Some(a), None) => a,
                (None, Some(pc)) => {
                    non_negative(&format!("{p}.orders[{i}].amplitude_percent"), pc, "%")? / 100.0
                        * mean_speed
                }
                (None, None) => {
                    return Err(ParamError::Missing {
                        field: format!("{p}.orders[{i}].amplitude"),
                        reason: format!(" (or {p}.orders[{i}].amplitude_percent)"),
                    })
                }
            };
            harmonics.push(Harmonic {
                order: n.min(f64::from(u32::MAX)) as u32,
                amplitude,
                phase: o.phase,
            });
        }
        Excitation::new(60.0 * revs / rpm, harmonics)
            .map_err(|e| engine_error(e, p, rpm, strokes, &orders))
    }

    /// The orders as written, or the firing order (`firing`, per revolution) alone.
    fn orders(&self, p: &str, firing: f64) -> Result<Vec<EngineOrderFile>, ParamError> {
        match (&self.orders, self.firing_amplitude) {
            (Some(_), Some(_)) => Err(ParamError::Conflict {
                first: format!("{p}.orders"),
                second: format!("{p}.firing_amplitude"),
            }),
            (Some(o), None) => Ok(o.clone()),
            (None, Some(a)) => Ok(vec![EngineOrderFile {
                order: firing,
                amplitude: Some(a),
                amplitude_percent: None,
                phase: 0.0,
            }]),
            (None, None) => Err(ParamError::Missing {
                field: format!("{p}.orders"),
                reason: format!(" (or {p}.firing_amplitude)"),
            }),
        }
    }
}

/// What an engine order may be for `strokes`, with the largest the harmonic limit allows (`hi`
/// per revolution) when given.
fn order_rule(strokes: u32, hi: Option<f64>) -> Allowed {
    let (words, step) = if strokes == 4 {
        (
            "a positive multiple of 0.5 (per crankshaft revolution)",
            0.5,
        )
    } else {
        (
            "a positive whole number (per crankshaft revolution; half orders need four strokes)",
            1.0,
        )
    };
    let rule = match hi {
        Some(hi) => Allowed::words(format!("{words}, at most {hi}")).with_upper(hi, true, ""),
        None => Allowed::words(words),
    };
    let rule = rule.with_lower(step, true, "");
    if strokes == 2 {
        rule.whole_number()
    } else {
        rule
    }
}

/// An excitation error in the engine's own terms under path `p`: the period is `p.rpm`
/// (T = 60 · (strokes / 2) / rpm), harmonic i is `p.orders[i]`.
fn engine_error(
    e: ParamError,
    p: &str,
    rpm: f64,
    strokes: u32,
    orders: &[EngineOrderFile],
) -> ParamError {
    let revs = f64::from(strokes / 2);
    let field = e.field().to_string();
    if field == "excitation.period" {
        let (lo, hi) = (60.0 * revs / MAX_PERIOD, 60.0 * revs / MIN_PERIOD);
        return ParamError::OutOfRange {
            field: format!("{p}.rpm"),
            value: rpm,
            allowed: Allowed::between(lo, hi, "rpm"),
        };
    }
    let Some((i, rest)) = (field.strip_prefix("excitation.harmonics["))
        .and_then(|r| r.split_once("]."))
        .and_then(|(i, rest)| Some((i.parse::<usize>().ok()?, rest)))
    else {
        return rename(e, "excitation", p);
    };
    let o = orders.get(i);
    match rest {
        "order" => ParamError::OutOfRange {
            field: format!("{p}.orders[{i}].order"),
            value: o.map_or(f64::NAN, |o| o.order),
            allowed: order_rule(strokes, Some(f64::from(MAX_ORDER) / revs)),
        },
        "amplitude" if o.is_some_and(|o| o.amplitude.is_none()) => rename(
            e,
            &format!("excitation.harmonics[{i}].amplitude"),
            &format!("{p}.orders[{i}].amplitude_percent"),
        ),
        _ => rename(
            e,
            &format!("excitation.harmonics[{i}].{rest}"),
            &format!("{p}.orders[{i}].{rest}"),
        ),
    }
}

/// `e` with the first `from` of its field replaced by `to` (its value and range unchanged).
pub(crate) fn rename(e: ParamError, from: &str, to: &str) -> ParamError {
    let fix = |s: String| s.replacen(from, to, 1);
    match e {
        ParamError::NotFinite { field, value } => ParamError::NotFinite {
            field: fix(field),
            value,
        },
        ParamError::OutOfRange {
            field,
            value,
            allowed,
        } => ParamError::OutOfRange {
            field: fix(field),
            value,
            allowed,
        },
        other => other,
    }
}
