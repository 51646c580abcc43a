//! The run-up document (docs/formats.md, "Run-up document"): an engine swept over a range of
//! speeds, driving a gearbox (every idler in every working speed, or the speeds chosen) or one
//! pair. [`RunupFile`] is the document as written (unknown fields are errors); validating it gives
//! [`Runup`], which builds, at each rpm, the engine form ([`EngineFile`]) with the order
//! amplitudes at that rpm (constant, or a `table` interpolated linearly in rpm and constant
//! outside it) and from it the gearbox ([`Gearbox`]) or the scenario ([`Scenario`]) exactly as the
//! gearbox and scenario documents do with an `engine`. `crate::noise::runup` runs it.

use super::engine::{rename, EngineFile, EngineOrderFile};
use super::gearbox::GearboxFile;
use super::limits;
pub use super::optimize::BaseGearbox;
use super::presets::{lookup, GEARBOX_PRESETS};
use super::scenario::{ExcitationFile, RunFile, ScenarioFile};
pub use super::sweep::BaseScenario;
use super::sweep::MAX_STEPS;
use super::{parse_file, presets};
use crate::error::{finite, non_negative, positive, whole, Allowed, ParamError};
use crate::model::gearbox::Gearbox;
use crate::model::Scenario;
use serde::{Deserialize, Serialize};

/// Default number of frequencies of the Campbell grid.
pub const DEFAULT_BINS: u32 = 256;
/// Most frequencies of the Campbell grid.
pub const MAX_BINS: u32 = 4096;
/// Fewest samples per period of a displacement Campbell row (the spectrum's own lower bound,
/// `analysis::spectrum::MIN_SAMPLES_PER_PERIOD`, repeated: documents sit below the analyses).
pub const MIN_CAMPBELL_SAMPLES: u32 = 8;
/// Most samples per period of a displacement Campbell row.
pub const MAX_CAMPBELL_SAMPLES: u32 = 65_536;

/// One node of an order's amplitude table.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TableNodeFile {
    /// Engine speed of the node, rpm.
    pub rpm: f64,
    /// Amplitude at that speed, rad/s (or give `amplitude_percent`; every node the same kind).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<f64>,
    /// Amplitude in % of the mean angular speed at that rpm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_percent: Option<f64>,
}

/// One engine order of a run-up: as in the engine form, or with a `table` over rpm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunupOrderFile {
    /// Engine order per crankshaft revolution (as in the engine form).
    pub order: f64,
    /// Constant amplitude, rad/s.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude: Option<f64>,
    /// Constant amplitude in % of the mean angular speed at each rpm.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub amplitude_percent: Option<f64>,
    /// Amplitude against rpm: nodes in increasing rpm, interpolated linearly in rpm, the end
    /// values held outside the table.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table: Option<Vec<TableNodeFile>>,
    /// Phase, rad (default 0).
    #[serde(default)]
    pub phase: f64,
}

/// The engine of a run-up: the engine form without `rpm` (the run-up sets it).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunupEngineFile {
    /// Number of cylinders.
    pub cylinders: f64,
    /// Strokes, 2 or 4 (default 4).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub strokes: Option<f64>,
    /// The engine orders.
    pub orders: Vec<RunupOrderFile>,
}

/// The engine speeds of a run-up.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RpmFile {
    /// First engine speed, rpm.
    pub from: f64,
    /// Last engine speed, rpm.
    pub to: f64,
    /// Number of speeds (≥ 1; both ends included when ≥ 2).
    pub steps: f64,
}

/// An idler of a gearbox: working speed and stage, both 1-based.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct IdlerFile {
    /// Working speed (1-based).
    pub speed: f64,
    /// Stage of the idler (1-based, not the engaged one).
    pub stage: f64,
}

/// The signal of a Campbell diagram.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum CampbellSignal {
    /// The idler's displacement x, m.
    #[default]
    Displacement,
    /// The impact sequence `Σ I_k δ(t − t_k)`, N.
    Impacts,
}

impl CampbellSignal {
    /// The unit of the amplitudes: `m` or `N`.
    pub fn unit(self) -> &'static str {
        match self {
            Self::Displacement => "m",
            Self::Impacts => "N",
        }
    }
}

