//! A measured speed trace as written (docs/formats.md, "Trace CSV") and the settings of its
//! harmonic analysis (`rattlelab excitation`, JS `harmonicsFromTrace`).
//!
//! The CSV has a header line naming its columns; `t_s` (time, s) is required with exactly one of
//! `omega_rad_per_s` (input-shaft angular velocity, rad/s) or `angle_rad` (its angle, rad).
//! Other columns are ignored (a bench file carries other channels): they are neither read nor
//! checked. Fields are separated by commas, spaces around a field are trimmed, and a header name
//! may be written in double quotes. Blank lines and lines starting with `#` are skipped (before
//! and after the header). Times must increase strictly; the spacing may be uneven.
//!
//! Every error is a [`ParamError`] whose field names the line (1-based, as an editor counts) and
//! the column: `line 12, column omega_rad_per_s`.

use crate::error::{positive, whole, Allowed, ParamError};
use crate::model::excitation::{MAX_ORDER, MAX_PERIOD, MIN_PERIOD};
use serde::Serialize;

/// Most samples a trace may have (a 10 kHz recording of 200 s): the analysis's work and memory
/// are a few times this.
pub const MAX_TRACE_SAMPLES: usize = 2_000_000;
/// Fewest samples of a trace: the not-a-knot cubic spline the analysis resamples with needs 4.
pub const MIN_TRACE_SAMPLES: usize = 4;
/// Fewest samples per period, on average over the periods analysed: below it even order 1 is
/// not resolved by the samples (order k needs more than 2k a period).
pub const MIN_SAMPLES_PER_PERIOD: f64 = 4.0;
/// Default relative threshold: a harmonic is kept when its amplitude is at least this fraction
/// of the largest one's.
pub const DEFAULT_THRESHOLD: f64 = 0.01;
/// Default largest harmonic order analysed.
pub const DEFAULT_MAX_ORDER: u32 = 32;
/// Default number of strokes of the engine when the period comes from rpm.
pub const DEFAULT_STROKES: u32 = 4;
/// Smallest and largest engine speed accepted, rpm (the period must stay within the
/// excitation's [`MIN_PERIOD`] and [`MAX_PERIOD`]).
pub const RPM_RANGE: (f64, f64) = (1e-3, 1e7);

/// Which quantity the trace's value column holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TraceColumn {
    /// `omega_rad_per_s`: angular velocity, rad/s.
    Omega,
    /// `angle_rad`: angle, rad (differentiated by the analysis).
    Angle,
}

impl TraceColumn {
    /// The column's name in the header.
    pub fn name(self) -> &'static str {
        match self {
            TraceColumn::Omega => "omega_rad_per_s",
            TraceColumn::Angle => "angle_rad",
        }
    }
}

/// A parsed trace: strictly increasing times and one value per time.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// Sample times, s, strictly increasing.
    pub t: Vec<f64>,
    /// The values: rad/s ([`TraceColumn::Omega`]) or rad ([`TraceColumn::Angle`]).
    pub values: Vec<f64>,
    /// Which quantity `values` holds.
    pub column: TraceColumn,
    /// The 1-based line of the file each sample came from (for messages).
    pub lines: Vec<usize>,
}

impl Trace {
    /// The field of a message about sample `i`'s column `column` (`line 12, column t_s`).
    pub fn field(&self, i: usize, column: &str) -> String {
        field(self.lines[i], column)
    }
}

/// `line L, column C`.
fn field(line: usize, column: &str) -> String {
    format!("line {line}, column {column}")
}

fn unquote(s: &str) -> &str {
    let s = s.trim();
    s.strip_prefix('"')
        .and_then(|r| r.strip_suffix('"'))
        .unwrap_or(s)
}

/// The lines that carry content, with their 1-based numbers.
fn content_lines(text: &str) -> impl Iterator<Item = (usize, &str)> {
    text.lines().enumerate().filter_map(|(i, l)| {
        let l = l.trim();
        (!l.is_empty() && !l.starts_with('#')).then_some((i + 1, l))
    })
}

