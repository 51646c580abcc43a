//! The run-up (docs/model.md section 4, "Run-up"): at every engine speed of a [`Runup`], the
//! engine form at that rpm is converted to the excitation exactly as `crate::doc::engine` does,
//! and the gearbox is evaluated with it, every idler of each working speed run (identical idler
//! scenarios once), with its rattle metrics and its level of paper (11); the per-speed totals of
//! paper (13), the worst case, and one row of the Campbell diagram: the amplitude spectrum of
//! one idler's displacement or of its impact sequence on a common frequency grid.
//!
//! Campbell rows, as implemented: over the analysed window (the first `P` recorded periods, `P`
//! the largest multiple of the motion's period within them, as a spectrum's default) of length
//! `D = P T`, with the periodic Hann window `w(τ) = ½ (1 − cos(2π τ / D))`:
//!
//! - displacement: `N = P · samples_per_period` samples `x_n` at `τ_n = n D / N`, mean removed,
//!   `A(f) = 2 |Σ w_n x_n e^{−2πi f τ_n}| / Σ w_n` (m);
//! - impacts: the impact sequence `Σ I_k δ(t − t_k)` of the window,
//!   `A(f) = 2 |Σ w(τ_k) I_k e^{−2πi f τ_k}| / (D / 2)` (N), `D / 2` being `∫ w`;
//!
//! at `f_j = j f_max / (bins − 1)`, j = 0 … bins − 1 (the value at f = 0 is not doubled). So a
//! sinusoid of amplitude a at a grid frequency that is a multiple of 1/D reads a, and one impact
//! I per period T shows lines 2 I / T at the multiples of 1/T (the Fourier series of the train);
//! the window keeps lines between grid points from leaking far. The idler is the document's
//! `campbell.idler`, or at each rpm the loudest (largest dissipated power), named in each row.
//!
//! Natively the rpm values are spread over all cores (rayon); in wasm they run in turn and the
//! page spreads them over Web Workers with [`points`] and [`merge`]: any split of the rpm indices,
//! merged, equals [`run`].

use super::{energetic_sum, sound_pressure_level};
use crate::analysis::metrics::Metrics;
use crate::analysis::spectrum::whole_motion_periods;
pub use crate::doc::runup::{Campbell, CampbellSignal, Runup, RunupFile};
use crate::error::{Error, ParamError, SolverError};
use crate::model::Scenario;
use crate::solver::{simulate, simulate_with, Options, Simulation};
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// One idler at one rpm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunupIdler {
    /// Stage of the idler, 1-based (0: the single pair of a scenario run-up).
    pub stage: usize,
    /// The stage's name (`pair` for a scenario run-up).
    pub name: String,
    /// Its rattle metrics (with `spl_db` for a gearbox).
    pub metrics: Metrics,
    /// Its level l_p of paper (11), dB (a gearbox only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub level_db: Option<f64>,
    /// Period n of the motion (excitation periods), `None` when not periodic.
    pub period: Option<u32>,
}

/// One working speed at one rpm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunupSpeed {
    /// Working speed, 1-based (0: a scenario run-up).
    pub speed: usize,
    /// Total level l_psum,e of paper (13), dB (a gearbox only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total_db: Option<f64>,
    /// The idlers of this speed, in stage order.
    pub idlers: Vec<RunupIdler>,
}

/// The worst case at one rpm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Worst {
    /// Working speed of the idler with the largest dissipated power.
    pub speed: usize,
    /// Its stage.
    pub stage: usize,
    /// Its dissipated power, W.
    pub dissipated_power_w: f64,
    /// The largest per-speed total Y_r of paper (12), dB (a gearbox only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total_db: Option<f64>,
    /// The working speed of that total (a gearbox only).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub total_speed: Option<usize>,
}

/// The results at one rpm.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunupPoint {
    /// Engine speed, rpm.
    pub rpm: f64,
    /// Base period of the excitation, `60 · (strokes / 2) / rpm` s.
    pub period_s: f64,
    /// The working speeds run.
    pub speeds: Vec<RunupSpeed>,
    /// The worst case.
    pub worst: Worst,
}

