//! Basins of attraction (docs/model.md section 3, "Basins of attraction"): a grid of initial
//! states (z₀, ż₀) at t = 0, each run for the document's transient and classified by the
//! attractor it reaches.
//!
//! A cell's **outcome** ([`CellOutcome`]) is its strobe cycle: the period n of its stroboscopic
//! sequence over the recorded periods (the period detector of `crate::solver::period`, n up to
//! the document's `max_period`) and the n strobe points of one cycle, with the cycle's impacts;
//! or "not periodic". Two cells reach the **same attractor** when their cycles have the same
//! period and match as sets, in some rotation, within the detector's tolerances
//! (`|Δz| ≤ 1e-6 j`, `|Δż| ≤ 1e-6 v_s`, contact flags equal; `v_s` is `R_d Σ H_k` or the largest
//! |ż| of the two cycles if larger). A sticking orbit's strobes are exact, so its cells match
//! bit for bit.
//!
//! **Order and split invariance.** The periodic cells are sorted by (period, the cycle's
//! smallest-z point: z then ż, cell index), and taken in that order: each joins the first
//! attractor whose representative (its first cell in that order) it matches, or founds a new
//! one. Attractor indices are that order of foundation: by period, then by smallest z. Cells
//! that are not periodic get the index after the last attractor (`not_periodic_index`). Every
//! step depends only on the set of cell outcomes, never on how the rows were computed: [`rows`]
//! computes any range of rows (a page worker's share), [`merge`] assembles the chunks in any
//! order, and [`run`] is `merge` of one chunk of every row, so any split gives the same result.
//!
//! Natively the cells of a range are spread over all cores (rayon); in wasm they run in turn and
//! the page spreads row ranges over Web Workers. Units: z in m, ż in m/s, intensities in N·s.

use crate::error::{Allowed, Error, ParamError};
use crate::solver::period::PERIOD_TOL;
use crate::solver::{simulate_with, Options};
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

pub use crate::doc::basins::{Basins, BasinsFile, GridAxisFile};
pub use crate::doc::presets::BASINS_PRESETS;

/// What one cell reaches: its strobe cycle, or not periodic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CellOutcome {
    /// Period n of the strobe cycle (excitation periods); `None` when the sequence is not
    /// periodic with n up to the document's `max_period`.
    pub period: Option<u32>,
    /// Gap z at the cycle's n strobes, m, from the first recorded strobe (empty when not
    /// periodic).
    pub z: Vec<f64>,
    /// Gap rate ż at the same strobes, m/s (post-impact at an impact on a strobe).
    pub z_dot: Vec<f64>,
    /// Whether the idler rests on a flank at each of those strobes.
    pub contact: Vec<bool>,
    /// Reported impacts per excitation period: over the cycle's n periods, or over the recorded
    /// periods when not periodic.
    pub impacts_per_period: f64,
    /// Whether the idler sticks in the recorded periods (a periodic one is then superstable).
    pub sticks: bool,
    /// Intensities of the impacts of the cycle's n periods, N·s, in time order (empty when not
    /// periodic).
    pub intensities: Vec<f64>,
}

/// The outcomes of a range of rows, as [`rows`] computes them and [`merge`] assembles them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BasinsChunk {
    /// First row (ż₀ index), inclusive.
    pub from_row: u32,
    /// Last row, exclusive.
    pub to_row: u32,
    /// The cells of those rows, row-major (`(to_row − from_row) × z.len()` outcomes).
    pub cells: Vec<CellOutcome>,
}

/// What an attractor does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AttractorKind {
    /// No impact over its cycle (resting on a flank, or flying clear of both).
    NoImpact,
    /// Impacts and sticks on a flank every cycle: superstable.
    Sticking,
    /// Impacts without sticking.
    Impacting,
}

