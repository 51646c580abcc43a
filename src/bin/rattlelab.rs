//! The `rattlelab` command line: JSON scenario in, one JSON object (or CSV) out.
//!
//! Exit status: 0 on success, 2 for bad input (a message on stderr names the field and its
//! allowed range; nothing on stdout), 1 when a valid run cannot finish (event budget).

// The command line is native only (clap, files, processes); on wasm32 this target is empty so
// that `cargo test --target wasm32-unknown-unknown` can build the crate's other targets.
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

use clap::{Parser, Subcommand};
use rattlelab::analysis::motion::MotionType;
use rattlelab::analysis::spectrum::{spectrum_windowed, Signal, Window};
use rattlelab::analysis::sweep::{
    run_map, run_sweep, Branch, Cell, Direction, MapFile, MapResult, Sweep, SweepFile, SweepPoint,
    SweepResult,
};
use rattlelab::error::{Error, ParamError};
use rattlelab::figures::{figure, figures};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::model::Scenario;
use rattlelab::noise::fit::{fit_noise, NoiseFit};
use rattlelab::noise::gearbox::{
    calibrate_k as calibrate_k_for, evaluate_with, with_constants, worst_db_for_k, GearboxNoise,
};
use rattlelab::optim::gearbox::OptimizeFile;
use rattlelab::optim::settings::INITIAL_POINTS;
use rattlelab::optim::stats::{bands_csv, run_seeds, SeedRun};
use rattlelab::orbit::basins::BasinsFile;
use rattlelab::report::SimulationReport;
use rattlelab::solver::{simulate_with, Options};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

// The `--shard K/N` arms and `merge` (a file of this binary, not a binary of its own).
#[path = "rattlelab/shard.rs"]
mod shard_cli;

