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

pub mod basins;
pub mod bifurcation;
pub mod campbell;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod fit_tests;
mod frame;
pub mod gearbox;
pub mod multipliers;
pub mod optim;
pub mod options;
pub mod overlay;
pub mod phase;
pub mod regime;
pub mod runup;
pub mod scaled;
pub mod sensitivity;
pub mod spectrum;
mod style;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod testing;
pub mod time_response;
pub mod trace;

pub use bifurcation::{
    axis_display, draw_bifurcation, AxisDisplay, BifurcationData, Colouring, Quantity,
};
pub use campbell::{draw_campbell, CampbellData, CampbellScale};
pub use frame::PlotFrame;
#[cfg(not(target_arch = "wasm32"))]
pub use gearbox::gearbox_totals_svg;
pub use gearbox::{draw_gearbox_totals, BarRegion, GearboxChart, GearboxTotals};
#[cfg(not(target_arch = "wasm32"))]
pub use optim::{convergence_svg, design_totals_svg, kriging_fit_svg, statistics_svg};
pub use optim::{
    draw_convergence, draw_design_totals, draw_kriging_fit, draw_statistics, ConvergenceData,
    DesignTotals, KrigingFit, StatisticsData,
};
pub use options::{ChartOptions, Window};
pub use phase::{draw_phase_map, draw_poincare_map, PhaseCoords};
pub use regime::{draw_regime_map, Metric, RegimeData};
pub use runup::{draw_runup, RunupChart, RunupMetric};
pub use scaled::Scaled;
pub use spectrum::draw_spectrum;
#[cfg(target_arch = "wasm32")]
pub(crate) use style::check_size;
#[cfg(target_arch = "wasm32")]
pub(crate) use style::PixelHash;
pub use time_response::{
    draw_time_response, draw_time_response_with, ImpactMarker, TimeResponse, TimeResponseDrawn,
    View,
};
#[cfg(not(target_arch = "wasm32"))]
pub use time_response::{time_response_svg, SVG_SAMPLES_PER_PERIOD};

#[cfg(not(target_arch = "wasm32"))]
pub use trace::trace_fit_svg;
pub use trace::{draw_trace_fit, TraceFit};

pub use crate::error::ChartError;