/// One row of the Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellRow {
    /// Working speed of the idler analysed (0: a scenario run-up).
    pub speed: usize,
    /// Its stage (0: a scenario run-up).
    pub stage: usize,
    /// Periods analysed P.
    pub periods: u32,
    /// Amplitudes on the grid, in the signal's unit.
    pub amplitude: Vec<f64>,
}

/// One rpm as a page worker computes it: its index, its results and its Campbell row.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PointResult {
    /// Index of the rpm in the run-up's values.
    pub index: usize,
    /// The results.
    pub point: RunupPoint,
    /// The Campbell row.
    pub campbell: CampbellRow,
}

/// The Campbell diagram.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CampbellResult {
    /// Engine speeds of the rows, rpm.
    pub rpm: Vec<f64>,
    /// The common frequency grid, Hz.
    pub frequency_hz: Vec<f64>,
    /// Amplitudes, one row per rpm, one value per frequency.
    pub amplitude: Vec<Vec<f64>>,
    /// The idler of each row: `[speed, stage]` (0, 0 for a scenario run-up).
    pub idlers: Vec<[usize; 2]>,
    /// `displacement` or `impacts`.
    pub signal: CampbellSignal,
    /// Unit of the amplitudes: `m` or `N`.
    pub unit: String,
    /// The window, `hann`.
    pub window: String,
    /// Engine orders per revolution, drawn as lines `f = order · rpm / 60`.
    pub orders: Vec<f64>,
}

/// A finished run-up.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunupResult {
    /// Engine speeds, rpm.
    pub rpm: Vec<f64>,
    /// Per rpm.
    pub points: Vec<RunupPoint>,
    /// The Campbell diagram.
    pub campbell: CampbellResult,
}

/// One idler's run: its metrics and summary.
struct IdlerRun {
    metrics: Metrics,
    max_abs_intensity: f64,
    period: Option<u32>,
}

fn run_idler(s: &Scenario) -> Result<IdlerRun, Error> {
    let sim = simulate(s)?;
    Ok(IdlerRun {
        metrics: Metrics::of(&sim, s),
        max_abs_intensity: sim.summary.max_abs_intensity,
        period: sim.summary.period,
    })
}

/// The results at rpm index `index` of `r`.
pub fn point(r: &Runup, index: usize) -> Result<PointResult, Error> {
    let rpm = *r
        .rpm()
        .get(index)
        .ok_or_else(|| index_error(index, r.rpm().len()))?;
    let (speeds, scenario_of) = match r.gearbox_at(rpm) {
        Some(g) => gearbox_point(r, &g?)?,
        None => {
            let s = r.scenario_at(rpm).expect("a scenario run-up")?;
            let run = run_idler(&s)?;
            let idler = RunupIdler {
                stage: 0,
                name: "pair".into(),
                metrics: run.metrics,
                level_db: None,
                period: run.period,
            };
            let speeds = vec![RunupSpeed {
                speed: 0,
                total_db: None,
                idlers: vec![idler],
            }];
            (speeds, Box::new(move |_, _| s.clone()) as ScenarioOf)
        }
    };
    let worst = worst(&speeds);
    let (speed, stage) = r.campbell().idler.unwrap_or((worst.speed, worst.stage));
    let s = scenario_of(speed, stage);
    let campbell = campbell_row(&s, r.campbell(), speed, stage)?;
    Ok(PointResult {
        index,
        point: RunupPoint {
            rpm,
            period_s: s.excitation().period(),
            speeds,
            worst,
        },
        campbell,
    })
}

/// The scenario of idler `(speed, stage)` at the point's rpm.
type ScenarioOf = Box<dyn Fn(usize, usize) -> Scenario>;

