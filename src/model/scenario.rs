//! The validated single-pair scenario: one idler-gear pair, the driver's excitation and the run
//! settings, all SI. This is what the solver takes; the document it is read from (defaults,
//! both forms of mass and drag, the error paths) is [`crate::doc::scenario`].

use super::{Excitation, GearPair};
use serde::{Deserialize, Serialize};

/// Default chatter speed as a fraction of the driver's pitch-line speed scale `R_d Σ H_k`.
pub const DEFAULT_CHATTER_FRACTION: f64 = 1e-3;

/// `run.initial`: the relative state at t = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct InitialState {
    /// Relative position z = x − y in [0, backlash], m.
    pub z: f64,
    /// Relative velocity ż, m/s.
    pub z_dot: f64,
}

/// Validated run settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunSettings {
    /// Periods discarded before recording.
    pub transient_periods: u32,
    /// Periods recorded (≥ 1).
    pub record_periods: u32,
    /// Chatter speed v_c, m/s: a rebound slower than this that the drive keeps pressing onto
    /// the flank is summarised as a chatter tail followed by sticking.
    pub chatter_speed: f64,
    /// Whether the document set `chatter_speed`. When it did not, `chatter_speed` is the default
    /// `DEFAULT_CHATTER_FRACTION · R_d · Σ H_k` of this pair and excitation: a default that is
    /// recomputed wherever a new pair is derived (each value of a sweep, each cell of a map, each
    /// idler of a gearbox, each design of an optimisation), and that `Scenario::to_file` (the
    /// document layer's normalised form) writes as absent. (A gearbox's shared run settings hold
    /// NaN as the value then: each idler has its own.)
    pub chatter_speed_given: bool,
    /// Initial relative state; `None` means resting on flank 0.
    pub initial: Option<InitialState>,
    /// Event budget: impacts, stick starts and releases over the whole run.
    pub max_events: u64,
}

/// A validated scenario: what the solver takes.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// The idler-gear pair.
    pub(crate) pair: GearPair,
    /// The driver's excitation.
    pub(crate) excitation: Excitation,
    /// Run settings.
    pub(crate) run: RunSettings,
}

impl Scenario {
    /// The idler-gear pair.
    pub fn pair(&self) -> &GearPair {
        &self.pair
    }

    /// The driver's excitation.
    pub fn excitation(&self) -> &Excitation {
        &self.excitation
    }

    /// Run settings.
    pub fn run(&self) -> &RunSettings {
        &self.run
    }
}