#[derive(Parser)]
#[command(
    name = "rattlelab",
    version,
    about = "Gear-rattle dynamics of idler gears (SI units)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Simulate one idler-gear pair: prints impacts, sticks and the summary as JSON.
    Simulate {
        /// Scenario file (JSON, SI units; `-` reads standard input).
        scenario: PathBuf,
        /// Print the recorded impacts as CSV (units in the header) instead of JSON.
        #[arg(long)]
        csv: bool,
    },
    /// Rattle noise of a gearbox: every idler in every working speed, the per-speed totals and
    /// the worst case (paper (11)-(13)), as JSON.
    Gearbox {
        /// Gearbox file (JSON, SI units; `-` reads standard input).
        gearbox: PathBuf,
        /// Print one row per speed and idler as CSV (units in the header) instead of JSON.
        #[arg(long)]
        csv: bool,
        /// Compute the k that puts the worst-case total at this level (dB), L_basic as given,
        /// and report with it.
        #[arg(long, value_name = "DB", conflicts_with = "fit_noise")]
        calibrate_k: Option<f64>,
        /// Fit k and L_basic together (least squares in dB) to these target totals, one per
        /// working speed (dB, comma-separated), and report the result with the fitted constants.
        #[arg(
            long,
            value_name = "DB,DB,...",
            value_delimiter = ',',
            allow_negative_numbers = true
        )]
        fit_noise: Option<Vec<f64>>,
        /// Also draw the per-speed totals chart into this SVG file.
        #[arg(long, value_name = "FILE")]
        svg: Option<PathBuf>,
    },
    /// Bifurcation sweep of one parameter: every recorded impact's intensity and displacement,
    /// and the motion type, per value (JSON, or the impact points as CSV).
    Sweep {
        /// Sweep file (JSON; `-` reads standard input).
        sweep: PathBuf,
        /// Print one row per recorded impact as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
        /// Compute only shard K of N (K from 0 to N − 1) of the independent runs and print a
        /// shard document for `rattlelab merge` (docs/sharding.md).
        #[arg(long, value_name = "K/N", conflicts_with = "csv")]
        shard: Option<String>,
    },
    /// Engine run-up: at every engine speed of the document, every idler of the gearbox (or the
    /// one pair) driven by the engine orders at that rpm, its rattle metrics and level, the
    /// per-speed totals, the worst case and a Campbell row (JSON, or the idlers as CSV).
    Runup {
        /// Run-up file (JSON, SI units and rpm; `-` reads standard input).
        runup: PathBuf,
        /// Print one row per rpm × speed × idler as CSV (units in the header) instead of JSON.
        #[arg(long)]
        csv: bool,
        /// Compute only shard K of N (K from 0 to N − 1) of the independent runs and print a
        /// shard document for `rattlelab merge` (docs/sharding.md).
        #[arg(long, value_name = "K/N", conflicts_with = "csv")]
        shard: Option<String>,
    },
    /// Pseudo-arclength continuation of a periodic orbit through one parameter: the branches
    /// (stable and unstable), their Floquet multipliers and the bifurcations located on them
    /// (JSON, or one row per branch point as CSV).
    Continue {
        /// Continuation file (JSON; `-` reads standard input).
        continuation: PathBuf,
        /// Print one row per branch point as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
    },
    /// Amplitude spectrum of the idler's recorded motion (JSON, or the spectrum as CSV).
    Spectrum {
        /// Scenario file (JSON; `-` reads standard input).
        scenario: PathBuf,
        /// Signal: displacement (m) or velocity (m/s).
        #[arg(long, default_value = "displacement")]
        signal: String,
        /// Recorded periods analysed (default: the largest multiple of the motion's period
        /// within the recorded periods; all of them when not periodic).
        #[arg(long)]
        periods: Option<u32>,
        /// Samples per excitation period.
        #[arg(long, default_value_t = rattlelab::analysis::spectrum::DEFAULT_SAMPLES_PER_PERIOD)]
        samples_per_period: u32,
        /// Number of dominant peaks listed.
        #[arg(long, default_value_t = 8)]
        peaks: usize,
        /// Window function: rectangular (none, exact over whole periods), hann or flat_top
        /// (amplitude-corrected: a sinusoid keeps its height).
        #[arg(long, default_value = "rectangular")]
        window: String,
        /// Print frequency and amplitude as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
    },
    /// Regime map over two parameters: the motion type of every grid cell (JSON or CSV).
    Map {
        /// Map file (JSON; `-` reads standard input).
        map: PathBuf,
        /// Print one row per cell as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
        /// Compute only shard K of N (K from 0 to N − 1) of the independent runs and print a
        /// shard document for `rattlelab merge` (docs/sharding.md).
        #[arg(long, value_name = "K/N", conflicts_with = "csv")]
        shard: Option<String>,
    },
    /// Basins of attraction: a grid of initial states (z₀, ż₀), each run for a transient and
    /// classified by the attractor (strobe cycle) it reaches (JSON, or one row per cell as CSV).
    Basins {
        /// Basins file (JSON; `-` reads standard input).
        basins: PathBuf,
        /// Print one row per cell (z₀, ż₀, attractor index) as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
        /// Compute only shard K of N (K from 0 to N − 1) of the independent runs and print a
        /// shard document for `rattlelab merge` (docs/sharding.md).
        #[arg(long, value_name = "K/N", conflicts_with = "csv")]
        shard: Option<String>,
    },
    /// Low-noise design: minimise the gearbox's worst-case noise over chosen variables with DE,
    /// SA, GA and the Kriging surrogate loop (JSON, or the convergence histories as CSV).
    Optimize {
        /// Optimisation file (JSON; `-` reads standard input).
        optimize: PathBuf,
        /// Print the convergence histories of every seed as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
        /// Print the statistics over the seeds (median and quartiles of the best so far per
        /// algorithm, then of the final best) as CSV instead of JSON.
        #[arg(long, conflicts_with = "csv")]
        bands_csv: bool,
        /// Seeds of the comparison (`seed, seed + 1, …`); overrides the document's `seeds`.
        #[arg(long)]
        seeds: Option<f64>,
    },
    /// Global sensitivity and tolerances of the worst-case noise Y_r over an optimisation
    /// document's variables: Sobol first-order and total indices with 95 % bootstrap intervals
    /// on a Kriging model of true evaluations, and Y_r's spread under manufacturing scatter at
    /// the initial and a best design (JSON, or the indices as CSV).
    Sensitivity {
        /// Optimisation file (JSON with an optional `sensitivity` object; `-` reads stdin).
        optimize: PathBuf,
        /// The best design to study, SI, one value per variable in order (`x1,x2,…`).
        #[arg(
            long,
            value_name = "X1,X2,...",
            value_delimiter = ',',
            allow_negative_numbers = true
        )]
        design: Option<Vec<f64>>,
        /// Study the best feasible design of this `rattlelab optimize` result (JSON file).
        #[arg(long, value_name = "FILE", conflicts_with = "design")]
        result: Option<PathBuf>,
        /// Also estimate the indices directly on the true model with this base sample N
        /// (N (d + 2) true evaluations), reported as `true_model`: a check of the surrogate's.
        #[arg(long, value_name = "N")]
        true_model: Option<f64>,
        /// Print the indices as CSV instead of JSON.
        #[arg(long)]
        csv: bool,
    },
    /// Harmonics of a measured input-shaft speed trace (CSV: t_s and omega_rad_per_s or
    /// angle_rad), in the scenario's convention Ω(t) = Σ H_k sin(2πk t / T + φ_k), with the
    /// reconstruction residual, as JSON (`harmonics` pastes into `excitation.harmonics`).
    Excitation {
        /// Trace file (CSV with a header; `-` reads standard input).
        trace: PathBuf,
        /// Base period T, s.
        #[arg(long, value_name = "S", required_unless_present = "rpm")]
        period: Option<f64>,
        /// Engine speed, rpm: T is one engine cycle, 60 · (strokes / 2) / rpm s.
        #[arg(long, value_name = "N", conflicts_with = "period")]
        rpm: Option<f64>,
        /// Strokes of the engine (2 or 4; with --rpm; default 4).
        #[arg(long, value_name = "N", requires = "rpm")]
        strokes: Option<f64>,
        /// Keep harmonics of at least this fraction of the largest amplitude (0 to 1).
        #[arg(long, value_name = "X", default_value_t = rattlelab::doc::trace::DEFAULT_THRESHOLD)]
        threshold: f64,
        /// Keep harmonics of at least this amplitude too, rad/s.
        #[arg(long, value_name = "A", default_value_t = 0.0)]
        min_amplitude: f64,
        /// Largest order analysed.
        #[arg(long, value_name = "K", default_value_t = rattlelab::doc::trace::DEFAULT_MAX_ORDER as f64)]
        max_order: f64,
    },
    /// Merge the shard documents of one sweep, map, basins grid or run-up (`--shard K/N`, in
    /// any order) into exactly what one run of the document prints (JSON, or its CSV).
    Merge {
        /// The shard documents (JSON files), every shard of the job once.
        #[arg(required = true)]
        shards: Vec<PathBuf>,
        /// Print the CSV that `--csv` of one run prints instead of JSON.
        #[arg(long)]
        csv: bool,
    },
    /// Print a preset scenario or gearbox shipped with the tool (`table1`, `table2-gearbox`, ...).
    Preset {
        /// Preset name; `list` prints the names.
        name: String,
    },
    /// Print a paper figure's preset (Table 1, Figs. 4-14, Fig. 17, Table 2) as JSON: what it
    /// shows, the page panel, its assumptions and the panel's state (`state.scenario` feeds
    /// `simulate`, `state.sweep` feeds `sweep`, `state.gearbox` feeds `gearbox`,
    /// `state.optimization` feeds `optimize`).
    Figure {
        /// Figure id (`fig6b`, `table1`, ...); `list` prints id, figure, panel and title.
        id: String,
        /// With `list`: print the list as a JSON array instead of text lines.
        #[arg(long)]
        json: bool,
    },
    /// The sound of a scenario's impacts through housing modes (optionally with a mesh tone) as a
    /// 48 kHz WAV file; prints what it wrote as JSON.
    Audio {
        /// Audio file (JSON; `-` reads standard input).
        audio: PathBuf,
        /// Output WAV file.
        #[arg(short, long, default_value = "rattle.wav")]
        output: PathBuf,
        /// Length of the sound, s (instead of the document's `seconds`).
        #[arg(long)]
        seconds: Option<f64>,
    },
    /// Draw the time response (idler between the two flanks, impacts marked) as an SVG file.
    Plot {
        /// Scenario file (JSON).
        scenario: PathBuf,
        /// Output SVG file.
        #[arg(short, long, default_value = "time-response.svg")]
        output: PathBuf,
        /// Number of recorded periods to draw (from the start of the recorded window).
        #[arg(long, default_value_t = 3)]
        periods: u32,
        /// Width of the picture, px.
        #[arg(long, default_value_t = 1000)]
        width: u32,
        /// Height of the picture, px.
        #[arg(long, default_value_t = 500)]
        height: u32,
    },
}

