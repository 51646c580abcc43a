//! The gearbox document (paper section 4.1, Table 2): stages of a fixed gear and an idler gear on
//! the input or the output shaft, one input-shaft excitation (or the engine it comes from), the
//! noise constants and the run settings, JSON in SI units. [`GearboxFile`] is the document as
//! written (unknown fields are errors); validating it gives the model's [`Gearbox`]. The pair
//! fields of a stage are checked by [`GearPair::new`], the excitation and run settings as in a
//! scenario, so each rule is written once.

use super::engine::rename;
pub use super::engine::{EngineFile, EngineOrderFile};
use super::limits;
use super::parse_file;
use super::scenario::{ExcitationFile, RunFile};
use crate::error::{finite, non_negative, positive, ParamError};
use crate::model::gearbox::{DragLaw, Gearbox, Shaft, Stage};
use crate::model::{Excitation, GearPair, RunSettings};
use serde::{Deserialize, Serialize};

/// Most stages a gearbox may have: a layshaft gearbox has a handful of speeds, and one
/// evaluation runs every idler in every speed, n (n − 1) runs for n stages (4032 at this bound).
pub const MAX_STAGES: usize = 64;

/// One stage as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StageFile {
    /// A name shown in results (default `"1"`, `"2"`, … by position).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    /// The shaft the idler turns on: `"input"` or `"output"`.
    pub idler_shaft: Shaft,
    /// Teeth of the fixed gear.
    pub fixed_teeth: f64,
    /// Teeth of the idler gear.
    pub idler_teeth: f64,
    /// Pitch radius of the fixed (driving) gear, m (default: the centre distance split in the
    /// teeth ratio).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixed_radius: Option<f64>,
    /// Pitch radius of the idler, m (default: as `fixed_radius`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idler_radius: Option<f64>,
    /// Equivalent mass of the idler on its pitch line, kg (or give `inertia`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mass: Option<f64>,
    /// Idler inertia, kg·m² (m = I / R_i²).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub inertia: Option<f64>,
    /// Backlash, m.
    pub backlash: f64,
    /// Coefficient of restitution in [0, 1].
    pub restitution: f64,
    /// Constant drag force on the idler tooth, N, ≥ 0 (or give `drag_torque`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_force: Option<f64>,
    /// Constant drag torque, N·m (F = C / R_i).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_torque: Option<f64>,
    /// Optional signed drag force per working speed, N (one entry per speed; the entry of the
    /// stage's own speed is ignored and may be `null`). Positive drag decelerates the idler
    /// (it rests on flank 0 at the start); negative drag drags it forward (flank 1).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_force_by_speed: Option<Vec<Option<f64>>>,
    /// How this stage's drag follows a change of its mass (`"force"`, `"torque"`,
    /// `"deceleration"`); default: the document's `drag_law`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_law: Option<DragLaw>,
}

/// The noise constants of paper (11).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoiseFile {
    /// Correction factor k of paper (11), 1/(N·s) on the sound-intensity scale.
    pub k: f64,
    /// Basic sound pressure level L_basic, dB.
    pub l_basic: f64,
}

/// A gearbox document as written.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GearboxFile {
    /// Free text shown with the preset (its assumptions).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// Centre distance between input and output shaft, m: the default for pitch radii.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center_distance: Option<f64>,
    /// The stages; stage e is engaged in working speed e.
    pub stages: Vec<StageFile>,
    /// Input-shaft angular-velocity fluctuation (or give `engine`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub excitation: Option<ExcitationFile>,
    /// The excitation built from the engine (alternative to `excitation`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub engine: Option<EngineFile>,
    /// How every stage's drag follows a change of its mass: `"force"` (default: F stays),
    /// `"torque"` (F·R_i stays) or `"deceleration"` (F/m stays); a stage may override it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub drag_law: Option<DragLaw>,
    /// Noise constants.
    pub noise: NoiseFile,
    /// Run settings of every idler simulation (as in a scenario; `initial` is not allowed).
    #[serde(default)]
    pub run: RunFile,
}

/// A whole number from `min` to 1 000 000 (teeth, cylinders): "a whole number from 1 to 1000000".
fn whole(field: &str, v: f64, min: f64) -> Result<u32, ParamError> {
    crate::error::whole(field, v, min, 1e6).map(|v| v as u32)
}