/// The header: the positions of `t_s` and of the value column.
fn header(line: usize, text: &str) -> Result<(usize, usize, TraceColumn), ParamError> {
    let names: Vec<&str> = text.split(',').map(unquote).collect();
    for (i, n) in names.iter().enumerate() {
        if !n.is_empty() && names[..i].contains(n) {
            return Err(ParamError::Parse {
                path: field(line, n),
                message: "the header names this column twice".into(),
            });
        }
    }
    let find = |c: &str| names.iter().position(|n| *n == c);
    let missing = |c: &str, reason: &str| ParamError::Missing {
        field: field(line, c),
        reason: reason.into(),
    };
    let t = find("t_s").ok_or_else(|| {
        missing(
            "t_s",
            " (the header names the columns: t_s and omega_rad_per_s or angle_rad)",
        )
    })?;
    match (find("omega_rad_per_s"), find("angle_rad")) {
        (Some(_), Some(_)) => Err(ParamError::Parse {
            path: field(line, "angle_rad"),
            message: "give either column omega_rad_per_s or column angle_rad, not both".into(),
        }),
        (Some(v), None) => Ok((t, v, TraceColumn::Omega)),
        (None, Some(v)) => Ok((t, v, TraceColumn::Angle)),
        (None, None) => Err(missing(
            "omega_rad_per_s",
            " (or column angle_rad) beside column t_s",
        )),
    }
}

/// One number of a data row.
fn number(line: usize, fields: &[&str], at: usize, column: &str) -> Result<f64, ParamError> {
    let f = field(line, column);
    let raw = fields.get(at).map(|s| unquote(s)).unwrap_or("");
    if raw.is_empty() {
        return Err(ParamError::Parse {
            path: f,
            message: "no value (the row has no field there)".into(),
        });
    }
    let x: f64 = raw.parse().map_err(|_| ParamError::Parse {
        path: f.clone(),
        message: format!(
            "`{}` is not a number",
            raw.chars().take(40).collect::<String>()
        ),
    })?;
    crate::error::finite(&f, x)
}

/// Parses a trace CSV (see the module docs). Errors name the line and the column.
pub fn parse_trace(text: &str) -> Result<Trace, ParamError> {
    let mut lines = content_lines(text);
    let (hline, htext) = lines.next().ok_or_else(|| ParamError::Missing {
        field: field(1, "t_s"),
        reason: " (the file is empty: it needs a header line naming t_s and omega_rad_per_s \
                 or angle_rad, then one row per sample)"
            .into(),
    })?;
    let (ti, vi, column) = header(hline, htext)?;
    let mut trace = Trace {
        t: Vec::new(),
        values: Vec::new(),
        column,
        lines: Vec::new(),
    };
    for (line, row) in lines {
        if trace.t.len() == MAX_TRACE_SAMPLES {
            return Err(ParamError::OutOfRange {
                field: field(line, "t_s"),
                value: (MAX_TRACE_SAMPLES + 1) as f64,
                allowed: Allowed::words(format!("at most {MAX_TRACE_SAMPLES} samples"))
                    .with_upper(MAX_TRACE_SAMPLES as f64, true, "")
                    .whole_number(),
            });
        }
        let fields: Vec<&str> = row.split(',').collect();
        let t = number(line, &fields, ti, "t_s")?;
        let v = number(line, &fields, vi, column.name())?;
        if let Some(&prev) = trace.t.last() {
            if t <= prev {
                return Err(ParamError::OutOfRange {
                    field: field(line, "t_s"),
                    value: t,
                    allowed: Allowed::words(format!(
                        "greater than the time of the row before ({prev} s): times must increase"
                    ))
                    .with_lower(prev, false, "s"),
                });
            }
        }
        trace.t.push(t);
        trace.values.push(v);
        trace.lines.push(line);
    }
    if trace.t.len() < MIN_TRACE_SAMPLES {
        let last = trace.lines.last().copied().unwrap_or(hline);
        return Err(ParamError::OutOfRange {
            field: field(last, "t_s"),
            value: trace.t.len() as f64,
            allowed: Allowed::words(format!(
                "at least {MIN_TRACE_SAMPLES} samples (rows after the header)"
            ))
            .with_lower(MIN_TRACE_SAMPLES as f64, true, "")
            .whole_number(),
        });
    }
    Ok(trace)
}