/// Every idler of the run-up's speeds in gearbox `g` (identical scenarios run once).
fn gearbox_point(
    r: &Runup,
    g: &crate::model::gearbox::Gearbox,
) -> Result<(Vec<RunupSpeed>, ScenarioOf), Error> {
    let n = g.speeds();
    let mut distinct: Vec<(Scenario, IdlerRun)> = Vec::new();
    let mut speeds = Vec::with_capacity(r.speeds().len());
    for &e in r.speeds() {
        let mut idlers = Vec::with_capacity(n - 1);
        for i in (1..=n).filter(|&i| i != e) {
            let s = g.idler_scenario(i, e);
            let k = match distinct.iter().position(|d| d.0 == s) {
                Some(k) => k,
                None => {
                    let run = run_idler(&s)?;
                    distinct.push((s, run));
                    distinct.len() - 1
                }
            };
            let run = &distinct[k].1;
            let level = sound_pressure_level(g.k(), run.max_abs_intensity, g.l_basic());
            idlers.push(RunupIdler {
                stage: i,
                name: g.stages()[i - 1].name().to_string(),
                metrics: run.metrics.with_spl(level),
                level_db: Some(level),
                period: run.period,
            });
        }
        let total = energetic_sum(idlers.iter().filter_map(|i| i.level_db));
        speeds.push(RunupSpeed {
            speed: e,
            total_db: Some(total),
            idlers,
        });
    }
    let g = g.clone();
    Ok((speeds, Box::new(move |e, i| g.idler_scenario(i, e))))
}

/// The idler with the largest dissipated power (the first in speed and stage order on a tie)
/// and the largest per-speed total.
fn worst(speeds: &[RunupSpeed]) -> Worst {
    let mut w = Worst {
        speed: speeds[0].speed,
        stage: speeds[0].idlers[0].stage,
        dissipated_power_w: speeds[0].idlers[0].metrics.dissipated_power_w,
        total_db: None,
        total_speed: None,
    };
    for s in speeds {
        for i in &s.idlers {
            if i.metrics.dissipated_power_w > w.dissipated_power_w {
                (w.speed, w.stage) = (s.speed, i.stage);
                w.dissipated_power_w = i.metrics.dissipated_power_w;
            }
        }
        if let Some(t) = s.total_db {
            if w.total_db.is_none_or(|b| t > b) {
                (w.total_db, w.total_speed) = (Some(t), Some(s.speed));
            }
        }
    }
    w
}

/// The Campbell row of scenario `s` (see the module docs).
fn campbell_row(
    s: &Scenario,
    c: Campbell,
    speed: usize,
    stage: usize,
) -> Result<CampbellRow, Error> {
    let keep = c.signal == CampbellSignal::Displacement;
    let opts = Options {
        keep_trajectory: keep,
        keep_transient: false,
    };
    let sim = simulate_with(s, opts, &mut |_, _| true)?;
    let t = s.excitation().period();
    let p = whole_motion_periods(s.run().record_periods, sim.summary.period);
    let d = f64::from(p) * t;
    let grid = grid(c);
    let amplitude = match c.signal {
        CampbellSignal::Displacement => displacement_row(&sim, p, c.samples_per_period, d, &grid)?,
        CampbellSignal::Impacts => impacts_row(&sim, d, &grid),
    };
    Ok(CampbellRow {
        speed,
        stage,
        periods: p,
        amplitude,
    })
}

/// The common frequency grid, Hz.
fn grid(c: Campbell) -> Vec<f64> {
    let n = c.bins as usize;
    (0..n)
        .map(|j| c.max_frequency_hz * j as f64 / (n - 1) as f64)
        .collect()
}

/// The periodic Hann window at `τ / D = u`.
fn hann(u: f64) -> f64 {
    0.5 * (1.0 - (TAU * u).cos())
}

/// `2 |Σ a_n e^{−2πi f τ_n}| / norm` at each grid frequency (not doubled at f = 0).
fn line_amplitudes(terms: &[(f64, f64)], norm: f64, grid: &[f64]) -> Vec<f64> {
    grid.iter()
        .map(|&f| {
            let (mut re, mut im) = (0.0, 0.0);
            for &(tau, a) in terms {
                let (s, c) = (TAU * f * tau).sin_cos();
                re += a * c;
                im -= a * s;
            }
            let m = (re * re + im * im).sqrt() / norm;
            if f == 0.0 {
                m
            } else {
                2.0 * m
            }
        })
        .collect()
}