/// The Campbell settings as written.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub struct CampbellFile {
    /// `displacement` (default) or `impacts`.
    #[serde(default)]
    pub signal: CampbellSignal,
    /// The idler analysed (default: the loudest at each rpm, by dissipated power).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub idler: Option<IdlerFile>,
    /// Samples per excitation period of the displacement (default: the smallest power of two,
    /// at least 64, sampling at 4 × `max_frequency_hz` at the lowest rpm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples_per_period: Option<f64>,
    /// Highest frequency of the grid, Hz (default: 2 × the highest engine order's frequency at
    /// the highest rpm).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_frequency_hz: Option<f64>,
    /// Frequencies of the grid, from 0 to `max_frequency_hz` inclusive (default 256).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bins: Option<f64>,
}

/// A run-up document (`rattlelab runup RUNUP.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunupFile {
    /// Free text: the assumptions and what the run-up shows.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub notes: Option<String>,
    /// The gearbox (inline, or a gearbox preset name); its excitation is replaced by the engine.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gearbox: Option<BaseGearbox>,
    /// One pair instead (a scenario, inline or a preset name); its excitation is replaced.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scenario: Option<BaseScenario>,
    /// The engine.
    pub engine: RunupEngineFile,
    /// The engine speeds.
    pub rpm: RpmFile,
    /// Working speeds to evaluate, 1-based (default: every speed); gearbox only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speeds: Option<Vec<f64>>,
    /// Overrides of the run settings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run: Option<RunFile>,
    /// The Campbell diagram settings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub campbell: Option<CampbellFile>,
}

/// What a run-up drives.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Target {
    /// A gearbox document (its run overrides applied; its excitation replaced at each rpm).
    Gearbox(Box<GearboxFile>),
    /// A scenario document (likewise).
    Scenario(Box<ScenarioFile>),
}

/// The validated Campbell settings.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Campbell {
    /// The signal.
    pub signal: CampbellSignal,
    /// The idler `(speed, stage)`, 1-based, or `None`: the loudest at each rpm.
    pub idler: Option<(usize, usize)>,
    /// Samples per excitation period of the displacement.
    pub samples_per_period: u32,
    /// Highest frequency of the grid, Hz.
    pub max_frequency_hz: f64,
    /// Frequencies of the grid.
    pub bins: u32,
}

/// A validated run-up.
#[derive(Debug, Clone, PartialEq)]
pub struct Runup {
    pub(crate) target: Target,
    pub(crate) cylinders: f64,
    pub(crate) strokes: f64,
    pub(crate) orders: Vec<RunupOrderFile>,
    pub(crate) rpm: Vec<f64>,
    pub(crate) speeds: Vec<usize>,
    pub(crate) stages: usize,
    pub(crate) campbell: Campbell,
    pub(crate) notes: Option<String>,
}

/// The amplitude of a table at `rpm`: linear between the nodes (exact at a node), the end value
/// outside. `nodes` are `(rpm, value)` in increasing rpm, at least one.
pub fn interpolate(nodes: &[(f64, f64)], rpm: f64) -> f64 {
    let (first, last) = (nodes[0], nodes[nodes.len() - 1]);
    if rpm <= first.0 {
        return first.1;
    }
    if rpm >= last.0 {
        return last.1;
    }
    let j = nodes.partition_point(|n| n.0 <= rpm) - 1;
    let (a, b) = (nodes[j], nodes[j + 1]);
    a.1 + (b.1 - a.1) * (rpm - a.0) / (b.0 - a.0)
}

impl RunupOrderFile {
    /// The order as the engine form writes it at `rpm`.
    fn at(&self, rpm: f64) -> EngineOrderFile {
        let (mut amplitude, mut amplitude_percent) = (self.amplitude, self.amplitude_percent);
        if let Some(t) = &self.table {
            let percent = t.first().is_some_and(|n| n.amplitude.is_none());
            let nodes: Vec<(f64, f64)> = (t.iter())
                .map(|n| (n.rpm, n.amplitude.or(n.amplitude_percent).unwrap_or(0.0)))
                .collect();
            let v = interpolate(&nodes, rpm);
            if percent {
                amplitude_percent = Some(v);
            } else {
                amplitude = Some(v);
            }
        }
        EngineOrderFile {
            order: self.order,
            amplitude,
            amplitude_percent,
            phase: self.phase,
        }
    }

