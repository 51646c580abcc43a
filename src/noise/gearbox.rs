//! The worst-case rattle noise of a gearbox, paper (11)–(13): in every working speed e each
//! non-engaged idler is simulated, its level `l_p,i,e` computed from its largest impact-intensity
//! magnitude over the recorded periods, the levels summed energetically into `l_psum,e`, and
//! `Y_r = max_e l_psum,e`. Identical idler simulations (an idler on the output shaft sees the same
//! drive in every speed) are computed once. Natively the distinct idler runs are spread over all
//! cores (rayon) and collected in order, so the result is the sequential one bit for bit; in wasm
//! they run in turn.

use super::{energetic_sum, sound_pressure_level};
use crate::analysis::metrics::Metrics;
use crate::error::Error;
use crate::model::gearbox::Gearbox;
use crate::model::Scenario;
use crate::solver::simulate;
use serde::{Deserialize, Serialize};

/// One rattling idler in one working speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct IdlerNoise {
    /// Stage of the idler, 1-based.
    pub stage: usize,
    /// The stage's name.
    pub name: String,
    /// Largest impact-intensity magnitude over the recorded periods, N·s.
    pub max_abs_intensity: f64,
    /// Sound pressure level l_p of paper (11), dB.
    pub level_db: f64,
    /// Reported impacts per period.
    pub impacts_per_period: f64,
    /// Period n of the motion, `None` when not periodic.
    pub period: Option<u32>,
    /// The idler run's rattle metrics (impact rate Hz, RMS and largest |I| N·s, dissipated
    /// power W), with `spl_db` = `level_db`, paper (11). Absent in a result written before the
    /// metrics existed (read back as zeros).
    #[serde(default)]
    pub metrics: Metrics,
}

/// One working speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpeedNoise {
    /// Working speed e, 1-based (stage e engaged).
    pub speed: usize,
    /// Output over input shaft speed, z_in,e / z_out,e.
    pub ratio: f64,
    /// Total level l_psum,e of paper (13), dB.
    pub total_db: f64,
    /// The noise floor of this speed, dB: the total with no idler impacting,
    /// `L_basic + 10 lg(number of rattling idlers)`; no design can total less.
    pub floor_db: f64,
    /// The rattling idlers (every stage but e).
    pub idlers: Vec<IdlerNoise>,
    /// Stage (1-based) of the loudest idler in this speed.
    pub dominant_stage: usize,
}

/// The gearbox result.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GearboxNoise {
    /// Per working speed.
    pub speeds: Vec<SpeedNoise>,
    /// Worst case Y_r of paper (12), dB.
    pub worst_db: f64,
    /// The working speed of the worst case, 1-based.
    pub worst_speed: usize,
    /// Distinct idler simulations run (after removing identical ones).
    pub simulations: usize,
}

