//! Charts, written once and generic over plotters' `DrawingBackend` (placeholder until the chart
//! module lands).

use crate::error::Error;
use crate::scenario::Scenario;

/// The time response of a scenario as SVG text (placeholder).
pub fn time_response_svg(_s: &Scenario, _periods: u32, _w: u32, _h: u32) -> Result<String, Error> {
    Ok(String::new())
}
