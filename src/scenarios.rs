//! Running Moving AI (v1) and GPPC dynamic (v2) scenario files and checking every cost
//! against the stored optimum: the library side of `adfa scen` and of the benchmark tests.
//!
//! A cost matches when it is within one unit of the row's last printed digit of the stored
//! length, plus an allowance of 1e-9 per diagonal move for the √2 constant that generated the
//! 8-decimal files (see [`SQRT2_ALLOWANCE_PER_DIAGONAL`]). Stored length −1 (v2), or 0 with
//! start ≠ goal (v1), means "no path".

use adfa_grid_maps::movingai::{
    DynamicCommand, ScenKind, detect_scen_kind, parse_dynamic_scen, parse_scen, read_map,
    read_patches,
};
use adfa_grid_maps::{Cell, GridMap, GridSpace, Octile};
use adfa_search_core::{Engine, SearchParams, Target, ZeroHeuristic};
use serde::Serialize;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The search algorithm used to answer scenario queries.
#[derive(Copy, Clone, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Algo {
    /// A* with the octile (8-connected) or Manhattan (4-connected) heuristic.
    Astar,
    /// Dijkstra's algorithm (A* with a zero heuristic).
    Dijkstra,
    /// Weighted A*: f = g + ε·h, cost ≤ ε·optimal.
    Wastar,
}

/// A scenario that cannot be run: one line naming the file (and line) and the problem.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct ScenarioError(pub String);

impl From<adfa_grid_maps::ParseError> for ScenarioError {
    fn from(e: adfa_grid_maps::ParseError) -> Self {
        ScenarioError(e.to_string())
    }
}

impl From<adfa_search_core::SearchError> for ScenarioError {
    fn from(e: adfa_search_core::SearchError) -> Self {
        ScenarioError(e.to_string())
    }
}

