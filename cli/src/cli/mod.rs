//! The `adfa` command line: `demo`, `plan`, `scen`, `replay` and `map`.
//!
//! Every command returns an exit code: 0 success, 1 a check failed (benchmark mismatches),
//! 2 bad input (or output that cannot be written). Errors are printed as one line on stderr,
//! never as a panic; all output goes through the `output` module (see there for a closed pipe).

pub mod args;
mod demo;
pub(crate) mod map;
mod output;
mod plan;
mod profile;
mod replay;
mod replay_lattice;
mod scen;
mod smooth;

use clap::parser::ValueSource;
use clap::{CommandFactory, FromArgMatches, Parser, Subcommand};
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
pub use plan::{
    ImprovementReport, MAX_LEVEL, PlanReport, parse_connectivity, parse_non_negative,
    parse_positive,
};
pub use smooth::SmoothedReport;

from_error!(
    adfa_search_core::SearchError,
    adfa_grid_maps::GridError,
    adfa_grid_maps::movingai::ParseError,
    serde_json::Error
);

/// The flags typed on the command line (not defaulted), by clap id (the field name, e.g.
/// `eps_schedule`): what the commands' `validate` checks for flags that would do nothing.
#[derive(Debug, Default, Clone)]
pub struct Given(Vec<String>);

impl Given {
    /// The flags of `matches` (and of its subcommand's matches) set on the command line.
    pub fn from_matches(matches: &clap::ArgMatches) -> Self {
        let mut ids = Vec::new();
        let mut collect = |m: &clap::ArgMatches| {
            for id in m.ids() {
                if m.value_source(id.as_str()) == Some(ValueSource::CommandLine) {
                    ids.push(id.as_str().to_string());
                }
            }
        };
        collect(matches);
        if let Some((_, sub)) = matches.subcommand() {
            collect(sub);
        }
        Given(ids)
    }

    /// Whether the flag with clap id `id` was typed.
    pub fn has(&self, id: &str) -> bool {
        self.0.iter().any(|g| g == id)
    }
}

/// An inert-flag error: `flag` would do nothing; `hint` says what makes it meaningful.
pub(crate) fn inert(flag: &str, hint: &str) -> CliError {
    CliError::new(format!("{flag} would do nothing here: {hint}"))
}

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
    /// Plan on the embedded demo map (or --map) and show the result.
    Demo(demo::DemoArgs),
    /// Plan one path on a Moving AI map.
    Plan(plan::PlanArgs),
    /// Run Moving AI / GPPC scenario files and check every cost against the stored optimum.
    Scen(scen::ScenArgs),
    /// Replay the paper's dynamic experiment: a robot walks while obstacles appear.
    Replay(replay::ReplayArgs),
    /// Inspect a map, or convert between ROS map_server YAML and Moving AI `.map`.
    Map(map::MapArgs),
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
    let parsed = Cli::command()
        .try_get_matches_from(args)
        .and_then(|m| Cli::from_arg_matches(&m).map(|cli| (cli, Given::from_matches(&m))));
    let (cli, given) = match parsed {
        Ok(p) => p,
        Err(e) => {
            use clap::error::ErrorKind;
            if matches!(e.kind(), ErrorKind::DisplayHelp | ErrorKind::DisplayVersion) {
                return match output::print(&e.to_string()) {
                    Ok(()) => 0,
                    Err(e) => {
                        output::error_line(&e.0);
                        2
                    }
                };
            }
            if e.kind() == ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand {
                output::eprint_raw(&e.to_string());
                return 2;
            }
            output::error_line(&one_line(&e.to_string()));
            return 2;
        }
    };
    let limits = cli
        .max_cells
        .map_or_else(crate::memory::default_limits, adfa_grid_maps::Limits::new);
    // Every command checks its flags before any work: one that would do nothing is an error.
    let result = match cli.command {
        Command::Demo(a) => a.validate(&given).and_then(|()| demo::run(a, &limits)),
        Command::Plan(a) => a.validate(&given).and_then(|()| plan::run(a, &limits)),
        Command::Scen(a) => a.validate(&given).and_then(|()| scen::run(a, &limits)),
        Command::Replay(a) => a.validate(&given).and_then(|()| replay::run(a, &limits)),
        Command::Map(a) => map::run(a, &limits),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            output::error_line(&e.0);
            2
        }
    }
}
