//! `adfa replay --footprint LxW --resolution R --lattice`: the replay's algorithms over the
//! footprint lattice ([`crate::replay::run_lattice`]).

use super::output::outln;
use super::{CliError, CliResult};
use crate::replay::{self, Query, ReplayConfig};
use adfa_footprint::Footprint;
use adfa_grid_maps::{GridMap, quote};
use std::path::Path;

/// How the report is printed.
pub(super) struct Output<'a> {
    pub json: bool,
    pub tables: Option<&'a str>,
    pub scen: &'a Path,
}

pub(super) fn run(
    fp_text: &str,
    resolution: f64,
    grid: &GridMap,
    picked: &[Query],
    config: &ReplayConfig,
    out: &Output<'_>,
) -> CliResult {
    let fp = Footprint::parse(fp_text, resolution)
        .map_err(|e| CliError::new(format!("--footprint: {e}")))?;
    let r =
        replay::run_lattice(grid, picked, config, &fp).map_err(|e| CliError::new(e.to_string()))?;
    if !r.skipped.is_empty() {
        eprintln!(
            "replay: {} of {} queries left out (no free pose of the body at the start or goal, or no path): {:?}",
            r.skipped.len(),
            picked.len(),
            r.skipped
        );
    }
    let report = r.report;
    if out.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        outln!(
            "replay on the lattice: body {fp_text} m at {resolution} m, {} queries of {}, step {} moves, sensor {}, seed {}",
            picked.len() - r.skipped.len(),
            quote::path(out.scen),
            config.step,
            config.sensor,
            config.seed
        )?;
        outln!("{report}")?;
        if let Some(other) = out.tables {
            let base = config.algos[0].as_str();
            match report.paper_tables(base, other) {
                Some(t) => outln!("{t}")?,
                None => {
                    return Err(CliError::new(format!("--tables {other}: not among --algo")));
                }
            }
        }
    }
    Ok(if report.invalid_paths.values().all(|&n| n == 0) {
        0
    } else {
        1
    })
}