/// A failure with its exit status.
struct Failure {
    code: u8,
    message: String,
}

impl From<Error> for Failure {
    fn from(e: Error) -> Self {
        let code = match e {
            Error::Param(_) => 2,
            _ => 1,
        };
        Failure {
            code,
            message: e.to_string(),
        }
    }
}

impl From<ParamError> for Failure {
    fn from(e: ParamError) -> Self {
        Error::from(e).into()
    }
}

fn read_input(path: &PathBuf) -> Result<String, Failure> {
    let text = if path.as_os_str() == "-" {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut s).map(|_| s)
    } else {
        std::fs::read_to_string(path)
    };
    text.map_err(|e| Failure {
        code: 2,
        message: format!("cannot read {}: {e}", path.display()),
    })
}

fn run(cli: Cli) -> Result<String, Failure> {
    match cli.command {
        Command::Simulate { scenario, csv } => simulate_command(&scenario, csv),
        Command::Gearbox {
            gearbox,
            csv,
            calibrate_k,
            fit_noise,
            svg,
        } => gearbox_command(&gearbox, csv, calibrate_k, fit_noise.as_deref(), svg),
        Command::Sweep { sweep, csv, shard } => sweep_command(&sweep, csv, shard.as_deref()),
        Command::Runup { runup, csv, shard } => runup_command(&runup, csv, shard.as_deref()),
        Command::Continue { continuation, csv } => continue_command(&continuation, csv),
        Command::Spectrum {
            scenario,
            signal,
            periods,
            samples_per_period,
            peaks,
            window,
            csv,
        } => spectrum_command(
            &scenario,
            &signal,
            periods,
            (samples_per_period, peaks),
            &window,
            csv,
        ),
        Command::Map { map, csv, shard } => map_command(&map, csv, shard.as_deref()),
        Command::Basins { basins, csv, shard } => basins_command(&basins, csv, shard.as_deref()),
        Command::Optimize {
            optimize,
            csv,
            bands_csv,
            seeds,
        } => optimize_command(&optimize, seeds, (csv, bands_csv)),
        Command::Sensitivity {
            optimize,
            design,
            result,
            true_model,
            csv,
        } => sensitivity_command(&optimize, design, result, true_model, csv),
        Command::Excitation {
            trace,
            period,
            rpm,
            strokes,
            threshold,
            min_amplitude,
            max_order,
        } => {
            let settings = rattlelab::doc::trace::TraceSettings {
                period,
                rpm,
                strokes,
                threshold: Some(threshold),
                min_amplitude: Some(min_amplitude),
                max_order: Some(max_order),
            };
            excitation_command(&trace, &settings)
        }
        Command::Merge { shards, csv } => shard_cli::merge(&shards, csv),
        Command::Preset { name } => preset_command(&name),
        Command::Figure { id, json } => figure_command(&id, json),
        Command::Audio {
            audio,
            output,
            seconds,
        } => audio_command(&audio, &output, seconds),
        Command::Plot {
            scenario,
            output,
            periods,
            width,
            height,
        } => plot_command(&scenario, &output, periods, width, height),
    }
}

/// Run one scenario: the report as JSON, or its impacts as CSV.
fn simulate_command(scenario: &PathBuf, csv: bool) -> Result<String, Failure> {
    let s = Scenario::from_json(&read_input(scenario)?)?;
    let sim = simulate_with_progress(&s, Options::default())?;
    let report = SimulationReport::of(&sim, &s);
    Ok(if csv {
        report.impacts_csv()
    } else {
        serde_json::to_string_pretty(&report).expect("report serialises") + "\n"
    })
}

/// The harmonics of a measured trace, as JSON.
fn excitation_command(
    trace: &PathBuf,
    settings: &rattlelab::doc::trace::TraceSettings,
) -> Result<String, Failure> {
    let names = [
        "period",
        "rpm",
        "strokes",
        "threshold",
        "min-amplitude",
        "max-order",
    ];
    let opts = settings.validate("--", names)?;
    let csv = read_input(trace)?;
    let (_, result, _) = rattlelab::analysis::trace::harmonics_from_csv(&csv, &opts)?;
    Ok(serde_json::to_string_pretty(&result).expect("serialises") + "\n")
}