/// Evaluates the gearbox: every idler in every speed, with progress `(done, total)` after each
/// distinct simulation (return `false` to cancel).
pub fn evaluate_with(
    g: &Gearbox,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<GearboxNoise, Error> {
    let n = g.speeds();
    // Distinct scenarios first.
    let mut distinct: Vec<Scenario> = Vec::new();
    let mut index = vec![vec![usize::MAX; n]; n]; // [e][i]
    for e in 1..=n {
        for i in (1..=n).filter(|&i| i != e) {
            let s = g.idler_scenario(i, e);
            let k = match distinct.iter().position(|d| *d == s) {
                Some(k) => k,
                None => {
                    distinct.push(s);
                    distinct.len() - 1
                }
            };
            index[e - 1][i - 1] = k;
        }
    }
    let run = |s: &Scenario| simulate(s).map(|sim| (sim.summary, Metrics::of(&sim, s)));
    // Natively the distinct idler runs go over all cores (progress after each), in index
    // order: the sequential loop's result bit for bit.
    let total = distinct.len();
    let res = crate::par::map_progress(&distinct, run, &mut |done| progress(done, total));
    let results = crate::par::interrupted(res, "gearbox evaluation")?;
    let mut speeds = Vec::with_capacity(n);
    for e in 1..=n {
        let idlers: Vec<IdlerNoise> = (1..=n)
            .filter(|&i| i != e)
            .map(|i| {
                let (sum, metrics) = &results[index[e - 1][i - 1]];
                let level_db = sound_pressure_level(g.k, sum.max_abs_intensity, g.l_basic);
                IdlerNoise {
                    stage: i,
                    name: g.stages[i - 1].name.clone(),
                    max_abs_intensity: sum.max_abs_intensity,
                    level_db,
                    impacts_per_period: sum.impacts_per_period,
                    period: sum.period,
                    metrics: metrics.with_spl(level_db),
                }
            })
            .collect();
        speeds.push(speed_noise(e, g.ratio(e), idlers, g.l_basic));
    }
    Ok(with_worst(speeds, distinct.len()))
}

/// Working speed `e` from its idlers (levels already computed at `l_basic`, dB).
fn speed_noise(e: usize, ratio: f64, idlers: Vec<IdlerNoise>, l_basic: f64) -> SpeedNoise {
    let total_db = energetic_sum(idlers.iter().map(|i| i.level_db));
    let dominant_stage = idlers
        .iter()
        .max_by(|a, b| a.level_db.total_cmp(&b.level_db))
        .map_or(0, |i| i.stage);
    SpeedNoise {
        speed: e,
        ratio,
        total_db,
        floor_db: floor_db(l_basic, idlers.len()),
        idlers,
        dominant_stage,
    }
}

/// The noise floor of `rattling` idlers at basic level `l_basic`, dB:
/// `L_basic + 10 lg(rattling)`, the total when none impacts.
pub fn floor_db(l_basic: f64, rattling: usize) -> f64 {
    l_basic + 10.0 * (rattling as f64).log10()
}

fn with_worst(speeds: Vec<SpeedNoise>, simulations: usize) -> GearboxNoise {
    let (worst_db, worst_speed) = speeds
        .iter()
        .max_by(|a, b| a.total_db.total_cmp(&b.total_db))
        .map_or((f64::NEG_INFINITY, 0), |w| (w.total_db, w.speed));
    GearboxNoise {
        worst_db,
        worst_speed,
        simulations,
        speeds,
    }
}

/// The result of an evaluated gearbox for other noise constants, k in 1/(N·s) and L_basic in
/// dB: every level, total, floor and the worst case recomputed from the same impacts, which do
/// not depend on k or L_basic (identical to evaluating the gearbox with those constants).
pub fn with_constants(result: &GearboxNoise, k: f64, l_basic: f64) -> GearboxNoise {
    let speeds = (result.speeds.iter())
        .map(|s| {
            let idlers = (s.idlers.iter())
                .map(|i| {
                    let level_db = sound_pressure_level(k, i.max_abs_intensity, l_basic);
                    IdlerNoise {
                        level_db,
                        metrics: i.metrics.with_spl(level_db),
                        ..i.clone()
                    }
                })
                .collect();
            speed_noise(s.speed, s.ratio, idlers, l_basic)
        })
        .collect();
    with_worst(speeds, result.simulations)
}

/// Evaluates the gearbox without progress reporting.
pub fn evaluate(g: &Gearbox) -> Result<GearboxNoise, Error> {
    evaluate_with(g, &mut |_, _| true)
}

/// The worst case for another k from an evaluated gearbox, dB: the impacts do not depend on k.
pub fn worst_db_for_k(result: &GearboxNoise, k: f64, l_basic: f64) -> f64 {
    result
        .speeds
        .iter()
        .map(|s| {
            energetic_sum(
                s.idlers
                    .iter()
                    .map(|i| sound_pressure_level(k, i.max_abs_intensity, l_basic)),
            )
        })
        .fold(f64::NEG_INFINITY, f64::max)
}

/// The k (1/(N·s)) that puts the worst case at `target_db`, by bisection on the monotone
/// `Y_r(k)`; `None` when the target is below `L_basic + 10 lg(n − 1)` (unreachable with k ≥ 0)
/// or no idler impacts.
pub fn calibrate_k(result: &GearboxNoise, l_basic: f64, target_db: f64) -> Option<f64> {
    if worst_db_for_k(result, 0.0, l_basic) > target_db {
        return None;
    }
    let mut hi = 1.0;
    while worst_db_for_k(result, hi, l_basic) < target_db {
        hi *= 2.0;
        if hi > 1e30 {
            return None;
        }
    }
    let mut lo = 0.0;
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if worst_db_for_k(result, mid, l_basic) < target_db {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}
