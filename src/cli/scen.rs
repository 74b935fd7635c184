//! `adfa scen`: run Moving AI (v1) and GPPC dynamic (v2) scenario files and check every cost.

use super::args::parse_eps;
use super::plan::Algo;
use super::{CliError, CliResult};
use adfa_grid_maps::movingai::{
    DynamicCommand, ScenKind, detect_scen_kind, parse_dynamic_scen, parse_scen, read_map,
    read_patches,
};
use adfa_grid_maps::{Cell, GridMap, GridSpace, Octile};
use adfa_search_core::{Engine, SearchParams, Target, ZeroHeuristic};
use clap::Args;
use serde::Serialize;
use std::collections::HashMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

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

/// A query whose cost disagrees with the stored optimum.
#[derive(Serialize, Debug, Clone)]
pub struct Mismatch {
    /// Line in the scen file.
    pub line: usize,
    /// Start `[x, y]`.
    pub start: [u32; 2],
    /// Goal `[x, y]`.
    pub goal: [u32; 2],
    /// The stored optimum (`null`: no path expected).
    pub expected: Option<f64>,
    /// Our cost (`null`: no path found).
    pub found: Option<f64>,
}

/// Totals of one scenario file.
#[derive(Serialize, Debug, Default, Clone)]
pub struct FileReport {
    /// The file.
    pub file: String,
    /// `v1` or `dynamic`.
    pub kind: String,
    /// Queries in the file.
    pub queries: u64,
    /// Queries run and checked.
    pub checked: u64,
    /// Checked queries whose cost disagreed.
    pub mismatches: u64,
    /// Checked queries without a path (as expected or not).
    pub no_path: u64,
    /// Expansions over the checked queries.
    pub expansions: u64,
    /// Search time over the checked queries (seconds).
    pub search_seconds: f64,
    /// Largest |cost − stored optimum| over the checked queries that have both.
    pub max_abs_error: f64,
    /// Up to 20 mismatching queries.
    pub mismatch_examples: Vec<Mismatch>,
}

/// Totals of an `adfa scen` run (the `--json` object).
#[derive(Serialize, Debug, Default)]
pub struct ScenReport {
    /// Files run.
    pub files: u64,
    /// Queries in all files.
    pub queries: u64,
    /// Queries checked.
    pub checked: u64,
    /// Mismatches.
    pub mismatches: u64,
    /// Checked queries without a path.
    pub no_path: u64,
    /// Expansions.
    pub expansions: u64,
    /// Search time (seconds).
    pub search_seconds: f64,
    /// Largest absolute cost error.
    pub max_abs_error: f64,
    /// Algorithm.
    pub algo: String,
    /// Per-file totals.
    pub per_file: Vec<FileReport>,
}

/// One loaded scenario file, ready to run.
enum Loaded {
    V1 { queries: Vec<adfa_grid_maps::movingai::ScenQuery>, maps: HashMap<String, GridMap> },
    Dynamic {
        scen: adfa_grid_maps::movingai::DynamicScenario,
        patches: adfa_grid_maps::movingai::PatchSet,
    },
}

impl Loaded {
    fn query_count(&self) -> u64 {
        match self {
            Loaded::V1 { queries, .. } => queries.len() as u64,
            Loaded::Dynamic { scen, .. } => scen
                .commands
                .iter()
                .filter(|c| matches!(c, DynamicCommand::Query { .. }))
                .count() as u64,
        }
    }
}

fn load(path: &Path, map_override: Option<&Path>) -> Result<Loaded, CliError> {
    let bytes = std::fs::read(path)
        .map_err(|e| CliError::new(format!("{}: cannot read: {e}", path.display())))?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|_| CliError::new(format!("{}: not valid UTF-8 text", path.display())))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    match detect_scen_kind(text) {
        ScenKind::V1 => {
            let scen = parse_scen(text).map_err(|e| e.with_file(path))?;
            let mut maps = HashMap::new();
            for q in &scen.queries {
                let name = q.map_base_name().to_string();
                if maps.contains_key(&name) {
                    continue;
                }
                let map_path = match map_override {
                    Some(m) => m.to_path_buf(),
                    None => dir.join(&name),
                };
                if !map_path.exists() {
                    return Err(CliError::new(format!(
                        "{}:{}: map '{}' not found at {} (use --map)",
                        path.display(),
                        q.line,
                        q.map_name,
                        map_path.display()
                    )));
                }
                maps.insert(name, read_map(&map_path)?);
            }
            for q in &scen.queries {
                let grid = &maps[q.map_base_name()];
                if (q.map_width, q.map_height) != (grid.width(), grid.height()) {
                    return Err(CliError::new(format!(
                        "{}:{}: query is for a {}x{} map but {} is {}x{}",
                        path.display(),
                        q.line,
                        q.map_width,
                        q.map_height,
                        q.map_name,
                        grid.width(),
                        grid.height()
                    )));
                }
            }
            Ok(Loaded::V1 { queries: scen.queries, maps })
        }
        ScenKind::Dynamic => {
            let scen = parse_dynamic_scen(text).map_err(|e| e.with_file(path))?;
            let patches = read_patches(&dir.join(&scen.patch_file))?;
            Ok(Loaded::Dynamic { scen, patches })
        }
    }
}