/// One attractor: a strobe cycle that cells reach.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Attractor {
    /// Its index in [`BasinsResult::cells`].
    pub index: u32,
    /// Period n, excitation periods.
    pub period: u32,
    /// Reported impacts per excitation period.
    pub impacts_per_period: f64,
    /// Whether it sticks (superstable).
    pub sticks: bool,
    /// Gap z at the cycle's n strobes, m (the representative cell's cycle, from its first
    /// recorded strobe).
    pub z: Vec<f64>,
    /// Gap rate ż at those strobes, m/s.
    pub z_dot: Vec<f64>,
    /// Contact at those strobes.
    pub contact: Vec<bool>,
    /// Intensities of the impacts of one cycle (n periods), N·s.
    pub intensities: Vec<f64>,
    /// Number of cells that reach it.
    pub cells: u32,
    /// The representative cell (the first in the order of the module docs), row-major index.
    pub first_cell: u32,
    /// What it does.
    pub kind: AttractorKind,
}

/// A finished basins grid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BasinsResult {
    /// z₀ values, m: the columns.
    pub z: Vec<f64>,
    /// ż₀ values, m/s: the rows.
    pub z_dot: Vec<f64>,
    /// The attractor index of every cell, row-major with one row per ż₀ value: cell
    /// `i · z.len() + k` started at `(z[k], z_dot[i])`.
    pub cells: Vec<u32>,
    /// The attractors, by index.
    pub attractors: Vec<Attractor>,
    /// The index of the cells that are not periodic within `max_period` (`attractors.len()`).
    pub not_periodic_index: u32,
    /// Number of such cells.
    pub not_periodic_cells: u32,
    /// Periods run before the classification.
    pub transient: u32,
    /// Periods recorded for it.
    pub record: u32,
    /// Largest period the detector looked for.
    pub max_period: u32,
}

/// The error for a row range that is not one of `b`.
fn row_error(field: &str, value: u32, lo: u32, hi: u32) -> Error {
    ParamError::OutOfRange {
        field: field.into(),
        value: f64::from(value),
        allowed: Allowed::whole(f64::from(lo), f64::from(hi)),
    }
    .into()
}

/// The outcome of cell `index` (row-major, one row per ż₀ value) of `b`: its scenario run from
/// the cell's state ([`Basins::start`]) for the transient and recorded periods, then
/// classified. Errors: `index` not a cell, or the run's own (event budget).
pub fn cell(b: &Basins, index: usize) -> Result<CellOutcome, Error> {
    let s = b
        .scenario(index)
        .ok_or_else(|| row_error("index", index as u32, 0, b.cells().saturating_sub(1) as u32))?;
    let sim = simulate_with(&s, Options::default(), &mut |_, _| true)?;
    let sticks = sim.lyapunov.superstable;
    let Some(n) = sim.summary.period.filter(|&n| n <= b.max_period()) else {
        return Ok(CellOutcome {
            period: None,
            z: Vec::new(),
            z_dot: Vec::new(),
            contact: Vec::new(),
            impacts_per_period: sim.summary.impacts_per_period,
            sticks,
            intensities: Vec::new(),
        });
    };
    let cycle = &sim.strobe[..n as usize];
    let end = u64::from(b.transient()) + u64::from(n);
    let intensities: Vec<f64> = sim
        .impacts
        .iter()
        .filter(|i| i.period < end)
        .map(|i| i.intensity)
        .collect();
    Ok(CellOutcome {
        period: Some(n),
        z: cycle.iter().map(|p| p.z).collect(),
        z_dot: cycle.iter().map(|p| p.z_dot).collect(),
        contact: cycle.iter().map(|p| p.contact).collect(),
        impacts_per_period: intensities.len() as f64 / f64::from(n),
        sticks,
        intensities,
    })
}

