//! The basins document (`rattlelab basins BASINS.json`): a grid of initial states (z₀, ż₀) at
//! t = 0 of one scenario, each run for a transient and then classified by the attractor it
//! reaches (`crate::orbit::basins`). [`BasinsFile`] is the document as written; [`Basins`] the
//! validated form: the base scenario (its own `run.initial` replaced by each grid state, its
//! transient and recorded periods by the document's `transient` and `record`), the grid's axes,
//! and the period detector's largest period.
//!
//! **Grid states on a flank.** A state on a flank moving into it (`z = 0` with `ż < 0`, or
//! `z = j` with `ż > 0`) is the instant of an impact. By the rule of the stroboscopic sequence
//! (a state at an impact instant is its post-impact state, docs/model.md "Stroboscopic
//! sampling"), such a cell starts from its rebound `(z, −r ż₀)` ([`Basins::start`]).
//!
//! Units: z in m, ż in m/s, periods in excitation periods.

use super::limits;
use super::scenario::{check_chatter_speed, RunFile};
use super::sweep::{resolve_base, BaseScenario};
use crate::error::{finite, in_range, whole, Allowed, ParamError};
use crate::model::{InitialState, Scenario};
use serde::{Deserialize, Serialize};

/// Largest number of cells of a basins grid (`z.steps × z_dot.steps`), as for a regime map.
pub const MAX_CELLS: u64 = 250_000;
/// Largest number of values along one axis of the grid: a sweep's.
pub use super::sweep::MAX_STEPS;
/// Largest period the detector looks for: the bound of the stroboscopic sequence's period
/// detector (`crate::solver::period::MAX_PERIOD`, repeated here below the solver's layer; a
/// test of `crate::orbit::basins` compares them).
pub const MAX_PERIOD: u32 = 32;
/// Default number of values along each axis.
pub const DEFAULT_STEPS: u32 = 41;
/// Default transient, periods.
pub const DEFAULT_TRANSIENT: u32 = 200;
/// Default largest period of the detector.
pub const DEFAULT_MAX_PERIOD: u32 = 8;

/// One axis of the grid as written; every field is optional.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct GridAxisFile {
    /// First value (z in m, ż in m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<f64>,
    /// Last value (z in m, ż in m/s).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<f64>,
    /// Number of values, ends included when ≥ 2 (default 41).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub steps: Option<f64>,
}

/// A basins document (`rattlelab basins BASINS.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BasinsFile {
    /// Free text: what coexists, with numbers.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The base scenario (inline, or a scenario preset name).
    pub scenario: BaseScenario,
    /// The gap axis z₀, m (default the whole gap, 0 to the backlash, 41 values).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z: Option<GridAxisFile>,
    /// The gap-rate axis ż₀, m/s (default ± the driver's pitch-line speed amplitude
    /// `R_d Σ H_k`, 41 values).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub z_dot: Option<GridAxisFile>,
    /// Periods run before the classification (default 200).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub transient: Option<f64>,
    /// Periods recorded for the classification (default `2 × max_period`, at least that).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub record: Option<f64>,
    /// Largest period n of the detector (default 8, at most 32).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_period: Option<f64>,
    /// Overrides of the base scenario's run settings (chatter speed, event budget); the grid
    /// sets the initial state and `transient` / `record` the periods.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
}

/// A validated basins grid.
#[derive(Debug, Clone, PartialEq)]
pub struct Basins {
    /// The base scenario: its transient and recorded periods are the document's, its initial
    /// state is unset (each cell sets its own).
    pub(crate) base: Scenario,
    /// z₀ values, m (the columns).
    pub(crate) z: Vec<f64>,
    /// ż₀ values, m/s (the rows).
    pub(crate) z_dot: Vec<f64>,
    /// Largest period of the detector.
    pub(crate) max_period: u32,
    /// The document's notes.
    pub(crate) notes: Option<String>,
}

impl Basins {
    /// The base scenario (the document's transient and recorded periods, no initial state).
    pub fn base(&self) -> &Scenario {
        &self.base
    }

    /// The z₀ values, m: the columns of the grid.
    pub fn z(&self) -> &[f64] {
        &self.z
    }

    /// The ż₀ values, m/s: the rows of the grid.
    pub fn z_dot(&self) -> &[f64] {
        &self.z_dot
    }