/// Runs the searches of the scenario files; the reusable part of the command.
struct Runner {
    algo: Algo,
    eps: f64,
    engine: Engine<Cell, f64>,
    path: Vec<Cell>,
}

impl Runner {
    /// Cost of the query, or `None` without a path; adds its statistics to `report`.
    fn run(
        &mut self,
        grid: &GridMap,
        start: Cell,
        goal: Cell,
        report: &mut FileReport,
    ) -> Result<Option<f64>, CliError> {
        let space = GridSpace::eight(grid);
        let target = Target(goal);
        let o = match self.algo {
            Algo::Dijkstra => self.engine.search_into(
                &space, start, &target, &ZeroHeuristic, &SearchParams::astar(), &mut self.path,
                &mut (),
            )?,
            Algo::Astar | Algo::Wastar => {
                let w = if self.algo == Algo::Wastar { self.eps } else { 1.0 };
                self.engine.search_into(
                    &space, start, &target, &Octile::new(&space, goal),
                    &SearchParams::weighted(w), &mut self.path, &mut (),
                )?
            }
        };
        report.expansions += o.stats.expanded;
        report.search_seconds += o.stats.elapsed.as_secs_f64();
        Ok(if o.status.is_found() { o.cost } else { None })
    }
}

/// Compares one result with the stored optimum and records it.
fn check(
    report: &mut FileReport,
    line: usize,
    start: (u32, u32),
    goal: (u32, u32),
    expected: Option<(f64, f64)>,
    found: Option<f64>,
) {
    report.checked += 1;
    if found.is_none() {
        report.no_path += 1;
    }
    let ok = match (expected, found) {
        (None, None) => true,
        (Some((opt, tol)), Some(cost)) => {
            let err = (cost - opt).abs();
            report.max_abs_error = report.max_abs_error.max(err);
            err <= tol * (1.0 + 1e-9) + 1e-12
        }
        _ => false,
    };
    if !ok {
        report.mismatches += 1;
        if report.mismatch_examples.len() < 20 {
            report.mismatch_examples.push(Mismatch {
                line,
                start: [start.0, start.1],
                goal: [goal.0, goal.1],
                expected: expected.map(|e| e.0),
                found,
            });
        }
    }
}

fn cell_of(grid: &GridMap, file: &Path, line: usize, (x, y): (u32, u32), what: &str) -> Result<Cell, CliError> {
    grid.free_cell(i64::from(x), i64::from(y))
        .map_err(|e| CliError::new(format!("{}:{line}: {what} {e}", file.display())))
}

fn run_file(
    file: &Path,
    loaded: Loaded,
    every: u64,
    runner: &mut Runner,
    progress: &indicatif::ProgressBar,
) -> Result<FileReport, CliError> {
    let mut report = FileReport { file: file.display().to_string(), ..FileReport::default() };
    report.queries = loaded.query_count();
    match loaded {
        Loaded::V1 { queries, maps } => {
            report.kind = "v1".into();
            for (i, q) in queries.iter().enumerate() {
                if i as u64 % every != 0 {
                    continue;
                }
                let grid = &maps[q.map_base_name()];
                let expected = (!q.expects_no_path()).then_some((q.optimal, q.tolerance));
                let start = cell_of(grid, file, q.line, q.start, "start")?;
                let goal = cell_of(grid, file, q.line, q.goal, "goal")?;
                let found = runner.run(grid, start, goal, &mut report)?;
                check(&mut report, q.line, q.start, q.goal, expected, found);
                progress.inc(1);
            }
        }
        Loaded::Dynamic { scen, patches } => {
            report.kind = "dynamic".into();
            let mut grid = scen.initial_grid()?;
            let mut query_index = 0u64;
            for c in &scen.commands {
                match *c {
                    DynamicCommand::Paste { patch, x, y, line, .. } => {
                        patches.paste(patch, x, y, &mut grid).map_err(|e| {
                            CliError::new(format!("{}:{line}: {e}", file.display()))
                        })?;
                    }
                    DynamicCommand::Query { start, goal, optimal, tolerance, line, .. } => {
                        query_index += 1;
                        if (query_index - 1) % every != 0 {
                            continue;
                        }
                        let expected = (optimal >= 0.0).then_some((optimal, tolerance));
                        let s = cell_of(&grid, file, line, start, "start")?;
                        let g = cell_of(&grid, file, line, goal, "goal")?;
                        let found = runner.run(&grid, s, g, &mut report)?;
                        check(&mut report, line, start, goal, expected, found);
                        progress.inc(1);
                    }
                }
            }
        }
    }
    Ok(report)
}

pub fn run(args: ScenArgs) -> CliResult {
    let mut loaded = Vec::with_capacity(args.files.len());
    let mut total = 0;
    for f in &args.files {
        let l = load(f, args.map.as_deref())?;
        total += l.query_count().div_ceil(args.every);
        loaded.push((f.clone(), l));
    }
    let progress = if !args.json && std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(total)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut runner = Runner { algo: args.algo, eps: args.eps, engine: Engine::new(), path: Vec::new() };
    let mut report = ScenReport { algo: format!("{:?}", args.algo).to_lowercase(), ..ScenReport::default() };
    for (file, l) in loaded {
        let r = run_file(&file, l, args.every, &mut runner, &progress)?;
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
