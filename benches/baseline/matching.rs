//! Pairs the impacts of a run with those of a reference run one by one and summarises the time
//! differences.
//!
//! Both lists are in time order. A reference impact is matched to the other list's next impact
//! when both hit the same flank and their times differ by less than half the distance from the
//! reference impact to its nearest neighbour in the reference list (so a pairing is never
//! ambiguous); anything else is counted as unmatched, never silently dropped.

use rattlelab::solver::Impact;

/// Summary of the time differences between matched impacts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeErrors {
    /// Impacts in the reference list.
    pub reference: usize,
    /// Impacts in the compared list.
    pub compared: usize,
    /// Pairs found.
    pub matched: usize,
    /// Largest |Δt| over the pairs, s (NaN without pairs).
    pub max_abs: f64,
    /// Median |Δt| over the pairs, s (NaN without pairs).
    pub median_abs: f64,
}

impl TimeErrors {
    /// Whether every impact of either list found its partner.
    pub fn all_matched(&self) -> bool {
        self.matched == self.reference && self.matched == self.compared
    }
}

/// Matches `other` against `reference` (see the module docs).
pub fn compare(reference: &[Impact], other: &[Impact]) -> TimeErrors {
    let tol = |i: usize| {
        let t = reference[i].t;
        let before = i
            .checked_sub(1)
            .map_or(f64::INFINITY, |p| t - reference[p].t);
        let after = reference.get(i + 1).map_or(f64::INFINITY, |n| n.t - t);
        0.5 * before.min(after)
    };
    let mut diffs = Vec::with_capacity(reference.len());
    let (mut i, mut k) = (0, 0);
    while i < reference.len() && k < other.len() {
        let d = other[k].t - reference[i].t;
        if reference[i].flank == other[k].flank && d.abs() < tol(i) {
            diffs.push(d.abs());
            i += 1;
            k += 1;
        } else if other[k].t < reference[i].t {
            k += 1;
        } else {
            i += 1;
        }
    }
    diffs.sort_by(f64::total_cmp);
    let median_abs = match diffs.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => diffs[n / 2],
        n => 0.5 * (diffs[n / 2 - 1] + diffs[n / 2]),
    };
    TimeErrors {
        reference: reference.len(),
        compared: other.len(),
        matched: diffs.len(),
        max_abs: diffs.last().copied().unwrap_or(f64::NAN),
        median_abs,
    }
}