    /// Checks the order's amplitude forms (`p` its path): one of `amplitude`,
    /// `amplitude_percent`, `table`; a table's nodes finite, in increasing rpm, one kind.
    fn check(&self, p: &str) -> Result<(), ParamError> {
        let given = [
            ("amplitude", self.amplitude.is_some()),
            ("amplitude_percent", self.amplitude_percent.is_some()),
            ("table", self.table.is_some()),
        ];
        let set: Vec<&str> = given.iter().filter(|g| g.1).map(|g| g.0).collect();
        if set.len() > 1 {
            return Err(ParamError::Conflict {
                first: format!("{p}.{}", set[0]),
                second: format!("{p}.{}", set[1]),
            });
        }
        let Some(t) = &self.table else {
            return Ok(()); // the engine form checks the rest at each rpm
        };
        if t.is_empty() {
            return Err(ParamError::Missing {
                field: format!("{p}.table[0]"),
                reason: " (a table has at least one node)".into(),
            });
        }
        let percent = t[0].amplitude.is_none();
        for (j, n) in t.iter().enumerate() {
            let q = format!("{p}.table[{j}]");
            finite(&format!("{q}.rpm"), n.rpm)?;
            if j > 0 && n.rpm <= t[j - 1].rpm {
                return Err(ParamError::OutOfRange {
                    field: format!("{q}.rpm"),
                    value: n.rpm,
                    allowed: Allowed::words(format!(
                        "greater than the previous node's rpm ({})",
                        t[j - 1].rpm
                    ))
                    .with_lower(t[j - 1].rpm, false, "rpm"),
                });
            }
            match (n.amplitude, n.amplitude_percent) {
                (Some(_), Some(_)) => {
                    return Err(ParamError::Conflict {
                        first: format!("{q}.amplitude"),
                        second: format!("{q}.amplitude_percent"),
                    })
                }
                (None, None) => {
                    return Err(ParamError::Missing {
                        field: format!("{q}.amplitude"),
                        reason: format!(" (or {q}.amplitude_percent)"),
                    })
                }
                (Some(a), None) if !percent => {
                    non_negative(&format!("{q}.amplitude"), a, "rad/s")?;
                }
                (None, Some(a)) if percent => {
                    non_negative(&format!("{q}.amplitude_percent"), a, "%")?;
                }
                _ => {
                    let (this, first) = if percent {
                        ("amplitude", "amplitude_percent")
                    } else {
                        ("amplitude_percent", "amplitude")
                    };
                    return Err(ParamError::Conflict {
                        first: format!("{p}.table[0].{first}"),
                        second: format!("{q}.{this} (every node of a table the same kind)"),
                    });
                }
            }
        }
        Ok(())
    }
}

/// `steps` engine speeds from `from` to `to`, rpm.
fn rpm_values(r: &RpmFile) -> Result<Vec<f64>, ParamError> {
    positive("rpm.from", r.from, "rpm")?;
    positive("rpm.to", r.to, "rpm")?;
    let n = whole("rpm.steps", r.steps, 1.0, f64::from(MAX_STEPS))? as usize;
    Ok((0..n)
        .map(|i| {
            if n == 1 {
                r.from
            } else {
                r.from + (r.to - r.from) * i as f64 / (n - 1) as f64
            }
        })
        .collect())
}