impl ScenarioError {
    /// An error with this message.
    pub fn new(msg: impl Into<String>) -> Self {
        ScenarioError(msg.into())
    }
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

/// One loaded scenario file with its map(s) or patches, ready to run.
pub enum ScenarioFile {
    /// A Moving AI version-1 file and the maps it names.
    V1 {
        /// The queries.
        queries: Vec<adfa_grid_maps::movingai::ScenQuery>,
        /// Maps by base name.
        maps: HashMap<String, GridMap>,
    },
    /// A GPPC dynamic (version 2) file and its patches.
    Dynamic {
        /// The commands.
        scen: adfa_grid_maps::movingai::DynamicScenario,
        /// The patches.
        patches: adfa_grid_maps::movingai::PatchSet,
    },
}

impl ScenarioFile {
    /// Number of queries in the file.
    pub fn query_count(&self) -> u64 {
        match self {
            ScenarioFile::V1 { queries, .. } => queries.len() as u64,
            ScenarioFile::Dynamic { scen, .. } => scen
                .commands
                .iter()
                .filter(|c| matches!(c, DynamicCommand::Query { .. }))
                .count() as u64,
        }
    }
}

/// Where a v1 scen's map is: next to the scen file by base name, else at the scen's
/// relative path from its folder, else by base name one folder up (for `alt_scen/`-style
/// layouts). Returns the first candidate when none exists, for the error message.
fn find_map(dir: &Path, map_name: &str, base: &str) -> PathBuf {
    let candidates = [
        dir.join(base),
        dir.join(map_name),
        dir.join("..").join(base),
    ];
    candidates
        .iter()
        .find(|p| p.is_file())
        .unwrap_or(&candidates[0])
        .clone()
}

/// Reads a scenario file (v1 or v2, detected from its first line) and what it refers to.
///
/// # Errors
/// Unreadable or malformed files, missing maps, size mismatches: one line naming file and line.
pub fn load(path: &Path, map_override: Option<&Path>) -> Result<ScenarioFile, ScenarioError> {
    let bytes = std::fs::read(path)
        .map_err(|e| ScenarioError::new(format!("{}: cannot read: {e}", path.display())))?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|_| ScenarioError::new(format!("{}: not valid UTF-8 text", path.display())))?;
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
                    None => find_map(dir, &q.map_name, &name),
                };
                if !map_path.exists() {
                    return Err(ScenarioError::new(format!(
                        "{}:{}: map '{}' not found at {} (use --map)",
                        path.display(),
                        q.line,
                        q.map_name,
                        map_path.display()
                    )));
                }
                maps.insert(
                    name,
                    read_map(&map_path).map_err(|e| ScenarioError::new(e.to_string()))?,
                );
            }
            for q in &scen.queries {
                let grid = &maps[q.map_base_name()];
                if (q.map_width, q.map_height) != (grid.width(), grid.height()) {
                    return Err(ScenarioError::new(format!(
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
            Ok(ScenarioFile::V1 {
                queries: scen.queries,
                maps,
            })
        }
        ScenKind::Dynamic => {
            let scen = parse_dynamic_scen(text).map_err(|e| e.with_file(path))?;
            let patches = read_patches(&dir.join(&scen.patch_file))
                .map_err(|e| ScenarioError::new(e.to_string()))?;
            Ok(ScenarioFile::Dynamic { scen, patches })
        }
    }
}

/// Runs the searches of scenario files, keeping one engine for all queries.
pub struct Runner {
    algo: Algo,
    eps: f64,
    engine: Engine<Cell, f64>,
    path: Vec<Cell>,
}

impl Runner {
    /// A runner for `algo` (with weight `eps` for weighted A*).
    pub fn new(algo: Algo, eps: f64) -> Self {
        Runner {
            algo,
            eps,
            engine: Engine::new(),
            path: Vec::new(),
        }
    }

    /// Cost of the query, or `None` without a path; adds its statistics to `report`.
    /// Runs one query; adds its statistics to `report`.
    ///
    /// # Errors
    /// Search errors (none on well-formed grids).
    pub fn run_query(
        &mut self,
        grid: &GridMap,
        start: Cell,
        goal: Cell,
        report: &mut FileReport,
    ) -> Result<Option<UnitCost>, ScenarioError> {
        let space = GridSpace::eight(grid);
        let target = Target(goal);
        let o = match self.algo {
            Algo::Dijkstra => self
                .engine
                .search_into(
                    &space,
                    start,
                    &target,
                    &ZeroHeuristic,
                    &SearchParams::astar(),
                    &mut self.path,
                    &mut (),
                )
                .map_err(|e| ScenarioError::new(e.to_string()))?,
            Algo::Astar | Algo::Wastar => {
                let w = if self.algo == Algo::Wastar {
                    self.eps
                } else {
                    1.0
                };
                self.engine.search_into(
                    &space,
                    start,
                    &target,
                    &Octile::new(&space, goal),
                    &SearchParams::weighted(w),
                    &mut self.path,
                    &mut (),
                )?
            }
        };
        report.expansions += o.stats.expanded;
        report.search_seconds += o.stats.elapsed.as_secs_f64();
        Ok(o.status.is_found().then(|| unit_cost(grid, &self.path)))
    }
}

/// A path cost counted as `straight + diagonal·√2`.
#[derive(Copy, Clone, Debug)]
pub struct UnitCost {
    /// `straight + diagonal·√2`.
    pub value: f64,
    /// Number of diagonal moves.
    pub diagonals: u64,
}

/// Allowance per diagonal move for the √2 constant of the files' generator.
///
/// The 8-decimal ("new generation") Moving AI files were computed with a √2 of about nine
/// decimals: their lengths fall below the exact `straight + diagonal·√2` by about 4e-10 per
/// diagonal move, always in the same direction (measured on maze512-4-0, brc202d, arena2).
/// A different optimal path differs by far more (the closest distinct `a + b·√2` values with
/// coefficients under 1000 are ~3.6e-4 apart), so this allowance cannot hide a real mismatch.
pub const SQRT2_ALLOWANCE_PER_DIAGONAL: f64 = 1e-9;

/// The cost of a path of unit moves as `straight + diagonal·√2`, summed as two counts so
/// that it carries a single rounding (the stored optima of GPPC files have 13 decimals).
pub fn unit_cost(grid: &GridMap, path: &[Cell]) -> UnitCost {
    let (mut straight, mut diagonal) = (0u64, 0u64);
    for w in path.windows(2) {
        let (a, b) = (grid.xy(w[0]), grid.xy(w[1]));
        if a.0 != b.0 && a.1 != b.1 {
            diagonal += 1;
        } else {
            straight += 1;
        }
    }
    UnitCost {
        value: straight as f64 + diagonal as f64 * std::f64::consts::SQRT_2,
        diagonals: diagonal,
    }
}

/// Compares one result with the stored optimum and records it.
fn check(
    report: &mut FileReport,
    line: usize,
    start: (u32, u32),
    goal: (u32, u32),
    expected: Option<(f64, f64)>,
    found: Option<UnitCost>,
) {
    report.checked += 1;
    if found.is_none() {
        report.no_path += 1;
    }
    let ok = match (expected, found) {
        (None, None) => true,
        (Some((opt, tol)), Some(cost)) => {
            let err = (cost.value - opt).abs();
            report.max_abs_error = report.max_abs_error.max(err);
            let allowance = cost.diagonals as f64 * SQRT2_ALLOWANCE_PER_DIAGONAL;
            err <= tol * (1.0 + 1e-9) + allowance + 1e-12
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
                found: found.map(|c| c.value),
            });
        }
    }
}

