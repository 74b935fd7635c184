//! `adfa scen`: run Moving AI (v1) and GPPC dynamic (v2) scenario files and check every cost.

use super::args::parse_eps;
use super::{CliError, CliResult};
use crate::scenarios::Algo;
use crate::scenarios::{FileReport, Runner, ScenReport, load, run_file};
use clap::Args;
use std::io::IsTerminal;
use std::path::PathBuf;

/// Arguments of `adfa scen`.
#[derive(Args, Debug)]
pub struct ScenArgs {
    /// Scenario files (`.scen`, version 1 or GPPC version 2).
    #[arg(required = true)]
    files: Vec<PathBuf>,
    /// The map to use for every v1 file (default: the scen's map name, next to the scen file).
    #[arg(long)]
    map: Option<PathBuf>,
    /// Search algorithm (`wastar` will report mismatches: it is not optimal).
    #[arg(long, value_enum, default_value_t = Algo::Astar)]
    algo: Algo,
    /// Heuristic weight ε for `wastar`.
    #[arg(long, value_parser = parse_eps, default_value = "2.0")]
    eps: f64,
    /// Run only every K-th query of each file (K ≥ 1).
    #[arg(long, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

pub fn run(args: ScenArgs) -> CliResult {
    let mut loaded = Vec::with_capacity(args.files.len());
    let mut total = 0;
    for f in &args.files {
        let l = load(f, args.map.as_deref()).map_err(|e| CliError::new(e.0))?;
        total += l.query_count().div_ceil(args.every);
        loaded.push((f.clone(), l));
    }
    let progress = if !args.json && std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(total)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut runner = Runner::new(args.algo, args.eps);
    let mut report = ScenReport {
        algo: format!("{:?}", args.algo).to_lowercase(),
        ..ScenReport::default()
    };
    for (file, l) in loaded {
        let r = run_file(&file, l, args.every, &mut runner, &mut || progress.inc(1))
            .map_err(|e| CliError::new(e.0))?;
        if !args.json {
            progress.suspend(|| print_file(&r));
        }
        report.files += 1;
        report.queries += r.queries;
        report.checked += r.checked;
        report.mismatches += r.mismatches;
        report.no_path += r.no_path;
        report.expansions += r.expansions;
        report.search_seconds += r.search_seconds;
        report.max_abs_error = report.max_abs_error.max(r.max_abs_error);
        report.per_file.push(r);
    }
    progress.finish_and_clear();
    if args.json {
        println!("{}", serde_json::to_string(&report)?);
    } else {
        println!(
            "total: {} files, {} queries, {} checked, {} mismatches, {} without path, {} expansions, {:.3} s search, max |error| {:.3e} ({})",
            report.files,
            report.queries,
            report.checked,
            report.mismatches,
            report.no_path,
            report.expansions,
            report.search_seconds,
            report.max_abs_error,
            report.algo
        );
    }
    Ok(if report.mismatches == 0 { 0 } else { 1 })
}

fn print_file(r: &FileReport) {
    println!(
        "{}: {} queries, {} checked, {} mismatches, {} without path, {} expansions, {:.3} s",
        r.file, r.queries, r.checked, r.mismatches, r.no_path, r.expansions, r.search_seconds
    );
    for m in &r.mismatch_examples {
        println!(
            "  mismatch line {}: ({},{}) -> ({},{}) expected {:?}, found {:?}",
            m.line, m.start[0], m.start[1], m.goal[0], m.goal[1], m.expected, m.found
        );
    }
}