impl RunupFile {
    /// Validates the document: the target (gearbox or scenario), the engine and its orders, the
    /// rpm range (the engine, the gearbox or scenario checked at every rpm: an error names the
    /// field, `rpm.from`/`rpm.to` for a speed out of range), the speeds, the Campbell settings
    /// and the work of all the runs.
    pub fn validate(&self) -> Result<Runup, ParamError> {
        let target = self.target()?;
        for (i, o) in self.engine.orders.iter().enumerate() {
            o.check(&format!("engine.orders[{i}]"))?;
        }
        if self.engine.orders.is_empty() {
            return Err(ParamError::Missing {
                field: "engine.orders[0]".into(),
                reason: " (at least one engine order)".into(),
            });
        }
        let rpm = rpm_values(&self.rpm)?;
        let mut r = Runup {
            target,
            cylinders: self.engine.cylinders,
            strokes: self.engine.strokes.unwrap_or(4.0),
            orders: self.engine.orders.clone(),
            rpm,
            speeds: Vec::new(),
            stages: 0,
            campbell: Campbell {
                signal: CampbellSignal::Displacement,
                idler: None,
                samples_per_period: 64,
                max_frequency_hz: 1.0,
                bins: DEFAULT_BINS,
            },
            notes: self.notes.clone(),
        };
        let mut per_run = None;
        let last = r.rpm.len() - 1;
        // The ends first: a speed out of the engine's range is out at an end of the range.
        let order = [0, last].into_iter().chain(1..last);
        for i in order {
            let v = r.rpm[i];
            let end = match i {
                0 => "rpm.from",
                i if i == last => "rpm.to",
                _ => "rpm.steps",
            };
            let w = r.check_at(v).map_err(|e| at_rpm(e, end))?;
            per_run.get_or_insert(w);
        }
        r.stages = match &r.target {
            Target::Gearbox(g) => g.stages.len(),
            Target::Scenario(_) => 0,
        };
        r.speeds = self.speeds(r.stages)?;
        r.campbell = self.campbell(&r)?;
        let runs_per_rpm = r.runs_per_rpm();
        let per_run = per_run.expect("at least one rpm");
        let runs = runs_per_rpm * r.rpm.len() as u64;
        limits::check_runup(per_run, runs_per_rpm, runs, self.rpm.steps)?;
        Ok(r)
    }

    fn target(&self) -> Result<Target, ParamError> {
        match (&self.gearbox, &self.scenario) {
            (Some(_), Some(_)) => Err(ParamError::Conflict {
                first: "gearbox".into(),
                second: "scenario".into(),
            }),
            (None, None) => Err(ParamError::Missing {
                field: "gearbox".into(),
                reason: " (or scenario)".into(),
            }),
            (Some(g), None) => {
                let mut f: GearboxFile = match g {
                    BaseGearbox::Inline(f) => (**f).clone(),
                    BaseGearbox::Preset(name) => {
                        parse_file(lookup(GEARBOX_PRESETS, name).ok_or_else(|| {
                            unknown("gearbox", "a gearbox object or a gearbox preset name", {
                                GEARBOX_PRESETS.iter().map(|(n, _)| *n).collect()
                            })
                        })?)?
                    }
                };
                if let Some(r) = &self.run {
                    f.run.overlay(r);
                }
                f.excitation = None;
                f.engine = None;
                Ok(Target::Gearbox(Box::new(f)))
            }
            (None, Some(s)) => {
                let mut f: ScenarioFile = match s {
                    BaseScenario::Inline(f) => (**f).clone(),
                    BaseScenario::Preset(name) => {
                        parse_file(presets::preset(name).ok_or_else(|| {
                            unknown("scenario", "a scenario object or a preset name", {
                                presets::PRESETS.iter().map(|(n, _)| *n).collect()
                            })
                        })?)?
                    }
                };
                if let Some(r) = &self.run {
                    f.run.overlay(r);
                }
                Ok(Target::Scenario(Box::new(f)))
            }
        }
    }

    /// The working speeds (1-based) of a gearbox of `n` stages (0: a scenario).
    fn speeds(&self, n: usize) -> Result<Vec<usize>, ParamError> {
        let Some(list) = &self.speeds else {
            return Ok((1..=n).collect());
        };
        if n == 0 {
            return Err(ParamError::Conflict {
                first: "scenario".into(),
                second: "speeds (a gearbox's working speeds)".into(),
            });
        }
        if list.is_empty() {
            return Err(ParamError::Missing {
                field: "speeds[0]".into(),
                reason: " (at least one working speed, or leave speeds out)".into(),
            });
        }
        let mut out = Vec::with_capacity(list.len());
        for (i, &v) in list.iter().enumerate() {
            let e = whole(&format!("speeds[{i}]"), v, 1.0, n as f64)? as usize;
            if out.contains(&e) {
                return Err(ParamError::Conflict {
                    first: format!("speeds[{}]", out.iter().position(|&x| x == e).unwrap_or(0)),
                    second: format!("speeds[{i}] (the same speed twice)"),
                });
            }
            out.push(e);
        }
        Ok(out)
    }

