//! `adfa demo`: the paper's experiment on the embedded demo map, with tables and pictures.

use super::output::{out, outln};
use super::{CliError, CliResult};
use crate::demo::{self, DemoConfig, DemoReport};
use crate::demo_map;
use adfa_grid_maps::GridMap;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `adfa demo`.
#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Directory for the SVG pictures and index.html.
    #[arg(long, default_value = "adfa-demo")]
    out: PathBuf,
    /// Seed of the dynamic experiment (where obstacles appear).
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Runs of the dynamic experiment (different event streams).
    #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=100))]
    runs: u64,
    /// Print one JSON object (the report) instead of the map and tables.
    #[arg(long)]
    json: bool,
}

impl DemoArgs {
    /// Refuses flags that would do nothing (before the demo writes anything).
    pub fn validate(&self, given: &super::Given) -> Result<(), CliError> {
        if given.has("max_cells") {
            return Err(super::inert(
                "--max-cells",
                "the demo plans on its embedded 320x200 map, which is never refused",
            ));
        }
        Ok(())
    }
}

pub fn run(args: DemoArgs) -> CliResult {
    let config = DemoConfig {
        seed: args.seed,
        runs: args.runs as usize,
        ..DemoConfig::default()
    };
    let report = demo::run(&config, &args.out).map_err(|e| CliError::new(e.to_string()))?;
    if args.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        out!("{}", text(&report, &demo_map::grid(), &args.out))?;
    }
    Ok(0)
}

/// The terminal output: map view, tables, walk summary and the files written.
pub fn text(report: &DemoReport, grid: &GridMap, out: &std::path::Path) -> String {
    let mut s = format!(
        "adfa demo: {}x{} map ({} m cells), body {} m x {} m, start {:?} 'S', goal {:?} 'G', walked trajectory '*'\n\n",
        report.map.width,
        report.map.height,
        report.map.resolution,
        report.map.body.0,
        report.map.body.1,
        report.map.start,
        report.map.goal
    );
    s.push_str(&map_view(
        grid,
        &report.walk.trajectory,
        report.map.start,
        report.map.goal,
    ));
    s.push_str("\nStatic plans (one query, no changes):\n");
    s.push_str(&report.static_table());
    s.push_str("\nADFA* improvements (anytime, no time limit):\n");
    s.push_str(&report.improvements_table());
    s.push_str(&format!(
        "\nDynamic experiment: {} runs from seed {}, {} cells per tick, splice {} (the paper splices to the goal), ARA*/ADFA* limited to {} ms per search, all on the map dilated for the body:\n",
        report.dynamic.runs,
        report.dynamic.seed,
        report.dynamic.step,
        report.dynamic.splice,
        report.dynamic.time_limit_ms
    ));
    s.push_str(&report.dynamic_table());
    s.push('\n');
    s.push_str(&report.walk_line());
    s.push_str(&format!(
        "\n\nwrote {} pictures and index.html to {}\n",
        report.files.len(),
        adfa_grid_maps::quote::path(out)
    ));
    s
}

/// `grid` downsampled to one character per 4 × 8 cells.
fn map_view(grid: &GridMap, path: &[(u32, u32)], start: (i64, i64), goal: (i64, i64)) -> String {
    let on_path: std::collections::HashSet<(u32, u32)> =
        path.iter().map(|&(x, y)| (x / 4, y / 8)).collect();
    let mut out = String::new();
    for by in 0..grid.height().div_ceil(8) {
        let line: String = (0..grid.width().div_ceil(4))
            .map(|bx| {
                let inside = |(x, y): (i64, i64)| x / 4 == i64::from(bx) && y / 8 == i64::from(by);
                if inside(start) {
                    return 'S';
                }
                if inside(goal) {
                    return 'G';
                }
                if on_path.contains(&(bx, by)) {
                    return '*';
                }
                let blocked = (0..8)
                    .flat_map(|dy| (0..4).map(move |dx| (bx * 4 + dx, by * 8 + dy)))
                    .filter(|&(x, y)| !grid.is_free_xy(i64::from(x), i64::from(y)))
                    .count();
                if blocked >= 8 { '#' } else { '.' }
            })
            .collect();
        out.push_str("  ");
        out.push_str(&line);
        out.push('\n');
    }
    out
}
