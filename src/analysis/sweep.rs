//! Parameter sweeps: bifurcation diagrams (paper Figs. 4, 5, 8, 9, 12, 13) and two-parameter
//! regime maps.
//!
//! A sweep varies one scalar of a scenario ([`Parameter`]) over `steps` values from `from` to
//! `to`; for every value it discards the transient, records every impact's intensity I and
//! displacement X, and classifies the motion ([`MotionType`]). Each value starts cold (at rest on
//! flank 0, as a scenario does) or continues from the previous value's final state, forward,
//! backward, or both ways to show hysteresis. A regime map runs a grid of two parameters, cold,
//! and marks the analytic rattle threshold `max(−ÿ) = F/m` (for one harmonic `R_d H ω = F/m`).
//! Natively the independent runs are spread over all cores (rayon); in wasm they run in turn and
//! the page spreads them over Web Workers.

use super::motion::MotionType;
use crate::error::{Error, ParamError, SolverError};
use crate::model::{InitialState, Scenario};
use crate::solver::{simulate_with, Options};
use serde::Serialize;

pub use crate::doc::presets::SWEEP_PRESETS;
pub use crate::doc::sweep::{
    AxisFile, BaseScenario, Direction, MapFile, Parameter, RegimeMap, Start, Sweep, SweepFile,
    MAX_CELLS, MAX_STEPS,
};

/// One value of a sweep: the impacts recorded and the motion type.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepPoint {
    /// The parameter value, SI.
    pub value: f64,
    /// Impact intensities I of the recorded impacts, N·s.
    pub intensity: Vec<f64>,
    /// Idler displacements X at the recorded impacts, m.
    pub x: Vec<f64>,
    /// Flank of each recorded impact (0 or 1).
    pub flank: Vec<u8>,
    /// The motion type.
    pub motion: MotionType,
}

/// One direction of a sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch {
    /// `forward` or `backward`.
    pub direction: Direction,
    /// The points, in the order they were computed.
    pub points: Vec<SweepPoint>,
}

/// A finished sweep.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SweepResult {
    /// Scenario path of the swept parameter.
    pub parameter: String,
    /// Its SI unit.
    pub unit: &'static str,
    /// Cold or continuation.
    pub start: Start,
    /// The branches (one, or forward and backward).
    pub branches: Vec<Branch>,
}

fn point(s: &Scenario, value: f64) -> Result<(SweepPoint, Option<InitialState>), Error> {
    // A sweep point needs the impacts, the strobe points and the motion type, never the dense
    // output: the segments are not kept.
    let sim = simulate_with(s, Options::default(), &mut |_, _| true)?;
    let motion = MotionType::of(&sim);
    let end = sim.strobe.last().map(|p| InitialState {
        z: p.z.clamp(0.0, s.pair.backlash),
        z_dot: p.z_dot,
    });
    Ok((
        SweepPoint {
            value,
            intensity: sim.impacts.iter().map(|i| i.intensity).collect(),
            x: sim.impacts.iter().map(|i| i.x).collect(),
            flank: sim.impacts.iter().map(|i| i.flank).collect(),
            motion,
        },
        end,
    ))
}

/// The scenario for `value`, starting from `from` (a previous final state) when continuing.
fn scenario_at(
    sw: &Sweep,
    value: f64,
    from: Option<(InitialState, f64)>,
) -> Result<Scenario, Error> {
    let mut s = sw.parameter.set(&sw.base, value)?;
    if let Some((mut init, old_backlash)) = from {
        let j = s.pair.backlash;
        init.z = (init.z * j / old_backlash).clamp(0.0, j);
        if init.z == 0.0 {
            init.z_dot = init.z_dot.max(0.0);
        }
        if init.z == j {
            init.z_dot = init.z_dot.min(0.0);
        }
        s.run.initial = Some(init);
    }
    Ok(s)
}

/// Runs one branch in `values` order; `progress(done)` after each value (false cancels).
fn branch(
    sw: &Sweep,
    values: &[f64],
    direction: Direction,
    progress: &mut dyn FnMut(usize) -> bool,
) -> Result<Branch, Error> {
    let mut points = Vec::with_capacity(values.len());
    match sw.start {
        Start::Continuation => {
            let mut state: Option<(InitialState, f64)> = None;
            for &v in values {
                let s = scenario_at(sw, v, state)?;
                let (p, end) = point(&s, v)?;
                state = end.map(|e| (e, s.pair.backlash));
                points.push(p);
                if !progress(1) {
                    return Err(SolverError::Interrupted { work: "sweep" }.into());
                }
            }
        }
        Start::Cold => {
            // Every core on the values, no barrier between them; progress after each.
            let res = crate::par::map_progress(
                values,
                |&v| point(&scenario_at(sw, v, None)?, v).map(|(p, _)| p),
                &mut |_| progress(1),
            );
            points = crate::par::interrupted(res, "sweep")?;
        }
    }
    Ok(Branch { direction, points })
}