    /// Number of rows (ż₀ values).
    pub fn rows(&self) -> usize {
        self.z_dot.len()
    }

    /// Number of cells, rows × columns.
    pub fn cells(&self) -> usize {
        self.z.len() * self.z_dot.len()
    }

    /// Periods run before the classification.
    pub fn transient(&self) -> u32 {
        self.base.run.transient_periods
    }

    /// Periods recorded for the classification.
    pub fn record(&self) -> u32 {
        self.base.run.record_periods
    }

    /// Largest period n of the detector.
    pub fn max_period(&self) -> u32 {
        self.max_period
    }

    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }

    /// The driver's pitch-line speed amplitude `v_s = R_d Σ H_k`, m/s: the scale of ż in the
    /// period detector's tolerance.
    pub fn velocity_scale(&self) -> f64 {
        velocity_scale(&self.base)
    }

    /// The initial state of cell `index` (row-major, one row per ż₀ value: row `index / nz`,
    /// column `index % nz`), with the flank rule of the module docs applied: on a flank moving
    /// into it, the rebound `(z, −r ż₀)`. `None` when `index` is not a cell.
    pub fn start(&self, index: usize) -> Option<InitialState> {
        let nz = self.z.len();
        let z = *self.z.get(index % nz.max(1))?;
        let z_dot = *self.z_dot.get(index / nz.max(1))?;
        let j = self.base.pair.backlash;
        let into_flank = (z == 0.0 && z_dot < 0.0) || (z == j && z_dot > 0.0);
        let z_dot = if into_flank {
            -self.base.pair.restitution * z_dot
        } else {
            z_dot
        };
        Some(InitialState { z, z_dot })
    }

    /// The scenario of cell `index`: the base scenario started at [`Basins::start`].
    pub fn scenario(&self, index: usize) -> Option<Scenario> {
        let mut s = self.base.clone();
        s.run.initial = Some(self.start(index)?);
        Some(s)
    }
}

/// `R_d Σ H_k`, m/s.
fn velocity_scale(s: &Scenario) -> f64 {
    s.pair.driver_radius * s.excitation.amplitude_sum()
}

/// `steps` values from `from` to `to` inclusive (one value: `from`).
fn linspace(from: f64, to: f64, steps: u32) -> Vec<f64> {
    let n = steps as usize;
    (0..n)
        .map(|i| {
            if n == 1 {
                from
            } else if i + 1 == n {
                to
            } else {
                from + (to - from) * i as f64 / (n - 1) as f64
            }
        })
        .collect()
}

/// One axis: its values, each end checked by `check` (named `axis.from`, `axis.to`).
fn axis(
    name: &str,
    file: Option<&GridAxisFile>,
    default: (f64, f64),
    check: &dyn Fn(&str, f64) -> Result<f64, ParamError>,
) -> Result<Vec<f64>, ParamError> {
    let f = file.cloned().unwrap_or_default();
    let from = check(&format!("{name}.from"), f.from.unwrap_or(default.0))?;
    let to = check(&format!("{name}.to"), f.to.unwrap_or(default.1))?;
    let steps = whole(
        &format!("{name}.steps"),
        f.steps.unwrap_or(f64::from(DEFAULT_STEPS)),
        1.0,
        f64::from(MAX_STEPS),
    )?;
    Ok(linspace(from, to, steps as u32))
}

/// A settings field given in `run` that the basins document sets itself.
fn refuse_run_field(given: bool, field: &str, instead: &str) -> Result<(), ParamError> {
    if given {
        return Err(ParamError::Conflict {
            first: instead.into(),
            second: format!("run.{field}"),
        });
    }
    Ok(())
}