fn displacement_row(
    sim: &Simulation,
    p: u32,
    samples_per_period: u32,
    d: f64,
    grid: &[f64],
) -> Result<Vec<f64>, Error> {
    let n = (p * samples_per_period) as usize;
    let t0 = sim.record_start;
    let x = (0..n)
        .map(|i| {
            let tau = d * i as f64 / n as f64;
            let st = sim
                .trajectory
                .state_at(t0 + tau)
                .ok_or_else(|| ParamError::Missing {
                    field: "trajectory".into(),
                    reason: format!(" at t = {} s (no recorded segment holds it)", t0 + tau),
                })?;
            Ok(st.x)
        })
        .collect::<Result<Vec<f64>, ParamError>>()?;
    let mean = x.iter().sum::<f64>() / n as f64;
    let mut norm = 0.0;
    let terms: Vec<(f64, f64)> = (x.iter().enumerate())
        .map(|(i, v)| {
            let u = i as f64 / n as f64;
            let w = hann(u);
            norm += w;
            (d * u, w * (v - mean))
        })
        .collect();
    Ok(line_amplitudes(&terms, norm, grid))
}

fn impacts_row(sim: &Simulation, d: f64, grid: &[f64]) -> Vec<f64> {
    let t0 = sim.record_start;
    let terms: Vec<(f64, f64)> = (sim.impacts.iter())
        .map(|i| (i.t - t0, i.intensity))
        .filter(|&(tau, _)| tau >= 0.0 && tau < d)
        .map(|(tau, a)| (tau, hann(tau / d) * a))
        .collect();
    line_amplitudes(&terms, d / 2.0, grid)
}

fn index_error(index: usize, len: usize) -> Error {
    ParamError::OutOfRange {
        field: "index".into(),
        value: index as f64,
        allowed: crate::error::Allowed::words(format!("from 0 to {}", len.saturating_sub(1)))
            .with_lower(0.0, true, "")
            .with_upper(len.saturating_sub(1) as f64, true, "")
            .whole_number(),
    }
    .into()
}