    /// The Campbell settings, validated against the run-up `r`.
    fn campbell(&self, r: &Runup) -> Result<Campbell, ParamError> {
        let c = self.campbell.unwrap_or_default();
        let idler = match c.idler {
            None => None,
            Some(_) if r.stages == 0 => {
                return Err(ParamError::Conflict {
                    first: "scenario".into(),
                    second: "campbell.idler (a gearbox's idler)".into(),
                })
            }
            Some(id) => {
                let n = r.stages as f64;
                let e = whole("campbell.idler.speed", id.speed, 1.0, n)? as usize;
                let i = whole("campbell.idler.stage", id.stage, 1.0, n)? as usize;
                if !r.speeds.contains(&e) {
                    return Err(ParamError::OutOfRange {
                        field: "campbell.idler.speed".into(),
                        value: id.speed,
                        allowed: Allowed::words(format!("one of the speeds run ({:?})", r.speeds)),
                    });
                }
                if i == e {
                    return Err(ParamError::OutOfRange {
                        field: "campbell.idler.stage".into(),
                        value: id.stage,
                        allowed: Allowed::words(
                            "a stage other than the engaged one (campbell.idler.speed)",
                        ),
                    });
                }
                Some((e, i))
            }
        };
        let top_order = r.orders.iter().map(|o| o.order).fold(0.0, f64::max);
        let rpm_max = r.rpm.iter().copied().fold(0.0, f64::max);
        let rpm_min = r.rpm.iter().copied().fold(f64::INFINITY, f64::min);
        let max_frequency_hz = match c.max_frequency_hz {
            Some(f) => positive("campbell.max_frequency_hz", f, "Hz")?,
            None => 2.0 * top_order * rpm_max / 60.0,
        };
        let bins = match c.bins {
            Some(b) => whole("campbell.bins", b, 2.0, f64::from(MAX_BINS))? as u32,
            None => DEFAULT_BINS,
        };
        // The longest period, s, and the samples per period that sample 2 × f_max there.
        let t_max = 60.0 * (r.strokes / 2.0).floor() / rpm_min;
        let nyquist = (2.0 * max_frequency_hz * t_max).ceil();
        let samples_per_period = match c.samples_per_period {
            Some(s) => {
                let lo = f64::from(MIN_CAMPBELL_SAMPLES).max(nyquist + 1.0);
                let hi = f64::from(MAX_CAMPBELL_SAMPLES);
                if lo > hi {
                    return Err(too_high(max_frequency_hz, hi / (2.0 * t_max)));
                }
                whole("campbell.samples_per_period", s, lo, hi)? as u32
            }
            None => {
                let want = (2.0 * nyquist).max(64.0);
                if want > f64::from(MAX_CAMPBELL_SAMPLES) {
                    return Err(too_high(
                        max_frequency_hz,
                        f64::from(MAX_CAMPBELL_SAMPLES) / (4.0 * t_max),
                    ));
                }
                (want as u32).next_power_of_two()
            }
        };
        Ok(Campbell {
            signal: c.signal,
            idler,
            samples_per_period,
            max_frequency_hz,
            bins,
        })
    }
}

/// `campbell.max_frequency_hz` above what the sampling allows (`hi`, Hz).
fn too_high(value: f64, hi: f64) -> ParamError {
    ParamError::OutOfRange {
        field: "campbell.max_frequency_hz".into(),
        value,
        allowed: Allowed::words(format!(
            "at most {hi} Hz (65536 samples per period at the lowest rpm)"
        ))
        .with_upper(hi, true, "Hz"),
    }
}

/// A preset name that is not one.
fn unknown(field: &str, what: &str, names: Vec<&str>) -> ParamError {
    ParamError::OutOfRange {
        field: field.into(),
        value: f64::NAN,
        allowed: format!("{what} ({})", names.join(", ")).into(),
    }
}

/// An error at one rpm in the run-up's terms: the engine's speed is the range's end `field`
/// (`rpm.from` or `rpm.to`, or `rpm.steps` for an inner value of the range); the gearbox's and
/// scenario's own fields are already under `gearbox.` / `scenario.`, the engine's as written.
fn at_rpm(e: ParamError, field: &str) -> ParamError {
    if e.field() == "engine.rpm" {
        return rename(e, "engine.rpm", field);
    }
    e
}

impl Runup {
    /// The engine form at `rpm`: the order amplitudes at that speed.
    pub fn engine_at(&self, rpm: f64) -> EngineFile {
        EngineFile {
            rpm,
            cylinders: self.cylinders,
            strokes: Some(self.strokes),
            orders: Some(self.orders.iter().map(|o| o.at(rpm)).collect()),
            firing_amplitude: None,
        }
    }