impl BasinsFile {
    /// The largest period, the recorded and the transient periods, with their defaults and
    /// limits: `max_period` 1 … 32, `record` at least `2 × max_period` (two repetitions of the
    /// longest period are needed to see it), `transient + record` within a run's periods.
    fn periods(&self) -> Result<(u32, u32, u32), ParamError> {
        let n = whole(
            "max_period",
            self.max_period.unwrap_or(f64::from(DEFAULT_MAX_PERIOD)),
            1.0,
            f64::from(MAX_PERIOD),
        )?;
        let transient = whole(
            "transient",
            self.transient.unwrap_or(f64::from(DEFAULT_TRANSIENT)),
            0.0,
            super::scenario::MAX_PERIODS as f64,
        )?;
        let most = super::scenario::MAX_PERIODS as f64;
        let record = self.record.unwrap_or(2.0 * n);
        if record < 2.0 * n {
            return Err(ParamError::OutOfRange {
                field: "record".into(),
                value: record,
                allowed: Allowed::words(format!(
                    "at least 2 × max_period = {} (two repetitions of the longest period)",
                    2.0 * n
                ))
                .with_lower(2.0 * n, true, "")
                .relative_to("max_period")
                .whole_number(),
            });
        }
        let record = whole("record", record, 2.0 * n, most)?;
        if transient + record > most {
            return Err(ParamError::OutOfRange {
                field: "record".into(),
                value: record,
                allowed: Allowed::words(format!("at most {most} together with transient"))
                    .with_upper(most - transient, true, "")
                    .relative_to("transient")
                    .whole_number(),
            });
        }
        Ok((n as u32, transient as u32, record as u32))
    }

    /// Validates the document: the base scenario with the `run` overrides, the periods, the
    /// axes (z₀ within the gap, ż₀ finite), the cell count and the work of all the runs.
    pub fn validate(&self) -> Result<Basins, ParamError> {
        let run = self.run.clone().unwrap_or_default();
        refuse_run_field(run.initial.is_some(), "initial", "z and z_dot (the grid)")?;
        refuse_run_field(
            run.transient_periods.is_some(),
            "transient_periods",
            "transient",
        )?;
        refuse_run_field(run.record_periods.is_some(), "record_periods", "record")?;
        let mut base = resolve_base(&self.scenario, Some(&run))?;
        let (max_period, transient, record) = self.periods()?;
        check_work(&base, transient, record)?;
        base.run.transient_periods = transient;
        base.run.record_periods = record;
        base.run.initial = None;
        // Every cell starts from a given state, so the idler moves: a chatter speed of 0 could
        // never end a chatter with 0 < r < 1.
        let r = base.pair.restitution;
        check_chatter_speed(
            &base.run,
            r > 0.0 && r < 1.0,
            &format!("pair.restitution = {r}"),
        )?;
        let j = base.pair.backlash;
        let in_gap = |f: &str, v: f64| in_range(f, v, 0.0, j, "m");
        let z = axis("z", self.z.as_ref(), (0.0, j), &in_gap)?;
        let v_s = velocity_scale(&base);
        let z_dot = axis("z_dot", self.z_dot.as_ref(), (-v_s, v_s), &finite)?;
        let cells = (z.len() * z_dot.len()) as u64;
        if cells > MAX_CELLS {
            return Err(ParamError::OutOfRange {
                field: "z_dot.steps".into(),
                value: z_dot.len() as f64,
                allowed: Allowed::words(format!(
                    "at most {MAX_CELLS} cells in all (z.steps × z_dot.steps)"
                ))
                .with_upper((MAX_CELLS / z.len() as u64) as f64, true, "")
                .whole_number(),
            });
        }
        let per_run = limits::Work::of_scenario(&base);
        if limits::job_work(per_run, cells) > limits::MAX_JOB_WORK {
            let upper = limits::max_runs(per_run) / z.len() as u64;
            let steps = z_dot.len() as f64;
            return Err(limits::job_error(
                "z_dot.steps",
                steps,
                upper,
                per_run,
                cells,
            ));
        }
        Ok(Basins {
            base,
            z,
            z_dot,
            max_period,
            notes: self.notes.clone(),
        })
    }
}