/// Runs a sweep; `progress(done, total)` counts values (false cancels).
pub fn run_sweep(
    sw: &Sweep,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<SweepResult, Error> {
    let n = sw.values.len();
    let total = if sw.direction == Direction::Both {
        2 * n
    } else {
        n
    };
    let mut done = 0;
    let mut tick = |k: usize| {
        done += k;
        progress(done, total)
    };
    let backward: Vec<f64> = sw.values.iter().rev().copied().collect();
    let mut branches = Vec::new();
    if sw.direction != Direction::Backward {
        branches.push(branch(sw, &sw.values, Direction::Forward, &mut tick)?);
    }
    if sw.direction != Direction::Forward {
        branches.push(branch(sw, &backward, Direction::Backward, &mut tick)?);
    }
    Ok(SweepResult {
        parameter: sw.parameter.path(),
        unit: sw.parameter.unit(),
        start: sw.start,
        branches,
    })
}

/// The rattle-threshold ratio `Γ = max_t(−ÿ) / (F/m)` of a scenario: an idler resting on flank 0
/// never leaves it when Γ ≤ 1 (one harmonic: `Γ = R_d H ω m / F`). Infinite without drag (0
/// without excitation). The maximum is bounded rigorously, to `1e-14 · R_d Σ H_k ω_k`, with the
/// event search's derivative bound (docs/model.md, "Rattle threshold"); NaN only when the drive's
/// amplitudes are not finite numbers.
pub fn threshold_ratio(s: &Scenario) -> f64 {
    let a = s.pair.drag_deceleration();
    let drive = crate::solver::drive::Drive::new(s);
    let max = crate::solver::events::max_deceleration(&drive).max(0.0);
    if a == 0.0 {
        if max > 0.0 {
            f64::INFINITY
        } else {
            0.0
        }
    } else {
        max / a
    }
}

/// One cell of a regime map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Cell {
    /// x value, SI.
    pub x: f64,
    /// y value, SI.
    pub y: f64,
    /// Motion type.
    pub motion: MotionType,
    /// Rattle-threshold ratio Γ (see [`threshold_ratio`]); the threshold is Γ = 1.
    pub threshold_ratio: f64,
}

/// A finished regime map: cells row by row (y outer, x inner).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MapResult {
    /// Scenario paths of the axes (x, y).
    pub parameters: (String, String),
    /// SI units of the axes.
    pub units: (&'static str, &'static str),
    /// x values.
    pub x: Vec<f64>,
    /// y values.
    pub y: Vec<f64>,
    /// Cells, `y.len()` rows of `x.len()`.
    pub cells: Vec<Cell>,
}