/// The outcomes of rows `from_row .. to_row` (ż₀ indices, `to_row` exclusive) of `b`.
/// `progress(done, total)` counts the range's cells (false cancels:
/// [`crate::error::SolverError::Interrupted`] with work `basins`).
pub fn rows(
    b: &Basins,
    from_row: u32,
    to_row: u32,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<BasinsChunk, Error> {
    let n_rows = b.rows() as u32;
    if from_row >= n_rows {
        return Err(row_error("from_row", from_row, 0, n_rows.saturating_sub(1)));
    }
    if to_row <= from_row || to_row > n_rows {
        return Err(row_error("to_row", to_row, from_row + 1, n_rows));
    }
    let nz = b.z().len();
    let indices: Vec<usize> = (from_row as usize * nz..to_row as usize * nz).collect();
    let total = indices.len();
    let res =
        crate::par::map_progress(&indices, |&i| cell(b, i), &mut |done| progress(done, total));
    let cells = crate::par::interrupted(res, "basins")?;
    Ok(BasinsChunk {
        from_row,
        to_row,
        cells,
    })
}

/// Runs the whole grid: [`rows`] over every row, then [`merge`]. `progress(done, total)`
/// counts cells (false cancels).
pub fn run(
    b: &Basins,
    progress: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<BasinsResult, Error> {
    let chunk = rows(b, 0, b.rows() as u32, progress)?;
    merge(b, &[chunk])
}

/// The cells of `chunks` in row-major order; the chunks must cover every row of `b` exactly
/// once (in any order), each with its rows' cells.
fn assemble<'a>(b: &Basins, chunks: &'a [BasinsChunk]) -> Result<Vec<&'a CellOutcome>, Error> {
    let mut sorted: Vec<&BasinsChunk> = chunks.iter().collect();
    sorted.sort_by_key(|c| c.from_row);
    let nz = b.z().len();
    let n_rows = b.rows() as u32;
    let mut next = 0u32;
    let mut cells = Vec::with_capacity(b.cells());
    for c in sorted {
        let rows = c.to_row.saturating_sub(c.from_row) as usize;
        if c.from_row != next || c.to_row <= c.from_row || c.cells.len() != rows * nz {
            return Err(chunks_error(c.from_row, n_rows, nz));
        }
        next = c.to_row;
        cells.extend(c.cells.iter());
    }
    if next != n_rows {
        return Err(chunks_error(next, n_rows, nz));
    }
    Ok(cells)
}

fn chunks_error(row: u32, n_rows: u32, nz: usize) -> Error {
    ParamError::OutOfRange {
        field: "chunks".into(),
        value: f64::from(row),
        allowed: Allowed::words(format!(
            "row ranges that cover rows 0 to {n_rows} (exclusive) once each, in any order, with \
             {nz} cells per row (the range at or after row {row} is missing, overlaps or has the \
             wrong number of cells)"
        )),
    }
    .into()
}

/// Whether two cycles of the same period match in some rotation, within the detector's
/// tolerances: `tz` on z (m), `1e-6 · max(v_s, largest |ż|)` on ż, contact flags equal.
fn same_cycle(a: &CellOutcome, b: &CellOutcome, tz: f64, v_s: f64) -> bool {
    let n = a.z.len();
    if a.period != b.period || n != b.z.len() {
        return false;
    }
    let largest = a
        .z_dot
        .iter()
        .chain(&b.z_dot)
        .fold(v_s, |m, v| m.max(v.abs()));
    let tv = PERIOD_TOL * largest.max(f64::MIN_POSITIVE);
    (0..n).any(|k| {
        (0..n).all(|i| {
            let l = (i + k) % n;
            (a.z[i] - b.z[l]).abs() <= tz
                && (a.z_dot[i] - b.z_dot[l]).abs() <= tv
                && a.contact[i] == b.contact[l]
        })
    })
}

/// The cycle's smallest point (z, then ż).
fn lowest(c: &CellOutcome) -> (f64, f64) {
    c.z.iter()
        .zip(&c.z_dot)
        .map(|(&z, &v)| (z, v))
        .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)))
        .unwrap_or((0.0, 0.0))
}

/// The order of the module docs: period, the smallest point's z then ż, then the cell index.
fn order(cells: &[&CellOutcome], a: usize, b: usize) -> Ordering {
    let (pa, pb) = (lowest(cells[a]), lowest(cells[b]));
    cells[a]
        .period
        .cmp(&cells[b].period)
        .then(pa.0.total_cmp(&pb.0))
        .then(pa.1.total_cmp(&pb.1))
        .then(a.cmp(&b))
}

fn kind(c: &CellOutcome) -> AttractorKind {
    if c.intensities.is_empty() {
        AttractorKind::NoImpact
    } else if c.sticks {
        AttractorKind::Sticking
    } else {
        AttractorKind::Impacting
    }
}