    /// The gearbox document at `rpm` (`None` for a scenario run-up): the base with `engine`
    /// set to [`Runup::engine_at`].
    pub fn gearbox_file_at(&self, rpm: f64) -> Option<GearboxFile> {
        match &self.target {
            Target::Gearbox(g) => Some(GearboxFile {
                engine: Some(self.engine_at(rpm)),
                ..(**g).clone()
            }),
            Target::Scenario(_) => None,
        }
    }

    /// The scenario document at `rpm` (`None` for a gearbox run-up): the base with its
    /// excitation replaced by `excitation.engine` = [`Runup::engine_at`].
    pub fn scenario_file_at(&self, rpm: f64) -> Option<ScenarioFile> {
        match &self.target {
            Target::Scenario(s) => Some(ScenarioFile {
                excitation: ExcitationFile {
                    period: None,
                    harmonics: None,
                    engine: Some(self.engine_at(rpm)),
                },
                ..(**s).clone()
            }),
            Target::Gearbox(_) => None,
        }
    }

    /// The validated gearbox at `rpm` (`None` for a scenario run-up).
    pub fn gearbox_at(&self, rpm: f64) -> Option<Result<Gearbox, ParamError>> {
        self.gearbox_file_at(rpm).map(|f| f.validate())
    }

    /// The validated scenario at `rpm` (`None` for a gearbox run-up); its errors name the
    /// engine as `engine.…`.
    pub fn scenario_at(&self, rpm: f64) -> Option<Result<Scenario, ParamError>> {
        self.scenario_file_at(rpm).map(|f| {
            f.validate()
                .map_err(|e| rename(e, "excitation.engine", "engine"))
        })
    }

    /// Validates the target at `rpm`; the work estimate of one of its runs.
    fn check_at(&self, rpm: f64) -> Result<limits::Work, ParamError> {
        if let Some(g) = self.gearbox_at(rpm) {
            let g = g.map_err(|e| prefix(e, "gearbox."))?;
            let s = g.idler_scenario(1, 2);
            return Ok(limits::Work::of_scenario(&s));
        }
        let s = self
            .scenario_at(rpm)
            .expect("a scenario run-up")
            .map_err(|e| prefix(e, "scenario."))?;
        Ok(limits::Work::of_scenario(&s))
    }

    /// Simulations at each rpm: every idler of every speed run, and one more for the Campbell row.
    pub fn runs_per_rpm(&self) -> u64 {
        if self.stages == 0 {
            2
        } else {
            self.speeds.len() as u64 * (self.stages as u64 - 1) + 1
        }
    }

    /// The engine speeds, rpm.
    pub fn rpm(&self) -> &[f64] {
        &self.rpm
    }

    /// The working speeds run, 1-based (empty for a scenario run-up).
    pub fn speeds(&self) -> &[usize] {
        &self.speeds
    }

    /// Stages of the gearbox (0 for a scenario run-up).
    pub fn stages(&self) -> usize {
        self.stages
    }

    /// The Campbell settings.
    pub fn campbell(&self) -> Campbell {
        self.campbell
    }

    /// The engine orders (per revolution) drawn as lines `f = order · rpm / 60` on the Campbell.
    pub fn orders(&self) -> Vec<f64> {
        self.orders.iter().map(|o| o.order).collect()
    }

    /// The document's notes.
    pub fn notes(&self) -> Option<&str> {
        self.notes.as_deref()
    }

    /// Parses and validates a run-up from JSON text.
    pub fn from_json(json: &str) -> Result<Self, ParamError> {
        parse_file::<RunupFile>(json)?.validate()
    }
}

/// `e` with its field under `p` unless it is the engine's own (`engine.…`).
fn prefix(e: ParamError, p: &str) -> ParamError {
    if e.field().starts_with("engine") {
        return e;
    }
    match e {
        ParamError::Missing { field, reason } => ParamError::Missing {
            field: format!("{p}{field}"),
            reason,
        },
        ParamError::Conflict { first, second } => ParamError::Conflict {
            first: format!("{p}{first}"),
            second: format!("{p}{second}"),
        },
        other => rename(other, "", p),
    }
}
