//! The run-up (docs/model.md section 4, "Run-up"): at every engine speed of a [`Runup`], the
//! engine form at that rpm is converted to the excitation exactly as `crate::doc::engine` does,
//! and the gearbox is evaluated with it, every idler of each working speed run (identical idler
//! scenarios once), with its rattle metrics and its level of paper (11); the per-speed totals of
//! paper (13), the worst case, and one row of the Campbell diagram: the amplitude spectrum of
//! one idler's displacement or of its impact sequence on a common frequency grid.
//!
//! Campbell rows, as implemented: over the analysed window (the first `P` recorded periods, `P`
//! the largest multiple of the motion's period within them, as a spectrum's default) of length
//! `D = P T`, the native lines at `k / D` Hz (no window: a periodic motion over whole periods has
//! every line on a native bin):
//!
//! - displacement: the amplitude spectrum of `crate::analysis::spectrum` (`N = P ·
//!   samples_per_period` samples, mean removed, `2 |X_k| / N`), m;
//! - impacts: the impact sequence `Σ I_k δ(t − t_k)` of the window, `A_k = 2 |Σ I_i e^{−2πi k
//!   τ_i / D}| / D` (its Fourier-series line amplitudes), N;
//!
//! (not doubled at k = 0), put on the common grid `f_j = j f_max / (bins − 1)` by peak hold: each
//! grid value is the largest native line within half a grid step of it (the nearest native line
//! when the grid is finer than 1/D). So a sinusoid of amplitude a reads a at the grid point nearest
//! its frequency, and one impact I per period T shows lines 2 I / T at the multiples of 1/T. The
//! idler is the document's `campbell.idler`, or at each rpm the loudest (largest dissipated power),
//! named in each row.
//!
//! Natively the rpm values are spread over all cores (rayon); in wasm they run in turn and the
//! page spreads them over Web Workers with [`points`] and [`merge`]: any split of the rpm indices,
//! merged, equals [`run`].