/// Assembles the chunks of every row of `b` (in any order) into the result: the attractors
/// and every cell's index, as the module docs order them. Exact: any split of the rows gives
/// the result [`run`] gives. Errors: the chunks do not cover every row once (`chunks`).
pub fn merge(b: &Basins, chunks: &[BasinsChunk]) -> Result<BasinsResult, Error> {
    let cells = assemble(b, chunks)?;
    let tz = PERIOD_TOL * b.base().pair().backlash();
    let v_s = b.velocity_scale();
    let mut periodic: Vec<usize> = (0..cells.len())
        .filter(|&i| cells[i].period.is_some())
        .collect();
    periodic.sort_by(|&a, &b| order(&cells, a, b));
    let mut reps: Vec<usize> = Vec::new();
    let mut index = vec![u32::MAX; cells.len()];
    let mut count: Vec<u32> = Vec::new();
    for &c in &periodic {
        let found = reps
            .iter()
            .position(|&r| same_cycle(cells[r], cells[c], tz, v_s));
        let a = found.unwrap_or_else(|| {
            reps.push(c);
            count.push(0);
            reps.len() - 1
        });
        index[c] = a as u32;
        count[a] += 1;
    }
    let not_periodic_index = reps.len() as u32;
    for i in index.iter_mut().filter(|i| **i == u32::MAX) {
        *i = not_periodic_index;
    }
    let attractors = reps
        .iter()
        .zip(&count)
        .enumerate()
        .map(|(a, (&r, &n))| {
            let c = cells[r];
            Attractor {
                index: a as u32,
                period: c.period.unwrap_or(0),
                impacts_per_period: c.impacts_per_period,
                sticks: c.sticks,
                z: c.z.clone(),
                z_dot: c.z_dot.clone(),
                contact: c.contact.clone(),
                intensities: c.intensities.clone(),
                cells: n,
                first_cell: r as u32,
                kind: kind(c),
            }
        })
        .collect();
    Ok(BasinsResult {
        z: b.z().to_vec(),
        z_dot: b.z_dot().to_vec(),
        not_periodic_cells: (cells.len() - periodic.len()) as u32,
        cells: index,
        attractors,
        not_periodic_index,
        transient: b.transient(),
        record: b.record(),
        max_period: b.max_period(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn outcome(z: &[f64], z_dot: &[f64]) -> CellOutcome {
        CellOutcome {
            period: Some(z.len() as u32),
            z: z.to_vec(),
            z_dot: z_dot.to_vec(),
            contact: vec![false; z.len()],
            impacts_per_period: 1.0,
            sticks: false,
            intensities: vec![1.0; z.len()],
        }
    }

    #[test]
    fn the_documents_period_bound_is_the_detectors() {
        assert_eq!(
            crate::doc::basins::MAX_PERIOD as usize,
            crate::solver::period::MAX_PERIOD
        );
    }

    #[test]
    fn cycles_match_in_any_rotation_within_the_tolerances_only() {
        let a = outcome(&[1.0, 2.0, 3.0], &[0.1, 0.2, 0.3]);
        let rotated = outcome(&[3.0, 1.0 + 0.9e-6, 2.0], &[0.3, 0.1, 0.2]);
        assert!(same_cycle(&a, &rotated, 1e-6, 0.0));
        let off = outcome(&[3.0, 1.0 + 1.1e-6, 2.0], &[0.3, 0.1, 0.2]);
        assert!(!same_cycle(&a, &off, 1e-6, 0.0));
        // ż's tolerance is 1e-6 of the larger of v_s and the largest |ż| (0.3 here).
        let slow = outcome(&[3.0, 1.0, 2.0], &[0.3, 0.1 + 0.29e-6, 0.2]);
        assert!(same_cycle(&a, &slow, 1e-6, 0.0));
        // The same points in another cyclic order are another cycle.
        let reordered = outcome(&[1.0, 3.0, 2.0], &[0.1, 0.3, 0.2]);
        assert!(!same_cycle(&a, &reordered, 1e-6, 0.0));
        // Contact flags must agree.
        let mut touching = a.clone();
        touching.contact[1] = true;
        assert!(!same_cycle(&a, &touching, 1e-6, 0.0));
    }
}