/// Evaluate a gearbox (optionally calibrating k, or fitting k and L_basic, and writing the
/// totals chart).
fn gearbox_command(
    gearbox: &PathBuf,
    csv: bool,
    calibrate_k: Option<f64>,
    fit_targets: Option<&[f64]>,
    svg: Option<PathBuf>,
) -> Result<String, Failure> {
    let mut g = Gearbox::from_json(&read_input(gearbox)?)?;
    let mut result = evaluate_with_progress(&g)?;
    let mut calibration = None;
    let mut fit = None;
    if let Some(targets) = fit_targets {
        let f = fit_noise(&result, targets, "--fit-noise")?;
        g = g.with_noise(f.k, f.l_basic)?;
        result = with_constants(&result, g.k(), g.l_basic());
        fit = Some(f);
    }
    if let Some(target) = calibrate_k {
        let k = calibrate_k_for(&result, g.l_basic(), target).ok_or_else(|| Failure {
            code: 2,
            message: format!(
                "--calibrate-k {target}: no k ≥ 0 reaches {target} dB (the worst case is \
                 {:.2} dB with k = 0, or no idler impacts)",
                worst_db_for_k(&result, 0.0, g.l_basic())
            ),
        })?;
        g = g.with_k(k)?;
        result = with_constants(&result, g.k(), g.l_basic());
        calibration = Some(serde_json::json!({ "k": k, "target_db": target }));
    }
    if let Some(path) = svg {
        let text = rattlelab::chart::gearbox::gearbox_totals_svg(&result, 1000, 560)
            .map_err(Error::from)?;
        std::fs::write(&path, text).map_err(|e| Failure {
            code: 1,
            message: format!("cannot write {}: {e}", path.display()),
        })?;
    }
    if csv {
        return Ok(gearbox_csv(&result, fit.as_ref()));
    }
    let mut v = serde_json::to_value(&result).expect("result serialises");
    v["k"] = serde_json::json!(g.k());
    v["l_basic"] = serde_json::json!(g.l_basic());
    if let Some(c) = calibration {
        v["calibration"] = c;
    }
    if let Some(f) = fit {
        v["noise_fit"] = serde_json::to_value(f).expect("fit serialises");
    }
    Ok(serde_json::to_string_pretty(&v).expect("serialises") + "\n")
}

/// Run a sweep document, with progress on stderr (or one shard of it).
fn sweep_command(sweep: &PathBuf, csv: bool, shard: Option<&str>) -> Result<String, Failure> {
    let text = read_input(sweep)?;
    let file: SweepFile = rattlelab::doc::parse_file(&text)?;
    let sw = file.validate()?;
    if let Some(k) = shard {
        return shard_cli::sweep(&text, &sw, k);
    }
    let total = sw.values().len();
    let mut last = std::time::Instant::now();
    let result = run_sweep(&sw, &mut |done, all| {
        progress_line(&mut last, done, all, "values");
        true
    })?;
    finish_progress(total);
    Ok(sweep_output(&sw, &result, csv))
}

/// What `sweep` prints: the JSON with the notes, or the CSV.
fn sweep_output(sw: &Sweep, result: &SweepResult, csv: bool) -> String {
    if csv {
        return sweep_csv(result);
    }
    // The points are most of the text (30 MB for the 400-value preset): each is written on its
    // own core, then spliced into the frame in place of its branch's empty `points` (a key that
    // cannot occur inside a JSON string, where quotes are escaped), so the bytes are those of
    // one `to_string` of the whole.
    let frame = SweepResult {
        branches: result
            .branches
            .iter()
            .map(|b| Branch {
                direction: b.direction,
                points: Vec::new(),
            })
            .collect(),
        parameter: result.parameter.clone(),
        unit: result.unit,
        start: result.start,
    };
    let mut v = serde_json::to_value(&frame).expect("serialises");
    if let Some(n) = &sw.notes() {
        v["notes"] = serde_json::json!(n);
    }
    let text = serde_json::to_string(&v).expect("serialises");
    let mut out = String::with_capacity(text.len());
    let mut rest = text.as_str();
    for b in &result.branches {
        let points = rattlelab::par::map_all(&b.points, |p| {
            serde_json::to_string(&serde_json::to_value(p).expect("serialises"))
                .expect("serialises")
        });
        let at =
            rest.find(EMPTY_POINTS).expect("each branch's points key") + EMPTY_POINTS.len() - 1;
        out.push_str(&rest[..at]);
        out.push_str(&points.join(","));
        rest = &rest[at..];
    }
    out.push_str(rest);
    out + "\n"
}

/// A branch's points as the frame of [`sweep_output`] holds them before the splice.
const EMPTY_POINTS: &str = "\"points\":[]";

/// Run a run-up document, with progress (rpm values) on stderr (or one shard of it).
fn runup_command(path: &PathBuf, csv: bool, shard: Option<&str>) -> Result<String, Failure> {
    use rattlelab::noise::runup::{run, RunupFile};
    let text = read_input(path)?;
    let file: RunupFile = rattlelab::doc::parse_file(&text)?;
    let r = file.validate()?;
    if let Some(k) = shard {
        return shard_cli::runup(&text, &r, k);
    }
    let total = r.rpm().len();
    let mut last = std::time::Instant::now();
    let result = run(&r, &mut |done, all| {
        progress_line(&mut last, done, all, "rpm values");
        true
    })?;
    finish_progress(total);
    Ok(runup_output(&r, &result, csv))
}