impl StageFile {
    /// Validates stage `i` (0-based) of a gearbox of `n` stages; `center_distance` (m) gives
    /// the default pitch radii. The pair's rules ([`GearPair::new`]) are reused, named by stage.
    fn validate(
        &self,
        i: usize,
        n: usize,
        center_distance: Option<f64>,
        drag_law: DragLaw,
    ) -> Result<Stage, ParamError> {
        let st = self;
        let p = |f: &str| format!("stages[{i}].{f}");
        let zf = whole(&p("fixed_teeth"), st.fixed_teeth, 1.0)?;
        let zi = whole(&p("idler_teeth"), st.idler_teeth, 1.0)?;
        let split = |z: u32| center_distance.map(|a| a * f64::from(z) / f64::from(zf + zi));
        let radius = |given: Option<f64>, z: u32, f: &str| {
            given.or(split(z)).ok_or_else(|| ParamError::Missing {
                field: p(f),
                reason: " (or center_distance)".into(),
            })
        };
        let rf = radius(st.fixed_radius, zf, "fixed_radius")?;
        let ri = radius(st.idler_radius, zi, "idler_radius")?;
        positive(&p("fixed_radius"), rf, "m")?;
        positive(&p("idler_radius"), ri, "m")?;
        let (mass, drag) = self.mass_and_drag(i, ri)?;
        let pair = GearPair::new(rf, mass, st.backlash, st.restitution, drag)
            .map_err(|e| rename(e, "pair.", &format!("stages[{i}].")))?;
        let drag_by_speed = self.drag_by_speed(i, n, pair.drag_force)?;
        Ok(Stage {
            name: st.name.clone().unwrap_or_else(|| format!("{}", i + 1)),
            idler_shaft: st.idler_shaft,
            fixed_teeth: zf,
            idler_teeth: zi,
            fixed_radius: rf,
            idler_radius: ri,
            mass: pair.mass,
            backlash: pair.backlash,
            restitution: pair.restitution,
            drag_by_speed,
            drag_law: st.drag_law.unwrap_or(drag_law),
        })
    }

    /// The mass (kg) and constant drag force (N) of stage `i`, from either of their two forms
    /// (`inertia` and `drag_torque` through the idler radius `ri`, m).
    fn mass_and_drag(&self, i: usize, ri: f64) -> Result<(f64, f64), ParamError> {
        let p = |f: &str| format!("stages[{i}].{f}");
        let mass = match (self.mass, self.inertia) {
            (Some(_), Some(_)) => {
                return Err(ParamError::Conflict {
                    first: p("mass"),
                    second: p("inertia"),
                })
            }
            (Some(m), None) => m,
            (None, Some(i)) => positive(&p("inertia"), i, "kg·m²")? / (ri * ri),
            (None, None) => {
                return Err(ParamError::Missing {
                    field: p("mass"),
                    reason: " (or inertia)".into(),
                })
            }
        };
        let drag = match (self.drag_force, self.drag_torque) {
            (Some(_), Some(_)) => {
                return Err(ParamError::Conflict {
                    first: p("drag_force"),
                    second: p("drag_torque"),
                })
            }
            (Some(f), None) => f,
            (None, Some(c)) => non_negative(&p("drag_torque"), c, "N·m")? / ri,
            (None, None) => 0.0,
        };
        Ok((mass, drag))
    }

    /// The signed drag force in each of the `n` working speeds, N: `drag` (the validated constant
    /// drag) unless `drag_force_by_speed` gives them.
    fn drag_by_speed(&self, i: usize, n: usize, drag: f64) -> Result<Vec<f64>, ParamError> {
        let field = format!("stages[{i}].drag_force_by_speed");
        let mut drag_by_speed = vec![drag; n];
        let Some(by) = &self.drag_force_by_speed else {
            return Ok(drag_by_speed);
        };
        if by.len() != n {
            return Err(ParamError::OutOfRange {
                field,
                value: by.len() as f64,
                allowed: crate::error::Allowed::words(format!("one entry per working speed ({n})"))
                    .with_lower(n as f64, true, "")
                    .with_upper(n as f64, true, "")
                    .whole_number(),
            });
        }
        for (e, v) in by.iter().enumerate() {
            match v {
                Some(v) => drag_by_speed[e] = finite(&format!("{field}[{e}]"), *v)?,
                None if e != i => {
                    return Err(ParamError::Missing {
                        field: format!("{field}[{e}]"),
                        reason: " (only the stage's own speed may be null)".into(),
                    })
                }
                None => {}
            }
        }
        Ok(drag_by_speed)
    }
}