use super::{energetic_sum, sound_pressure_level};
use crate::analysis::metrics::Metrics;
use crate::analysis::spectrum::{amplitude_spectrum, sample_window, whole_motion_periods};
use crate::analysis::sweep::index_error;
pub use crate::doc::runup::{Campbell, CampbellSignal, Runup, RunupFile};
use crate::error::{Error, ParamError};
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
    /// How the native lines were put on the grid: `none, peak hold onto the grid`.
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
    let step = c.max_frequency_hz / f64::from(c.bins - 1);
    let amplitude = match c.signal {
        CampbellSignal::Displacement => {
            displacement_row(&sim, p, c.samples_per_period, d, &grid, step)?
        }
        CampbellSignal::Impacts => impacts_row(&sim, d, &grid, step),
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

/// The native line amplitudes `native[k]` at `k / D` Hz onto the grid of spacing `step` Hz:
/// each grid value is the largest native line within half a step of it (`[f − step/2, f +
/// step/2)`), or the nearest native line when none is (a grid finer than 1/D).
fn peak_hold(native: &[f64], d: f64, grid: &[f64], step: f64) -> Vec<f64> {
    let at = |k: usize| native.get(k).copied().unwrap_or(0.0);
    grid.iter()
        .map(|&f| {
            let lo = ((f - step / 2.0) * d).ceil().max(0.0) as usize;
            let hi = ((f + step / 2.0) * d).ceil() as usize; // exclusive
            if hi <= lo {
                return at((f * d).round() as usize);
            }
            (lo..hi).map(at).fold(0.0, f64::max)
        })
        .collect()
}

/// Native bins needed to cover `grid` (spacing `step`) over a window of `d` s.
fn native_bins(grid: &[f64], step: f64, d: f64) -> usize {
    let top = grid.last().copied().unwrap_or(0.0);
    ((top + step / 2.0) * d).ceil() as usize + 1
}

fn displacement_row(
    sim: &Simulation,
    p: u32,
    samples_per_period: u32,
    d: f64,
    grid: &[f64],
    step: f64,
) -> Result<Vec<f64>, Error> {
    let n = (p * samples_per_period) as usize;
    let x = sample_window(sim, d, n, |st| st.x)?;
    let (_, native, _) = amplitude_spectrum(&x, d, 0);
    Ok(peak_hold(&native, d, grid, step))
}

/// The impact sequence's lines `A_k = 2 |Σ I_i e^{−2πi k τ_i / D}| / D` at `k / D` Hz, `A_0`
/// not doubled, for `k < bins` (the phasor `e^{−2πi τ/D}` raised by repeated multiplication,
/// renormalised every step).
fn impact_lines(impacts: &[(f64, f64)], d: f64, bins: usize) -> Vec<f64> {
    let mut re = vec![0.0; bins];
    let mut im = vec![0.0; bins];
    for &(tau, intensity) in impacts {
        let (s, c) = (TAU * tau / d).sin_cos();
        let (mut zr, mut zi) = (intensity, 0.0);
        for k in 0..bins {
            re[k] += zr;
            im[k] += zi;
            (zr, zi) = (zr * c + zi * s, zi * c - zr * s);
        }
    }
    (0..bins)
        .map(|k| {
            let m = (re[k] * re[k] + im[k] * im[k]).sqrt() / d;
            if k == 0 {
                m
            } else {
                2.0 * m
            }
        })
        .collect()
}

fn impacts_row(sim: &Simulation, d: f64, grid: &[f64], step: f64) -> Vec<f64> {
    let t0 = sim.record_start;
    let impacts: Vec<(f64, f64)> = (sim.impacts.iter())
        .map(|i| (i.t - t0, i.intensity))
        .filter(|&(tau, _)| tau >= 0.0 && tau < d)
        .collect();
    let native = impact_lines(&impacts, d, native_bins(grid, step, d));
    peak_hold(&native, d, grid, step)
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
    let res = crate::par::map_progress(&indices, |&i| point(r, i), &mut |done| {
        progress(done, total)
    });
    crate::par::interrupted(res, "run-up")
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
            window: "none, peak hold onto the grid".into(),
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
    fn one_impact_a_period_shows_lines_two_i_over_t_at_the_multiples_of_one_over_t() {
        // I = 0.02 N·s once every T = 80 ms over 100 periods: the train's Fourier series has
        // lines 2 I / T = 0.5 N at every multiple of 1/T = 12.5 Hz, the mean I / T at 0, and
        // nothing between (bins of 1/D = 0.125 Hz).
        let (t, p, i) = (0.08, 100, 0.02);
        let d = t * f64::from(p);
        let impacts: Vec<(f64, f64)> = (0..p).map(|k| (f64::from(k) * t + 0.013, i)).collect();
        let a = impact_lines(&impacts, d, 201);
        assert!((a[0] - i / t).abs() < 1e-12, "{}", a[0]);
        for k in [100, 200] {
            assert!((a[k] - 2.0 * i / t).abs() < 1e-12, "{}", a[k]);
        }
        assert!(a[150] < 1e-12 && a[37] < 1e-12, "{} {}", a[150], a[37]);
    }

    #[test]
    fn the_grid_holds_the_largest_line_within_half_a_step() {
        // Native bins of 1/D = 0.5 Hz; lines at 12.5 Hz (bin 25) and 26 Hz (bin 52) of 1 and 2.
        let d = 2.0;
        let mut native = vec![0.0; 101];
        native[25] = 1.0;
        native[52] = 2.0;
        // A 5 Hz grid: 12.5 Hz falls in the cell of 12.5 ± 2.5 → grid point 10 Hz holds
        // [7.5, 12.5), 15 Hz holds [12.5, 17.5): the line is at 15 Hz; 26 Hz at 25 Hz.
        let grid: Vec<f64> = (0..11).map(|j| 5.0 * f64::from(j)).collect();
        let g = peak_hold(&native, d, &grid, 5.0);
        assert_eq!(g[3], 1.0);
        assert_eq!(g[5], 2.0);
        assert_eq!(g.iter().filter(|&&v| v > 0.0).count(), 2);
        // A grid finer than 1/D reads the nearest native line.
        let fine = peak_hold(&native, d, &[12.4, 12.6, 13.0], 0.2);
        assert_eq!(fine, vec![1.0, 1.0, 0.0]);
    }
}