/// What `runup` prints: the JSON with the notes, or the CSV.
fn runup_output(
    r: &rattlelab::noise::runup::Runup,
    result: &rattlelab::noise::runup::RunupResult,
    csv: bool,
) -> String {
    if csv {
        return runup_csv(result);
    }
    let mut v = serde_json::to_value(result).expect("serialises");
    if let Some(n) = r.notes() {
        v["notes"] = serde_json::json!(n);
    }
    serde_json::to_string(&v).expect("serialises") + "\n"
}

/// One row per rpm × working speed × idler of a run-up (speed and stage 0: the single pair).
fn runup_csv(r: &rattlelab::noise::runup::RunupResult) -> String {
    let opt = |v: Option<f64>| v.map_or(String::new(), |v| v.to_string());
    let mut out = String::from(
        "rpm,period_s,speed,stage,name,impact_rate_Hz,rms_intensity_Ns,max_abs_intensity_Ns,\
         dissipated_power_W,tail_power_W,level_dB,speed_total_dB,motion_period\n",
    );
    for p in &r.points {
        for s in &p.speeds {
            for i in &s.idlers {
                let m = &i.metrics;
                out.push_str(&format!(
                    "{},{},{},{},{},{},{},{},{},{},{},{},{}\n",
                    p.rpm,
                    p.period_s,
                    s.speed,
                    i.stage,
                    csv_text(&i.name),
                    m.impact_rate_hz,
                    m.rms_intensity_ns,
                    m.max_abs_intensity_ns,
                    m.dissipated_power_w,
                    m.tail_power_w,
                    opt(i.level_db),
                    opt(s.total_db),
                    i.period.map_or(String::new(), |n| n.to_string()),
                ));
            }
        }
    }
    out
}

/// A CSV field: quoted (inner quotes doubled) when it holds a comma, a quote or a line break.
fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// Run a continuation document, with progress on stderr.
fn continue_command(path: &PathBuf, csv: bool) -> Result<String, Failure> {
    use rattlelab::orbit::continuation::{run, ContinuationFile};
    let file: ContinuationFile = rattlelab::doc::parse_file(&read_input(path)?)?;
    let c = file.validate()?;
    let total = c.max_points() as usize;
    let mut last = std::time::Instant::now();
    let result = run(&c, &mut |p| {
        progress_line(&mut last, p.points as usize, total, "points (at most)");
        true
    })?;
    finish_progress(total);
    if csv {
        return Ok(continuation_csv(&result));
    }
    let mut v = serde_json::to_value(&result).expect("serialises");
    if let Some(n) = c.notes() {
        v["notes"] = serde_json::json!(n);
    }
    Ok(serde_json::to_string(&v).expect("serialises") + "\n")
}

/// One row per branch point of a continuation.
fn continuation_csv(r: &rattlelab::orbit::continuation::ContinuationResult) -> String {
    let unit = if r.unit.is_empty() {
        "1".to_string()
    } else {
        r.unit.replace('/', "_per_")
    };
    let mut out = format!(
        "branch,period,value_{unit},z_m,z_dot_m_per_s,impacts_per_period,mu1_re,mu1_im,mu2_re,mu2_im,stable,sticks\n"
    );
    for (i, b) in r.branches.iter().enumerate() {
        for p in &b.points {
            let m = p.multipliers;
            out.push_str(&format!(
                "{i},{},{},{},{},{},{},{},{},{},{},{}\n",
                b.period,
                p.value,
                p.z,
                p.z_dot,
                p.impacts_per_period,
                m[0][0],
                m[0][1],
                m[1][0],
                m[1][1],
                p.stable,
                p.sticks
            ));
        }
    }
    out
}

/// The amplitude spectrum of a scenario's recorded motion (`samples_per_period`, `peaks`), with
/// the window function named `window` (`spectrum.window` in its error).
fn spectrum_command(
    scenario: &PathBuf,
    signal: &str,
    periods: Option<u32>,
    (samples_per_period, peaks): (u32, usize),
    window: &str,
    csv: bool,
) -> Result<String, Failure> {
    let signal = match signal {
        "displacement" => Signal::Displacement,
        "velocity" => Signal::Velocity,
        other => {
            return Err(Failure {
                code: 2,
                message: format!("--signal must be displacement or velocity (got {other})"),
            })
        }
    };
    let window = Window::from_name(window, "spectrum.window")?;
    let s = Scenario::from_json(&read_input(scenario)?)?;
    let opts = Options {
        keep_trajectory: true,
        keep_transient: false,
    };
    let sim = simulate_with_progress(&s, opts)?;
    let spec = spectrum_windowed(&sim, signal, periods, samples_per_period, peaks, window)?;
    if csv {
        let unit = match signal {
            Signal::Displacement => "m",
            Signal::Velocity => "m_per_s",
        };
        let mut out = format!("frequency_Hz,amplitude_{unit}\n");
        for (f, a) in spec.frequency_hz.iter().zip(&spec.amplitude) {
            out.push_str(&format!("{f},{a}\n"));
        }
        return Ok(out);
    }
    let v = serde_json::json!({
        "spectrum": spec,
        "motion": MotionType::of(&sim),
        "normalisation": window.normalisation(),
    });
    Ok(serde_json::to_string(&v).expect("serialises") + "\n")
}

/// Run a regime-map document, with progress on stderr (or one shard of it).
fn map_command(map: &PathBuf, csv: bool, shard: Option<&str>) -> Result<String, Failure> {
    let text = read_input(map)?;
    let file: MapFile = rattlelab::doc::parse_file(&text)?;
    let m = file.validate()?;
    if let Some(k) = shard {
        return shard_cli::map(&text, &m, k);
    }
    let total = m.values().0.len() * m.values().1.len();
    let mut last = std::time::Instant::now();
    let result = run_map(&m, &mut |done, all| {
        progress_line(&mut last, done, all, "cells");
        true
    })?;
    finish_progress(total);
    if csv {
        return Ok(map_csv(&result));
    }
    Ok(serde_json::to_string(&result).expect("serialises") + "\n")
}

