//! `adfa scen`: run Moving AI (v1) and GPPC dynamic (v2) scenario files and check every cost.
//!
//! The algorithm names come from the registry ([`Algorithm`], [`SCEN_ALGOS`]), but the
//! queries run on one kept search engine over the plain grid, not on
//! [`GridPlanner`](adfa::planner::GridPlanner): scen measures static one-shot A*-family
//! searches at full speed, and the planner's layered space costs more per expansion (the
//! same 1,034,552 expansions on `arena2.map.scen --every 5`: 831.8 M instructions in the
//! searches on the engine, 1,059.9 M on one planner per map, +27%).

use super::args::parse_eps;
use super::output::outln;
use super::{CliError, CliResult};
use crate::scenarios::{
    FileReport, LoadOptions, MAX_JOBS, MapCache, RunOptions, SCEN_ALGOS, ScenReport, load_in,
    run_files, worker_plan,
};
use adfa::planner::Algorithm;
use adfa_grid_maps::Limits;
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
    /// A further folder where map columns are looked up (besides each scen's folder and its
    /// parent; absolute columns and columns resolving elsewhere are refused).
    #[arg(long)]
    map_dir: Option<PathBuf>,
    /// Search algorithm (`wastar` will report mismatches: it is not optimal).
    #[arg(long, default_value = "astar", value_parser = parse_scen_algo)]
    algo: Algorithm,
    /// Heuristic weight ε for `wastar`.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_eps, default_value = "2.0")]
    eps: f64,
    /// Run only every K-th query of each file (K ≥ 1).
    #[arg(long, allow_hyphen_values = true, default_value_t = 1, value_parser = clap::value_parser!(u64).range(1..))]
    every: u64,
    /// Worker threads (default: one per core). Files and the queries within them run in
    /// parallel; the report is the same as with `--jobs 1` but for the timings.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_jobs)]
    jobs: Option<usize>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
}

impl ScenArgs {
    /// Refuses flags that would do nothing, before any file is read (`--map` with a
    /// version-2 file is refused by the loader, which knows the file's kind).
    pub fn validate(&self, given: &super::Given) -> Result<(), CliError> {
        if given.has("eps") && self.algo != Algorithm::Wastar {
            return Err(super::inert("--eps", "it is the weight of --algo wastar"));
        }
        Ok(())
    }
}

/// Parses `--algo`: one of [`SCEN_ALGOS`].
fn parse_scen_algo(s: &str) -> Result<Algorithm, String> {
    super::args::parse_algo_among(
        s,
        &SCEN_ALGOS,
        "scen",
        ": scenario queries are one-shot searches checked against stored optima",
    )
}

/// Parses a worker count: 1 to [`MAX_JOBS`].
fn parse_jobs(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if (1..=MAX_JOBS).contains(&n) => Ok(n),
        _ => Err(format!(
            "expected a whole number of threads from 1 to {MAX_JOBS}, got '{s}'"
        )),
    }
}

pub fn run(args: ScenArgs, limits: &Limits) -> CliResult {
    let mut loaded = Vec::with_capacity(args.files.len());
    let mut total = 0;
    let mut cache = MapCache::new();
    let load_opts = LoadOptions {
        map: args.map.as_deref(),
        map_dir: args.map_dir.as_deref(),
    };
    for f in &args.files {
        let l = load_in(f, &load_opts, limits, &mut cache).map_err(|e| CliError::new(e.0))?;
        total += l.query_count().div_ceil(args.every);
        loaded.push((f.clone(), l));
    }
    let progress = if !args.json && std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(total)
    } else {
        indicatif::ProgressBar::hidden()
    };
    // Fit the workers into memory (the maps are loaded and counted as in use already).
    let wanted = args
        .jobs
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
    let plan = worker_plan(&loaded, wanted, &crate::memory::MemoryInfo::probe())
        .map_err(|e| CliError::new(e.0))?;
    if plan.workers < plan.wanted {
        progress.suspend(|| {
            eprintln!(
                "adfa: memory: running {} workers instead of {} ({} MB each)",
                plan.workers,
                plan.wanted,
                plan.per_worker.div_ceil(1 << 20)
            );
        });
    }
    let opts = RunOptions {
        algo: args.algo,
        eps: args.eps,
        every: args.every,
        jobs: plan.workers,
    };
    let (reports, failure) =
        run_files(&loaded, &opts, &|| progress.inc(1)).map_err(|e| CliError::new(e.0))?;
    drop(loaded);
    let mut report = ScenReport {
        algo: args.algo.as_str().to_string(),
        ..ScenReport::default()
    };
    for r in reports {
        if !args.json {
            progress.suspend(|| print_file(&r))?;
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
    if let Some(e) = failure {
        progress.finish_and_clear();
        return Err(CliError::new(e.0));
    }
    progress.finish_and_clear();
    if args.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        outln!(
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
        )?;
    }
    Ok(if report.mismatches == 0 { 0 } else { 1 })
}

fn print_file(r: &FileReport) -> Result<(), CliError> {
    outln!(
        "{}: {} queries, {} checked, {} mismatches, {} without path, {} expansions, {:.3} s",
        adfa_grid_maps::quote::escaped(&r.file),
        r.queries,
        r.checked,
        r.mismatches,
        r.no_path,
        r.expansions,
        r.search_seconds
    )?;
    for m in &r.mismatch_examples {
        outln!(
            "  mismatch line {}: ({},{}) -> ({},{}) expected {:?}, found {:?}",
            m.line,
            m.start[0],
            m.start[1],
            m.goal[0],
            m.goal[1],
            m.expected,
            m.found
        )?;
    }
    Ok(())
}
