//! Charts, each written once and generic over plotters' [`DrawingBackend`]: drawn natively with
//! the SVG backend (the command line's `plot`, unit tests) and on the page with the canvas backend
//! (through `wasm`).
//!
//! Chart data are plain structs built from a [`Simulation`](crate::Simulation) in SI units; the
//! drawing functions convert to the units a reader expects on the axes (ms, mm).
//!
//! On wasm32 plotters measures text through the DOM, so charts can only be drawn where a document
//! exists (the page, browser tests), not in Node.
//!
//! Every `draw_*` function returns the [`PlotFrame`] of each plotting area it drew (where the axes
//! lie in the picture and which data range, in display units, they span), so the page can map a
//! mouse position back to data; each function's docs say how its data map onto its frames.
//! [`Scaled`] draws a chart laid out in logical pixels onto a backend with more physical pixels
//! (HiDPI canvases); the frames are then in logical pixels.
//!
//! [`DrawingBackend`]: plotters::prelude::DrawingBackend

pub mod bifurcation;
mod frame;
pub mod gearbox;
pub mod optim;
pub mod phase;
pub mod regime;
pub mod scaled;
pub mod spectrum;
mod style;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod testing;
pub mod time_response;

pub use bifurcation::{
    axis_display, draw_bifurcation, AxisDisplay, BifurcationData, Colouring, Quantity,
};
pub use frame::PlotFrame;
#[cfg(not(target_arch = "wasm32"))]
pub use gearbox::gearbox_totals_svg;
pub use gearbox::{draw_gearbox_totals, BarRegion, GearboxChart, GearboxTotals};
#[cfg(not(target_arch = "wasm32"))]
pub use optim::{convergence_svg, design_totals_svg, kriging_fit_svg};
pub use optim::{
    draw_convergence, draw_design_totals, draw_kriging_fit, ConvergenceData, DesignTotals,
    KrigingFit,
};
pub use phase::{draw_phase_map, draw_poincare_map, PhaseCoords};
pub use regime::{draw_regime_map, Metric, RegimeData};
pub use scaled::Scaled;
pub use spectrum::draw_spectrum;
#[cfg(target_arch = "wasm32")]
pub(crate) use style::check_size;
pub use time_response::{draw_time_response, ImpactMarker, TimeResponse};
#[cfg(not(target_arch = "wasm32"))]
pub use time_response::{time_response_svg, SVG_SAMPLES_PER_PERIOD};

use thiserror::Error as ThisError;

/// Why a chart could not be built or drawn.
#[derive(Debug, Clone, PartialEq, ThisError)]
pub enum ChartError {
    /// The number of periods to draw is out of range.
    #[error("periods must be a whole number from 1 to {max} (got {periods})")]
    Periods {
        /// Periods asked for.
        periods: u32,
        /// Largest number allowed.
        max: u32,
    },
    /// The sampling density is out of range.
    #[error("samples per period must be a whole number from {min} to {max} (got {samples})")]
    Samples {
        /// Samples per period asked for.
        samples: u32,
        /// Smallest number allowed.
        min: u32,
        /// Largest number allowed.
        max: u32,
    },
    /// The picture is too small or too large to lay a chart out.
    #[error("{dimension} must be from {min} to {max} px (got {value})")]
    Size {
        /// `width` or `height`.
        dimension: &'static str,
        /// The value asked for, px.
        value: u32,
        /// Smallest value allowed, px.
        min: u32,
        /// Largest value allowed, px.
        max: u32,
    },
    /// The run kept no dense output over the window to draw.
    #[error("the run has no recorded trajectory to draw (simulate with keep_trajectory)")]
    NoTrajectory,
    /// The series handed to a chart do not fit together.
    #[error("chart data: {0}")]
    Data(String),
    /// The drawing backend failed (canvas gone, context unavailable, ...).
    #[error("drawing failed: {0}")]
    Backend(String),
}