/// Runs a regime map (cold starts); `progress(done, total)` counts cells (false cancels).
pub fn run_map(
    m: &RegimeMap,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<MapResult, Error> {
    let (px, py) = m.parameters;
    let (xs, ys) = &m.values;
    let coords: Vec<(f64, f64)> = ys
        .iter()
        .flat_map(|&y| xs.iter().map(move |&x| (x, y)))
        .collect();
    let total = coords.len();
    let cell = |&(x, y): &(f64, f64)| cell_at(m, x, y);
    let res = crate::par::map_progress(&coords, cell, &mut |done| progress(done, total));
    let cells = crate::par::interrupted(res, "regime map")?;
    Ok(MapResult {
        parameters: (px.path(), py.path()),
        units: (px.unit(), py.unit()),
        x: xs.clone(),
        y: ys.clone(),
        cells,
    })
}

/// The cell of `m` at axis values `(x, y)`, started cold.
fn cell_at(m: &RegimeMap, x: f64, y: f64) -> Result<Cell, Error> {
    let (px, py) = m.parameters;
    let s = py.set(&px.set(&m.base, x)?, y)?;
    let (p, _) = point(&s, x)?;
    Ok(Cell {
        x,
        y,
        motion: p.motion,
        threshold_ratio: threshold_ratio(&s),
    })
}

/// The error for value `index` of a list of `len` values: a whole number from 0 to len − 1.
pub(crate) fn index_error(index: usize, len: usize) -> Error {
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

/// Value `index` of `sw.values` (forward order), started cold: one point of a cold sweep, as a
/// page worker computes its share of the indices. Equals the point [`run_sweep`] gives.
pub fn sweep_point(sw: &Sweep, index: usize) -> Result<SweepPoint, Error> {
    let v = *sw
        .values
        .get(index)
        .ok_or_else(|| index_error(index, sw.values.len()))?;
    Ok(point(&scenario_at(sw, v, None)?, v)?.0)
}

/// One step of a continuation sweep: the point at `value`, started from `from` (the previous
/// step's final state and the backlash it had, m; `None` starts cold). Returns the point and
/// the state to continue from. Chaining it over a branch's values gives [`run_sweep`]'s branch.
pub fn continuation_point(
    sw: &Sweep,
    value: f64,
    from: Option<(InitialState, f64)>,
) -> Result<(SweepPoint, Option<(InitialState, f64)>), Error> {
    let s = scenario_at(sw, value, from)?;
    let (p, end) = point(&s, value)?;
    Ok((p, end.map(|e| (e, s.pair.backlash))))
}

/// Cell `index` of a regime map (row-major, y outer), started cold; equals [`run_map`]'s cell.
pub fn map_cell(m: &RegimeMap, index: usize) -> Result<Cell, Error> {
    let (xs, ys) = &m.values;
    let n = xs.len() * ys.len();
    if index >= n {
        return Err(index_error(index, n));
    }
    cell_at(m, xs[index % xs.len()], ys[index / xs.len()])
}

#[cfg(test)]
mod tests {
    use super::threshold_ratio;
    use crate::scenario::Scenario;

    #[test]
    fn the_threshold_ratio_is_exact_for_high_orders_and_two_harmonics() {
        // One harmonic: Γ = R_d H ω m / F. Order 4096 at phase π/2 puts every point of a
        // 4096-point grid on a zero of ÿ (a grid gave Γ ≈ 1e-10).
        let one = r#"{"pair":{"driver_radius":0.01415,"mass":0.3508,"backlash":0.0003,
            "restitution":0.65,"drag_force":0.7},"excitation":{"period":0.08,"harmonics":
            [{"order":4096,"amplitude":0.0044,"phase":1.5707963267948966}]}}"#;
        let gamma = threshold_ratio(&Scenario::from_json(one).unwrap());
        let exact = 0.01415 * 0.0044 * 4096.0 * std::f64::consts::TAU / 0.08 * 0.3508 / 0.7;
        assert!((gamma / exact - 1.0).abs() < 1e-12, "{gamma} vs {exact}");
        // ÿ = A cos θ + B cos 2θ with A = B: −ÿ = −2Bc² − Ac + B (c = cos θ) is largest at
        // c = −1/4, B + A²/(8B) = 9A/8.
        let two = r#"{"pair":{"driver_radius":0.01415,"mass":0.3508,"backlash":0.0003,
            "restitution":0.65,"drag_force":0.7},"excitation":{"period":0.08,"harmonics":
            [{"order":1,"amplitude":4.0},{"order":2,"amplitude":2.0}]}}"#;
        let gamma = threshold_ratio(&Scenario::from_json(two).unwrap());
        let a = 0.01415 * 4.0 * std::f64::consts::TAU / 0.08;
        let exact = 9.0 * a / 8.0 * 0.3508 / 0.7;
        assert!((gamma / exact - 1.0).abs() < 1e-12, "{gamma} vs {exact}");
    }

    use super::*;
    use crate::doc::parse_file;
    use crate::doc::scenario::RunFile;

    fn short(text: &str) -> SweepFile {
        let mut f: SweepFile = parse_file(text).expect("preset parses");
        f.steps = 4.0;
        f.run = Some(RunFile {
            transient_periods: Some(20.0),
            record_periods: Some(10.0),
            ..RunFile::default()
        });
        f
    }

    #[test]
    fn single_points_and_continuation_steps_equal_the_whole_sweep() {
        let mut f = short(SWEEP_PRESETS[0].1);
        let sw = f.validate().expect("valid");
        let whole = run_sweep(&sw, &mut |_, _| true).expect("runs");
        for (i, p) in whole.branches[0].points.iter().enumerate() {
            assert_eq!(&sweep_point(&sw, i).expect("point"), p);
        }
        assert!(sweep_point(&sw, 4).is_err());
        f.start = Start::Continuation;
        let sw = f.validate().expect("valid");
        let whole = run_sweep(&sw, &mut |_, _| true).expect("runs");
        let mut state = None;
        for (v, p) in sw.values.iter().zip(&whole.branches[0].points) {
            let (q, next) = continuation_point(&sw, *v, state).expect("step");
            assert_eq!(&q, p);
            state = next;
        }
    }

    #[test]
    fn single_cells_equal_the_whole_map() {
        let f = MapFile {
            notes: None,
            scenario: BaseScenario::Preset("table1".into()),
            x: AxisFile {
                parameter: "backlash".into(),
                from: 1e-4,
                to: 3e-4,
                steps: 3.0,
            },
            y: AxisFile {
                parameter: "drag_force".into(),
                from: 0.2,
                to: 0.7,
                steps: 2.0,
            },
            run: Some(RunFile {
                transient_periods: Some(10.0),
                record_periods: Some(5.0),
                ..RunFile::default()
            }),
        };
        let m = f.validate().expect("valid");
        let whole = run_map(&m, &mut |_, _| true).expect("runs");
        for (i, c) in whole.cells.iter().enumerate() {
            assert_eq!(&map_cell(&m, i).expect("cell"), c);
        }
        let e = map_cell(&m, 6).expect_err("out of range");
        assert!(e.to_string().starts_with("index"), "{e}");
    }
}