/// Where the base period comes from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PeriodSource {
    /// Given, s.
    Period(f64),
    /// From an engine speed (rpm) and its strokes (2 or 4): one engine cycle,
    /// `T = 60 · (strokes / 2) / rpm` s (`120 / rpm` for a four-stroke engine).
    Rpm {
        /// Engine speed, rpm.
        rpm: f64,
        /// Strokes per cycle, 2 or 4.
        strokes: u32,
    },
}

/// The settings of the harmonic analysis of a trace, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceOptions {
    /// Base period T, s.
    pub period: f64,
    /// Where T came from.
    pub source: PeriodSource,
    /// Relative threshold in [0, 1]: keep harmonics with `H_k ≥ threshold · max H`.
    pub threshold: f64,
    /// Absolute threshold, rad/s (≥ 0): keep harmonics with `H_k ≥ min_amplitude` too.
    pub min_amplitude: f64,
    /// Largest order analysed, 1 to [`MAX_ORDER`].
    pub max_order: u32,
}

/// The settings as given (CLI flags, the JS `options` object); `prefix` is prepended to field
/// names in messages (`--`, or `options.`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TraceSettings {
    /// `period`, s.
    pub period: Option<f64>,
    /// `rpm`.
    pub rpm: Option<f64>,
    /// `strokes` (with `rpm`; default 4).
    pub strokes: Option<f64>,
    /// `threshold` (relative; default [`DEFAULT_THRESHOLD`]).
    pub threshold: Option<f64>,
    /// `min_amplitude`, rad/s (default 0).
    pub min_amplitude: Option<f64>,
    /// `max_order` (default [`DEFAULT_MAX_ORDER`]).
    pub max_order: Option<f64>,
}

impl TraceSettings {
    /// Validates the settings; field names are `prefix` + the name given in `names` order:
    /// period, rpm, strokes, threshold, min_amplitude, max_order.
    pub fn validate(&self, prefix: &str, names: [&str; 6]) -> Result<TraceOptions, ParamError> {
        let n = |i: usize| format!("{prefix}{}", names[i]);
        let source = match (self.period, self.rpm) {
            (Some(_), Some(_)) => {
                return Err(ParamError::Conflict {
                    first: n(0),
                    second: n(1),
                })
            }
            (None, None) => {
                return Err(ParamError::Missing {
                    field: n(0),
                    reason: format!(" (or {}): the trace's base period", n(1)),
                })
            }
            (Some(p), None) => {
                if self.strokes.is_some() {
                    return Err(ParamError::Missing {
                        field: n(1),
                        reason: format!(" with {}", n(2)),
                    });
                }
                let p = positive(&n(0), p, "s")?;
                crate::error::in_range(&n(0), p, MIN_PERIOD, MAX_PERIOD, "s")?;
                PeriodSource::Period(p)
            }
            (None, Some(rpm)) => {
                let rpm = crate::error::in_range(&n(1), rpm, RPM_RANGE.0, RPM_RANGE.1, "rpm")?;
                let strokes = self.strokes.unwrap_or(f64::from(DEFAULT_STROKES));
                let strokes = whole(&n(2), strokes, 2.0, 4.0)?;
                if strokes == 3.0 {
                    return Err(ParamError::OutOfRange {
                        field: n(2),
                        value: 3.0,
                        allowed: Allowed::words("2 or 4"),
                    });
                }
                PeriodSource::Rpm {
                    rpm,
                    strokes: strokes as u32,
                }
            }
        };
        let period = match source {
            PeriodSource::Period(p) => p,
            PeriodSource::Rpm { rpm, strokes } => 60.0 * f64::from(strokes / 2) / rpm,
        };
        let threshold = self.threshold.unwrap_or(DEFAULT_THRESHOLD);
        let threshold = crate::error::in_range(&n(3), threshold, 0.0, 1.0, "")?;
        let min_amplitude = self.min_amplitude.unwrap_or(0.0);
        let min_amplitude = crate::error::non_negative(&n(4), min_amplitude, "rad/s")?;
        let max_order = self.max_order.unwrap_or(f64::from(DEFAULT_MAX_ORDER));
        let max_order = whole(&n(5), max_order, 1.0, f64::from(MAX_ORDER))? as u32;
        Ok(TraceOptions {
            period,
            source,
            threshold,
            min_amplitude,
            max_order,
        })
    }
}