/// Run a basins document, with progress on stderr (or one shard of it).
fn basins_command(path: &PathBuf, csv: bool, shard: Option<&str>) -> Result<String, Failure> {
    let text = read_input(path)?;
    let file: BasinsFile = rattlelab::doc::parse_file(&text)?;
    let b = file.validate()?;
    if let Some(k) = shard {
        return shard_cli::basins(&text, &b, k);
    }
    let mut last = std::time::Instant::now();
    let result = rattlelab::orbit::basins::run(&b, &mut |done, all| {
        progress_line(&mut last, done, all, "cells");
        true
    })?;
    finish_progress(b.cells());
    Ok(basins_output(&b, &result, csv))
}

/// What `basins` prints: the JSON with the notes, or one CSV row per cell.
fn basins_output(
    b: &rattlelab::orbit::basins::Basins,
    result: &rattlelab::orbit::basins::BasinsResult,
    csv: bool,
) -> String {
    if csv {
        let mut out = String::from("z_m,z_dot_m_per_s,attractor\n");
        let nz = result.z.len();
        for (i, a) in result.cells.iter().enumerate() {
            let (z, v) = (result.z[i % nz], result.z_dot[i / nz]);
            out.push_str(&format!("{z},{v},{a}\n"));
        }
        return out;
    }
    let mut v = serde_json::to_value(result).expect("serialises");
    if let Some(n) = b.notes() {
        v["notes"] = serde_json::json!(n);
    }
    serde_json::to_string(&v).expect("serialises") + "\n"
}

/// Run an optimisation document's algorithms over its seeds, with progress on stderr (and a
/// line per finished seed when there are several); `csv`: (histories, bands).
fn optimize_command(
    optimize: &PathBuf,
    seeds: Option<f64>,
    csv: (bool, bool),
) -> Result<String, Failure> {
    let mut file: OptimizeFile = rattlelab::doc::parse_file(&read_input(optimize)?)?;
    if seeds.is_some() {
        file.seeds = seeds;
    }
    let opt = file.validate()?;
    let (budget, algs, n_seeds) = (opt.budget(), opt.algorithms().len(), opt.seeds());
    let total = budget * algs * n_seeds;
    let mut last = std::time::Instant::now();
    // The seeds' runs go side by side: the line counts every run's evaluations so far.
    let mut made = vec![0; algs * n_seeds];
    let mut sum = 0;
    let result = run_seeds(
        &opt,
        &mut |k, a, n| {
            let slot = &mut made[k * algs + a];
            sum = sum + n - (*slot).min(n);
            *slot = (*slot).max(n);
            progress_line(&mut last, sum, total, "evaluations");
            true
        },
        &mut |k, runs| {
            if n_seeds > 1 {
                finish_progress(total);
                let seed = opt.seed() + k as u64;
                eprintln!(
                    "rattlelab: seed {seed} ({}/{n_seeds}): {}",
                    k + 1,
                    seed_line(runs)
                );
            }
        },
    )?;
    finish_progress(total);
    for r in result.first.runs.iter().filter_map(|r| r.run()) {
        if r.failed_evaluations > 0 {
            let name = serde_json::to_value(r.algorithm).expect("name");
            eprintln!(
                "rattlelab: {}: {} of {} designs failed, scored infeasible (see failures; seed {})",
                name.as_str().unwrap_or(""),
                r.failed_evaluations,
                r.evaluations,
                opt.seed()
            );
        }
    }
    for r in result.runs.iter().filter(|r| r.status == "failed") {
        let why = r.failure.as_deref().unwrap_or("");
        eprintln!("rattlelab: {} failed: {why} (seed {})", r.algorithm, r.seed);
    }
    if csv.1 {
        return Ok(bands_csv(&result.statistics));
    }
    if csv.0 {
        let mut out = String::from(
            "seed,algorithm,iteration,evaluations,best_worst_case_dB,best_violation\n",
        );
        for r in &result.runs {
            for (i, h) in r.history.points.iter().enumerate() {
                let cell = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
                out.push_str(&format!(
                    "{},{},{i},{},{},{}\n",
                    r.seed,
                    r.algorithm,
                    h.evaluations,
                    cell(h.best_f),
                    cell(h.best_violation)
                ));
            }
        }
        return Ok(out);
    }
    let mut v = serde_json::to_value(&result.first).expect("serialises");
    if let Some(n) = &opt.notes() {
        v["notes"] = serde_json::json!(n);
    }
    v["initial_points"] = serde_json::json!(INITIAL_POINTS);
    v["seeds"] = serde_json::json!(n_seeds);
    v["seed_runs"] = serde_json::json!(result
        .runs
        .iter()
        .map(|r| serde_json::json!({
            "seed": r.seed,
            "algorithm": r.algorithm,
            "status": r.status,
            "evaluations": r.evaluations,
            "best_db": r.best.as_ref().map(|b| b.worst_db),
        }))
        .collect::<Vec<_>>());
    v["statistics"] = serde_json::to_value(&result.statistics).expect("serialises");
    Ok(serde_json::to_string(&v).expect("serialises") + "\n")
}