impl GearboxFile {
    /// Validates the document; errors name the stage and the field (`stages[2].backlash`).
    pub fn validate(&self) -> Result<Gearbox, ParamError> {
        let n = self.stages.len();
        if !(2..=MAX_STAGES).contains(&n) {
            return Err(ParamError::OutOfRange {
                field: "stages".into(),
                value: n as f64,
                allowed: crate::error::Allowed::words(format!("from 2 to {MAX_STAGES} stages"))
                    .with_lower(2.0, true, "")
                    .with_upper(MAX_STAGES as f64, true, "")
                    .whole_number(),
            });
        }
        if let Some(a) = self.center_distance {
            positive("center_distance", a, "m")?;
        }
        let stages = (self.stages.iter().enumerate())
            .map(|(i, st)| {
                st.validate(
                    i,
                    n,
                    self.center_distance,
                    self.drag_law.unwrap_or_default(),
                )
            })
            .collect::<Result<Vec<_>, _>>()?;
        let excitation = self.excitation()?;
        let k = crate::model::gearbox::check_k("noise.k", self.noise.k)?;
        let l_basic = crate::model::gearbox::check_l_basic("noise.l_basic", self.noise.l_basic)?;
        let run = self.run_settings()?;
        for (i, st) in stages.iter().enumerate() {
            let r = st.restitution;
            let what = format!("stages[{i}].restitution = {r}");
            let moves = excitation.amplitude_sum() > 0.0;
            super::scenario::check_chatter_speed(&run, r > 0.0 && r < 1.0 && moves, &what)?;
        }
        check_work(&excitation, &run, n)?;
        let g = Gearbox {
            stages,
            excitation,
            k,
            l_basic,
            run,
            notes: self.notes.clone(),
        };
        for e in 1..=n {
            for i in (1..=n).filter(|&i| i != e) {
                let s = g.idler_scenario(i, e);
                limits::check_drive(s.pair(), s.excitation())
                    .map_err(|err| rename(err, "pair.", &format!("stages[{}].", i - 1)))?;
            }
        }
        Ok(g)
    }

    /// The input-shaft excitation: `excitation` (validated as a scenario's) or `engine`.
    fn excitation(&self) -> Result<Excitation, ParamError> {
        match (&self.excitation, &self.engine) {
            (Some(_), Some(_)) => Err(ParamError::Conflict {
                first: "excitation".into(),
                second: "engine".into(),
            }),
            (Some(x), None) => x.validate(),
            (None, Some(e)) => e.excitation("engine"),
            (None, None) => Err(ParamError::Missing {
                field: "excitation".into(),
                reason: " (or engine)".into(),
            }),
        }
    }

    /// The run settings of every idler simulation, validated as a scenario's (defaults and
    /// limits shared); `initial` is not allowed, and the chatter speed, whose default depends on
    /// each idler's drive, stays NaN (unset) when not given.
    fn run_settings(&self) -> Result<RunSettings, ParamError> {
        if self.run.initial.is_some() {
            return Err(ParamError::OutOfRange {
                field: "run.initial".into(),
                value: f64::NAN,
                allowed:
                    "not given: every idler starts at rest on the flank its drag presses it onto"
                        .into(),
            });
        }
        let mut run = self.run.validate(1.0, 0.0)?;
        if self.run.chatter_speed.is_none() {
            run.chatter_speed = f64::NAN; // per idler: 1e-3 · R_d · Σ H of its own drive
        }
        Ok(run)
    }
}

/// Checks the work of every idler run (each within the one-run limit) and of the whole
/// evaluation, at most `n (n − 1)` idler runs (within the job limit): the error names
/// `run.record_periods`, or `stages` when even one recorded period is too much.
fn check_work(excitation: &Excitation, run: &RunSettings, n: usize) -> Result<(), ParamError> {
    let per_run = limits::check_run_of(excitation, run)?;
    let n64 = n as u64;
    let runs = n64 * (n64 - 1);
    if limits::job_work(per_run, runs) <= limits::MAX_JOB_WORK {
        return Ok(());
    }
    let transient = u64::from(run.transient_periods);
    let periods = limits::Work::periods_within(&per_run, limits::MAX_JOB_WORK / runs);
    if periods > transient {
        let upper = periods - transient;
        return Err(limits::job_error(
            "run.record_periods",
            f64::from(run.record_periods),
            upper,
            per_run,
            runs,
        ));
    }
    let max_runs = limits::max_runs(per_run);
    let stages = (2..=n as u64)
        .take_while(|m| m * (m - 1) <= max_runs)
        .last();
    Err(limits::job_error(
        "stages",
        n as f64,
        stages.unwrap_or(0),
        per_run,
        runs,
    ))
}

impl Gearbox {
    /// Parses and validates a gearbox from JSON text.
    pub fn from_json(json: &str) -> Result<Self, ParamError> {
        parse_file::<GearboxFile>(json)?.validate()
    }
}