/// The rpm indices `from..to` (half-open) of `r`, as a page worker computes its share;
/// `progress(done, total)` after each (natively after each chunk of them, computed in parallel),
/// `false` cancels.
pub fn points(
    r: &Runup,
    from: usize,
    to: usize,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<Vec<PointResult>, Error> {
    let n = r.rpm().len();
    if from > to || to > n {
        return Err(ParamError::OutOfRange {
            field: if to > n { "to" } else { "from" }.into(),
            value: if to > n { to as f64 } else { from as f64 },
            allowed: crate::error::Allowed::words(format!("0 ≤ from ≤ to ≤ {n}"))
                .with_lower(0.0, true, "")
                .with_upper(n as f64, true, "")
                .whole_number(),
        }
        .into());
    }
    let indices: Vec<usize> = (from..to).collect();
    let total = indices.len();
    let mut out = Vec::with_capacity(total);
    #[cfg(not(target_arch = "wasm32"))]
    let chunk = rayon::current_num_threads().max(1);
    #[cfg(target_arch = "wasm32")]
    let chunk = 1;
    for part in indices.chunks(chunk) {
        #[cfg(not(target_arch = "wasm32"))]
        let res: Result<Vec<PointResult>, Error> = {
            use rayon::prelude::*;
            part.par_iter().map(|&i| point(r, i)).collect()
        };
        #[cfg(target_arch = "wasm32")]
        let res: Result<Vec<PointResult>, Error> = part.iter().map(|&i| point(r, i)).collect();
        out.extend(res?);
        if !progress(out.len(), total) {
            return Err(SolverError::Interrupted { work: "run-up" }.into());
        }
    }
    Ok(out)
}

/// The whole run-up from the points of any split (`chunks`, in any order): every rpm index
/// exactly once, each point at its own rpm. Equals [`run`].
pub fn merge(r: &Runup, chunks: Vec<Vec<PointResult>>) -> Result<RunupResult, Error> {
    let n = r.rpm().len();
    let mut slots: Vec<Option<PointResult>> = vec![None; n];
    for p in chunks.into_iter().flatten() {
        let bad = |allowed: String| -> Error {
            ParamError::OutOfRange {
                field: "chunks".into(),
                value: p.index as f64,
                allowed: allowed.into(),
            }
            .into()
        };
        if p.index >= n || p.point.rpm.to_bits() != r.rpm()[p.index].to_bits() {
            return Err(bad(format!(
                "points of this run-up: index from 0 to {} at its own rpm",
                n - 1
            )));
        }
        if slots[p.index].is_some() {
            return Err(bad("every rpm index once (this one is given twice)".into()));
        }
        let k = p.index;
        slots[k] = Some(p);
    }
    let mut points = Vec::with_capacity(n);
    let mut rows = Vec::with_capacity(n);
    for (k, s) in slots.into_iter().enumerate() {
        let p = s.ok_or_else(|| ParamError::Missing {
            field: format!("chunks (rpm index {k})"),
            reason: " (every rpm index once)".into(),
        })?;
        points.push(p.point);
        rows.push(p.campbell);
    }
    let c = r.campbell();
    Ok(RunupResult {
        rpm: r.rpm().to_vec(),
        points,
        campbell: CampbellResult {
            rpm: r.rpm().to_vec(),
            frequency_hz: grid(c),
            idlers: rows.iter().map(|w| [w.speed, w.stage]).collect(),
            amplitude: rows.into_iter().map(|w| w.amplitude).collect(),
            signal: c.signal,
            unit: c.signal.unit().into(),
            window: "hann".into(),
            orders: r.orders(),
        },
    })
}

/// Runs the whole run-up; `progress(done, total)` counts rpm values (false cancels).
pub fn run(
    r: &Runup,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<RunupResult, Error> {
    let all = points(r, 0, r.rpm().len(), progress)?;
    merge(r, vec![all])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_windowed_sinusoid_on_the_grid_reads_its_amplitude() {
        // 1.3 mm at 12.5 Hz over D = 0.8 s (ten 80 ms periods), 256 samples a period, the
        // window and normalisation of `displacement_row`.
        let (d, n) = (0.8, 2560);
        let mut norm = 0.0;
        let terms: Vec<(f64, f64)> = (0..n)
            .map(|i| {
                let u = i as f64 / n as f64;
                let w = hann(u);
                norm += w;
                (d * u, w * 1.3e-3 * (TAU * 12.5 * d * u + 0.4).sin())
            })
            .collect();
        let a = line_amplitudes(&terms, norm, &[12.5, 25.0, 50.0]);
        assert!((a[0] - 1.3e-3).abs() < 1e-15, "{}", a[0]);
        // The Hann window's sidelobes vanish on the multiples of 1/D beyond the first.
        assert!(a[1] < 1e-15 && a[2] < 1e-15, "{a:?}");
    }

    #[test]
    fn one_impact_a_period_shows_lines_two_i_over_t() {
        // I = 0.02 N·s once every T = 80 ms over 100 periods: the train's Fourier series has
        // lines 2 I / T = 0.5 N at every multiple of 1/T, and nothing at half-way points.
        let (t, p, i) = (0.08, 100, 0.02);
        let d = t * f64::from(p);
        let terms: Vec<(f64, f64)> = (0..p)
            .map(|k| {
                let tau = f64::from(k) * t + 0.013;
                (tau, hann(tau / d) * i)
            })
            .collect();
        let a = line_amplitudes(&terms, d / 2.0, &[12.5, 25.0, 18.75]);
        assert!((a[0] - 2.0 * i / t).abs() < 1e-12, "{a:?}");
        assert!((a[1] - 2.0 * i / t).abs() < 1e-12, "{a:?}");
        assert!(a[2] < 1e-12, "{a:?}");
    }
}
