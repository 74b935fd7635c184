//! The `adfa` command line: `demo`, `plan`, `scen` (and, as the issues land, `replay`).
//!
//! Every command returns an exit code: 0 success, 1 a check failed (benchmark mismatches),
//! 2 bad input. Errors are printed as one line on stderr, never as a panic.

mod args;
mod demo;
mod plan;
mod replay;
mod scen;

use clap::{Parser, Subcommand};
use std::ffi::OsString;
use std::fmt;

/// A command-line failure: one line for stderr, exit code 2.
#[derive(Debug)]
pub struct CliError(pub String);

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CliError {}

impl CliError {
    /// An error with this message.
    pub fn new(msg: impl Into<String>) -> Self {
        CliError(msg.into())
    }
}

macro_rules! from_error {
    ($($t:ty),*) => {$(
        impl From<$t> for CliError {
            fn from(e: $t) -> Self {
                CliError(e.to_string())
            }
        }
    )*};
}
from_error!(
    adfa_search_core::SearchError,
    adfa_grid_maps::GridError,
    adfa_grid_maps::movingai::ParseError,
    serde_json::Error
);

/// Result of a command: its exit code, or an error (exit 2).
pub type CliResult = Result<i32, CliError>;

#[derive(Parser, Debug)]
#[command(
    name = "adfa",
    version,
    about = "Anytime, footprint-aware, incremental path planning"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    /// Largest map (padded cells, `(width+2)·(height+2)`) any command loads; graphs count 4
    /// cells per node or edge, lattice plans 16 per map cell. Larger inputs are refused before
    /// allocation. Default: a quarter of the tightest memory limit (cgroup, address space,
    /// physical memory) at 32 bytes per cell.
    #[arg(long, global = true, allow_hyphen_values = true, value_parser = parse_max_cells)]
    max_cells: Option<u64>,
}

/// Parses `--max-cells`: a whole number ≥ 1 (clamped to the 2^32 cells a grid can have).
fn parse_max_cells(s: &str) -> Result<u64, String> {
    match s.trim().parse::<u64>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!("expected a whole number of cells >= 1, got '{s}'")),
    }
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Plan on the embedded demo map and show the result.
    Demo(demo::DemoArgs),
    /// Plan one path on a Moving AI map.
    Plan(plan::PlanArgs),
    /// Run Moving AI / GPPC scenario files and check every cost against the stored optimum.
    Scen(scen::ScenArgs),
    /// Replay the paper's dynamic experiment: a robot walks while obstacles appear.
    Replay(replay::ReplayArgs),
}

/// A clap error as one line: its message lines up to the usage, joined, without tips.
fn one_line(text: &str) -> String {
    let parts: Vec<&str> = text
        .lines()
        .map(str::trim)
        .take_while(|l| !l.starts_with("Usage:") && !l.starts_with("For more information"))
        .filter(|l| !l.is_empty() && !l.starts_with("tip:"))
        .collect();
    let line = parts.join(" ");
    let line = line.trim_start_matches("error: ");
    if line.is_empty() {
        "invalid arguments".to_string()
    } else {
        line.to_string()
    }
}

/// Parses `args` (program name first), runs the command and returns the exit code.
pub fn main_with_args<I, T>(args: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                print!("{e}");
                return 0;
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                eprint!("{e}");
                return 2;
            }
            eprintln!("adfa: {}", one_line(&e.to_string()));
            return 2;
        }
    };
    let limits = cli
        .max_cells
        .map_or_else(crate::memory::default_limits, adfa_grid_maps::Limits::new);
    let result = match cli.command {
        Command::Demo(a) => demo::run(a),
        Command::Plan(a) => plan::run(a, &limits),
        Command::Scen(a) => scen::run(a, &limits),
        Command::Replay(a) => replay::run(a, &limits),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            let msg = e.to_string().replace('\n', " ");
            eprintln!("adfa: {msg}");
            2
        }
    }
}