fn cell_of(
    grid: &GridMap,
    file: &Path,
    line: usize,
    (x, y): (u32, u32),
    what: &str,
) -> Result<Cell, ScenarioError> {
    grid.free_cell(i64::from(x), i64::from(y))
        .map_err(|e| ScenarioError::new(format!("{}:{line}: {what} {e}", file.display())))
}

/// Runs every `every`-th query of a loaded file and checks it; `progress` is called once per
/// checked query.
///
/// # Errors
/// Queries outside the map or on obstacles, bad patch pastes: one line naming file and line.
pub fn run_file(
    file: &Path,
    loaded: ScenarioFile,
    every: u64,
    runner: &mut Runner,
    progress: &mut dyn FnMut(),
) -> Result<FileReport, ScenarioError> {
    let mut report = FileReport {
        file: file.display().to_string(),
        ..FileReport::default()
    };
    report.queries = loaded.query_count();
    let every = every.max(1);
    match loaded {
        ScenarioFile::V1 { queries, maps } => {
            report.kind = "v1".into();
            for (i, q) in queries.iter().enumerate() {
                if i as u64 % every != 0 {
                    continue;
                }
                let grid = &maps[q.map_base_name()];
                let expected = (!q.expects_no_path()).then_some((q.optimal, q.tolerance));
                let start = cell_of(grid, file, q.line, q.start, "start")?;
                let goal = cell_of(grid, file, q.line, q.goal, "goal")?;
                let found = runner.run_query(grid, start, goal, &mut report)?;
                check(&mut report, q.line, q.start, q.goal, expected, found);
                progress();
            }
        }
        ScenarioFile::Dynamic { scen, patches } => {
            report.kind = "dynamic".into();
            let mut grid = scen
                .initial_grid()
                .map_err(|e| ScenarioError::new(format!("{}: {e}", file.display())))?;
            let mut query_index = 0u64;
            for c in &scen.commands {
                match *c {
                    DynamicCommand::Paste {
                        patch, x, y, line, ..
                    } => {
                        patches.paste(patch, x, y, &mut grid).map_err(|e| {
                            ScenarioError::new(format!("{}:{line}: {e}", file.display()))
                        })?;
                    }
                    DynamicCommand::Query {
                        start,
                        goal,
                        optimal,
                        tolerance,
                        line,
                        ..
                    } => {
                        query_index += 1;
                        if (query_index - 1) % every != 0 {
                            continue;
                        }
                        let expected = (optimal >= 0.0).then_some((optimal, tolerance));
                        let s = cell_of(&grid, file, line, start, "start")?;
                        let g = cell_of(&grid, file, line, goal, "goal")?;
                        let found = runner.run_query(&grid, s, g, &mut report)?;
                        check(&mut report, line, start, goal, expected, found);
                        progress();
                    }
                }
            }
        }
    }
    Ok(report)
}