/// One run of `transient + record` periods of `base`'s excitation must fit the work limit of a
/// run; the error names `record` (or `transient`, the larger part) with the most that fits.
fn check_work(base: &Scenario, transient: u32, record: u32) -> Result<(), ParamError> {
    let periods = u64::from(transient) + u64::from(record);
    let work = limits::Work::of(base.excitation(), periods);
    if work.work <= limits::MAX_WORK {
        return Ok(());
    }
    let fit = work.periods_within(limits::MAX_WORK);
    let (field, value, other) = if transient > record {
        ("transient", transient, record)
    } else {
        ("record", record, transient)
    };
    let upper = fit.saturating_sub(u64::from(other));
    Err(ParamError::OutOfRange {
        field: field.into(),
        value: f64::from(value),
        allowed: Allowed::words(format!(
            "at most {upper} with these harmonics (the work limit of {} harmonic evaluations \
             of one run: {} for {periods} periods)",
            limits::MAX_WORK,
            work.work
        ))
        .with_upper(upper as f64, true, "")
        .whole_number(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::doc::parse_file;

    fn doc(extra: &str) -> Result<Basins, ParamError> {
        parse_file::<BasinsFile>(&format!(r#"{{"scenario": "table1"{extra}}}"#))?.validate()
    }

    #[test]
    fn defaults_cover_the_gap_and_the_drivers_speed() {
        let b = doc("").expect("valid");
        let j = b.base().pair().backlash();
        let v_s = b.velocity_scale();
        assert_eq!((b.z()[0], *b.z().last().unwrap()), (0.0, j));
        assert_eq!((b.z_dot()[0], *b.z_dot().last().unwrap()), (-v_s, v_s));
        assert_eq!(b.cells(), 41 * 41);
        assert_eq!((b.transient(), b.record(), b.max_period()), (200, 16, 8));
        assert_eq!(b.base().run().initial, None);
    }

    #[test]
    fn a_start_into_a_flank_is_its_rebound() {
        let b = doc(r#", "z": {"steps": 2}, "z_dot": {"from": -0.1, "to": 0.1, "steps": 2}"#)
            .expect("valid");
        let r = b.base().pair().restitution();
        let j = b.base().pair().backlash();
        // Row 0 is ż₀ = −0.1: into flank 0 at z = 0, away from flank 1 at z = j.
        assert_eq!(b.start(0).unwrap().z_dot, 0.1 * r);
        assert_eq!(b.start(1).unwrap().z_dot, -0.1);
        // Row 1 is ż₀ = +0.1: away from flank 0, into flank 1.
        assert_eq!(b.start(2).unwrap().z_dot, 0.1);
        assert_eq!(
            b.start(3).unwrap(),
            InitialState {
                z: j,
                z_dot: -0.1 * r
            }
        );
        assert_eq!(b.start(4), None);
    }

    #[test]
    fn errors_name_the_field() {
        let cases = [
            (r#", "z": {"to": 0.01}"#, "z.to"),
            (r#", "z": {"from": -1e-6}"#, "z.from"),
            (r#", "z_dot": {"steps": 0}"#, "z_dot.steps"),
            (
                r#", "z": {"steps": 1000}, "z_dot": {"steps": 1000}"#,
                "z_dot.steps",
            ),
            (r#", "max_period": 33"#, "max_period"),
            (r#", "max_period": 4, "record": 7"#, "record"),
            (r#", "transient": 2.5"#, "transient"),
            (r#", "transient": 9999990, "record": 16"#, "record"),
            (
                r#", "run": {"initial": {"z": 0, "z_dot": 0}}"#,
                "run.initial",
            ),
            (
                r#", "run": {"transient_periods": 5}"#,
                "run.transient_periods",
            ),
            (r#", "run": {"chatter_speed": -1}"#, "run.chatter_speed"),
            (r#", "run": {"chatter_speed": 0}"#, "run.chatter_speed"),
            (r#", "colour": 1"#, "colour"),
        ];
        for (extra, field) in cases {
            let e = doc(extra).expect_err(extra);
            assert_eq!(e.field(), field, "{extra}: {e}");
        }
    }

    #[test]
    fn the_work_of_all_cells_is_limited() {
        // 500 × 500 cells is within the cell limit, not the work limit at 3 016 periods a run.
        let e = doc(r#", "z": {"steps": 500}, "z_dot": {"steps": 500}, "transient": 3000"#)
            .expect_err("over the job limit");
        assert_eq!(e.field(), "z_dot.steps");
        // One run over the run limit (order 1000: 2000 search segments a period, 15 000
        // periods at most) names the larger part.
        let high = r#"{"scenario": {"pair": {"driver_radius": 0.01, "mass": 0.3, "backlash": 1e-4,
            "restitution": 0.6, "drag_force": 0.5}, "excitation": {"period": 0.08,
            "harmonics": [{"order": 1000, "amplitude": 1.0}]}}, "transient": 20000}"#;
        let e = parse_file::<BasinsFile>(high)
            .unwrap()
            .validate()
            .expect_err("over");
        assert_eq!(e.field(), "transient", "{e}");
    }
}