/// One seed's final best per algorithm, in words.
fn seed_line(runs: &[SeedRun]) -> String {
    runs.iter()
        .map(|r| match &r.best {
            Some(b) if r.status == "done" => format!("{} {:.2} dB", r.algorithm, b.worst_db),
            _ => format!("{} {}", r.algorithm, r.status),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// Sobol indices and tolerance studies of an optimisation document (progress on stderr).
fn sensitivity_command(
    optimize: &PathBuf,
    design: Option<Vec<f64>>,
    result: Option<PathBuf>,
    true_model: Option<f64>,
    csv: bool,
) -> Result<String, Failure> {
    use rattlelab::optim::sensitivity::{best_of_result, SensitivityStudy};
    let mut study = SensitivityStudy::from_json(&read_input(optimize)?)?;
    if let Some(x) = design {
        study = study.with_design(&x, "--design", "--design")?;
    } else if let Some(path) = result {
        let x = best_of_result(&read_input(&path)?)?;
        study = study.with_design(&x, "result", "result")?;
    }
    let mut last = std::time::Instant::now();
    let r = study.run(&mut |phase, done, total| {
        let what = serde_json::to_value(phase).expect("phase");
        progress_line(&mut last, done, total, what.as_str().unwrap_or(""));
        true
    })?;
    finish_progress(1);
    let check = match true_model {
        Some(n) => Some(
            study.true_model_indices(n, "--true-model", &mut |done, total| {
                progress_line(&mut last, done, total, "true-model evaluations");
                true
            })?,
        ),
        None => None,
    };
    finish_progress(1);
    if csv {
        return Ok(r.to_csv());
    }
    let mut v = serde_json::to_value(&r).expect("serialises");
    if let Some(c) = check {
        v["true_model"] = serde_json::to_value(c).expect("serialises");
    }
    Ok(serde_json::to_string_pretty(&v).expect("serialises") + "\n")
}

/// `rattlelab preset list` and `rattlelab preset NAME`.
fn preset_command(name: &str) -> Result<String, Failure> {
    use rattlelab::doc::presets::{
        BASINS_PRESETS, CONTINUATION_PRESETS, GEARBOX_PRESETS, OPTIMIZE_PRESETS, PRESETS,
        RUNUP_PRESETS, SWEEP_PRESETS,
    };
    let all = PRESETS
        .iter()
        .chain(GEARBOX_PRESETS)
        .chain(SWEEP_PRESETS)
        .chain(OPTIMIZE_PRESETS)
        .chain(CONTINUATION_PRESETS)
        .chain(BASINS_PRESETS)
        .chain(RUNUP_PRESETS);
    if name == "list" {
        return Ok(all.map(|(n, _)| format!("{n}\n")).collect());
    }
    let names: Vec<&str> = all.clone().map(|(n, _)| *n).collect();
    all.clone()
        .find(|(n, _)| *n == name)
        .map(|(_, text)| text.to_string())
        .ok_or_else(|| Failure {
            code: 2,
            message: format!(
                "unknown preset `{name}`; known presets: {}",
                names.join(", ")
            ),
        })
}

/// Render an audio document's sound into a WAV file; its summary as JSON.
fn audio_command(
    audio: &PathBuf,
    output: &PathBuf,
    seconds: Option<f64>,
) -> Result<String, Failure> {
    let mut file: rattlelab::doc::audio::AudioFile =
        rattlelab::doc::parse_file(&read_input(audio)?)?;
    file.seconds = seconds.or(file.seconds);
    let sound = rattlelab::audio::auralise(&file.validate()?)?;
    std::fs::write(output, sound.wav()).map_err(|e| Failure {
        code: 1,
        message: format!("cannot write {}: {e}", output.display()),
    })?;
    let mut out = serde_json::to_value(sound.summary).expect("serialises");
    out["output"] = serde_json::Value::from(output.display().to_string());
    Ok(serde_json::to_string_pretty(&out).expect("serialises") + "\n")
}

/// Write the time-response chart of a scenario as SVG.
fn plot_command(
    scenario: &PathBuf,
    output: &PathBuf,
    periods: u32,
    width: u32,
    height: u32,
) -> Result<String, Failure> {
    let s = Scenario::from_json(&read_input(scenario)?)?;
    let svg = rattlelab::chart::time_response_svg(&s, periods, width, height)?;
    std::fs::write(output, svg).map_err(|e| Failure {
        code: 1,
        message: format!("cannot write {}: {e}", output.display()),
    })?;
    Ok(String::new())
}

/// `rattlelab figure list [--json]` and `rattlelab figure ID`.
fn figure_command(id: &str, json: bool) -> Result<String, Failure> {
    if id == "list" {
        let all = figures();
        if json {
            let rows: Vec<_> = all
                .iter()
                .map(|f| {
                    serde_json::json!({
                        "id": f.id, "figure": f.figure, "panel": f.panel, "title": f.title,
                    })
                })
                .collect();
            return Ok(serde_json::to_string_pretty(&rows).expect("serialises") + "\n");
        }
        return Ok(all
            .iter()
            .map(|f| {
                format!(
                    "{:<7} {:<10} {:<13} {}\n",
                    f.id,
                    f.figure,
                    f.panel.name(),
                    f.title
                )
            })
            .collect());
    }
    if json {
        return Err(Failure {
            code: 2,
            message: "--json goes with `figure list`; `figure ID` always prints JSON".into(),
        });
    }
    let f = figure(id).map_err(|e| Failure {
        code: 2,
        message: e.to_string(),
    })?;
    Ok(serde_json::to_string_pretty(&f).expect("serialises") + "\n")
}

/// One row per working speed and rattling idler.
/// One row per speed and idler; with a noise fit, each row also carries its speed's target and
/// residual and the fitted constants with the RMS (the same in every row).
fn gearbox_csv(r: &GearboxNoise, fit: Option<&NoiseFit>) -> String {
    let mut out = String::from(
        "speed,ratio,total_dB,floor_dB,stage,name,max_abs_intensity_Ns,level_dB,\
         impacts_per_period,period,impact_rate_Hz,rms_intensity_Ns,dissipated_power_W",
    );
    if fit.is_some() {
        out.push_str(",target_dB,residual_dB,k_per_Ns,l_basic_dB,rms_dB");
    }
    out.push('\n');
    for (e, s) in r.speeds.iter().enumerate() {
        for i in &s.idlers {
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                s.speed,
                s.ratio,
                s.total_db,
                s.floor_db,
                i.stage,
                i.name,
                i.max_abs_intensity,
                i.level_db,
                i.impacts_per_period,
                i.period.map_or(String::new(), |p| p.to_string()),
                i.metrics.impact_rate_hz,
                i.metrics.rms_intensity_ns,
                i.metrics.dissipated_power_w
            ));
            if let Some(f) = fit {
                out.push_str(&format!(
                    ",{},{},{},{},{}",
                    f.targets_db[e], f.residuals_db[e], f.k, f.l_basic, f.rms_db
                ));
            }
            out.push('\n');
        }
    }
    out
}

/// Runs one scenario with its progress (periods) on stderr.
fn simulate_with_progress(s: &Scenario, opts: Options) -> Result<rattlelab::Simulation, Failure> {
    let mut last = std::time::Instant::now();
    let mut all = 0;
    let sim = simulate_with(s, opts, &mut |done, total| {
        all = total as usize;
        progress_line(&mut last, done as usize, all, "periods");
        true
    })?;
    finish_progress(all);
    Ok(sim)
}

/// Evaluates a gearbox with its progress (distinct idler runs) on stderr.
fn evaluate_with_progress(g: &Gearbox) -> Result<GearboxNoise, Failure> {
    let mut last = std::time::Instant::now();
    let mut all = 0;
    let result = evaluate_with(g, &mut |done, total| {
        all = total;
        progress_line(&mut last, done, total, "idler runs");
        true
    })?;
    finish_progress(all);
    Ok(result)
}

/// Progress on stderr, at most every half second, only when stderr is a terminal.
fn progress_line(last: &mut std::time::Instant, done: usize, total: usize, what: &str) {
    use std::io::IsTerminal;
    // The clock first: a run reports every period, and the terminal test is a system call.
    if last.elapsed().as_millis() > 500 && std::io::stderr().is_terminal() {
        eprint!("\r{done}/{total} {what}");
        *last = std::time::Instant::now();
    }
}

fn finish_progress(total: usize) {
    use std::io::IsTerminal;
    if std::io::stderr().is_terminal() && total > 0 {
        eprint!("\r\x1b[K");
    }
}

/// One row per recorded impact of a sweep.
fn sweep_csv(r: &SweepResult) -> String {
    let mut out = sweep_csv_header(r.unit);
    for b in &r.branches {
        for p in &b.points {
            out.push_str(&sweep_point_csv(b.direction, p));
        }
    }
    out
}

/// The header line of a sweep's CSV, for the parameter's SI `unit`.
fn sweep_csv_header(unit: &str) -> String {
    let unit = if unit.is_empty() { "1" } else { unit };
    format!(
        "direction,value_{unit},flank,intensity_Ns,x_m,impacts_per_period,period,lyapunov_per_period\n"
    )
}

/// The CSV rows of one sweep point (one per recorded impact).
fn sweep_point_csv(direction: Direction, p: &SweepPoint) -> String {
    let dir = match direction {
        Direction::Forward => "forward",
        _ => "backward",
    };
    let per = p.motion.period.map_or(String::new(), |n| n.to_string());
    let ly = p
        .motion
        .lyapunov_per_period
        .map_or("-inf".to_string(), |l| l.to_string());
    let mut out = String::new();
    for k in 0..p.intensity.len() {
        out.push_str(&format!(
            "{dir},{},{},{},{},{},{per},{ly}\n",
            p.value, p.flank[k], p.intensity[k], p.x[k], p.motion.impacts_per_period
        ));
    }
    out
}

/// One row per regime-map cell.
fn map_csv(r: &MapResult) -> String {
    let mut out = map_csv_header(r.units);
    for c in &r.cells {
        out.push_str(&map_cell_csv(c));
    }
    out
}

/// The header line of a map's CSV, for the axes' SI units.
fn map_csv_header(units: (&str, &str)) -> String {
    let u = |s: &str| {
        if s.is_empty() {
            "1".to_string()
        } else {
            s.replace('/', "_per_")
        }
    };
    format!(
        "x_{},y_{},class,impacts_per_period,period,lyapunov_per_period,max_abs_intensity_Ns,threshold_ratio\n",
        u(units.0),
        u(units.1)
    )
}

/// The CSV row of one map cell.
fn map_cell_csv(c: &Cell) -> String {
    let m = &c.motion;
    format!(
        "{},{},{},{},{},{},{},{}\n",
        c.x,
        c.y,
        serde_json::to_value(m.class)
            .expect("class")
            .as_str()
            .unwrap_or(""),
        m.impacts_per_period,
        m.period.map_or(String::new(), |n| n.to_string()),
        m.lyapunov_per_period
            .map_or("-inf".to_string(), |l| l.to_string()),
        m.max_abs_intensity,
        c.threshold_ratio
    )
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli) {
        Ok(out) => {
            let mut stdout = std::io::stdout().lock();
            if stdout.write_all(out.as_bytes()).is_err() {
                return ExitCode::from(1);
            }
            ExitCode::SUCCESS
        }
        Err(f) => {
            eprintln!("rattlelab: {}", f.message);
            ExitCode::from(f.code)
        }
    }
}
