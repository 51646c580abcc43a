//! The `rattlelab` command line: JSON scenario in, one JSON object (or CSV) out.
//!
//! Exit status: 0 on success, 2 for bad input (a message on stderr names the field and its
//! allowed range; nothing on stdout), 1 when a valid run cannot finish (event budget).

// The command line is native only (clap, files, processes); on wasm32 this target is empty so
// that `cargo test --target wasm32-unknown-unknown` can build the crate's other targets.
#![cfg_attr(target_arch = "wasm32", no_main)]
#![cfg(not(target_arch = "wasm32"))]

use clap::{Parser, Subcommand};
use rattlelab::error::{Error, ParamError};
use rattlelab::model::gearbox::Gearbox;
use rattlelab::noise::gearbox::{
    calibrate_k as calibrate_k_for, evaluate, worst_db_for_k, GearboxNoise,
};
use rattlelab::report::SimulationReport;
use rattlelab::scenario::{self, Scenario};
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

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
        /// Compute the k that puts the worst-case total at this level (dB) and report with it.
        #[arg(long, value_name = "DB")]
        calibrate_k: Option<f64>,
    },
    /// Print a preset scenario or gearbox shipped with the tool (`table1`, `table2-gearbox`, ...).
    Preset {
        /// Preset name; `list` prints the names.
        name: String,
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
        Command::Simulate { scenario, csv } => {
            let s = Scenario::from_json(&read_input(&scenario)?)?;
            let sim = rattlelab::simulate(&s)?;
            let report = SimulationReport::from(&sim);
            Ok(if csv {
                report.impacts_csv()
            } else {
                serde_json::to_string_pretty(&report).expect("report serialises") + "\n"
            })
        }
        Command::Gearbox {
            gearbox,
            csv,
            calibrate_k,
        } => {
            let mut g = Gearbox::from_json(&read_input(&gearbox)?)?;
            let mut result = evaluate(&g)?;
            let mut calibration = None;
            if let Some(target) = calibrate_k {
                let k = calibrate_k_for(&result, g.l_basic, target).ok_or_else(|| Failure {
                    code: 2,
                    message: format!(
                        "--calibrate-k {target}: no k ≥ 0 reaches {target} dB (the worst case is \
                         {:.2} dB with k = 0, or no idler impacts)",
                        worst_db_for_k(&result, 0.0, g.l_basic)
                    ),
                })?;
                g.k = k;
                result = evaluate(&g)?;
                calibration = Some(serde_json::json!({ "k": k, "target_db": target }));
            }
            if csv {
                return Ok(gearbox_csv(&result));
            }
            let mut v = serde_json::to_value(&result).expect("result serialises");
            v["k"] = serde_json::json!(g.k);
            v["l_basic"] = serde_json::json!(g.l_basic);
            if let Some(c) = calibration {
                v["calibration"] = c;
            }
            Ok(serde_json::to_string_pretty(&v).expect("serialises") + "\n")
        }
        Command::Preset { name } => {
            let all = scenario::PRESETS.iter().chain(scenario::GEARBOX_PRESETS);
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
        Command::Plot {
            scenario,
            output,
            periods,
            width,
            height,
        } => {
            let s = Scenario::from_json(&read_input(&scenario)?)?;
            let svg = rattlelab::chart::time_response_svg(&s, periods, width, height)?;
            std::fs::write(&output, svg).map_err(|e| Failure {
                code: 1,
                message: format!("cannot write {}: {e}", output.display()),
            })?;
            Ok(String::new())
        }
    }
}

/// One row per working speed and rattling idler.
fn gearbox_csv(r: &GearboxNoise) -> String {
    let mut out = String::from(
        "speed,ratio,total_dB,stage,name,max_abs_intensity_Ns,level_dB,impacts_per_period,period\n",
    );
    for s in &r.speeds {
        for i in &s.idlers {
            out.push_str(&format!(
                "{},{},{},{},{},{},{},{},{}\n",
                s.speed,
                s.ratio,
                s.total_db,
                i.stage,
                i.name,
                i.max_abs_intensity,
                i.level_db,
                i.impacts_per_period,
                i.period.map_or(String::new(), |p| p.to_string())
            ));
        }
    }
    out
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
