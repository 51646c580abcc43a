//! The `rattlelab` command line: JSON scenario in, one JSON object (or CSV) out.
//!
//! Exit status: 0 on success, 2 for bad input (a message on stderr names the field and its
//! allowed range; nothing on stdout), 1 when a valid run cannot finish (event budget).

use clap::{Parser, Subcommand};
use rattlelab::error::{Error, ParamError};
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
    /// Print a preset scenario shipped with the tool (`table1`, ...).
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
        Command::Preset { name } => {
            if name == "list" {
                return Ok(scenario::PRESETS
                    .iter()
                    .map(|(n, _)| format!("{n}\n"))
                    .collect());
            }
            scenario::preset(&name)
                .map(str::to_string)
                .ok_or_else(|| Failure {
                    code: 2,
                    message: format!(
                        "unknown preset `{name}`; known presets: {}",
                        scenario::PRESETS
                            .iter()
                            .map(|(n, _)| *n)
                            .collect::<Vec<_>>()
                            .join(", ")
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
