//! Running Moving AI (v1) and GPPC dynamic (v2) scenario files and checking every cost
//! against the stored optimum: the library side of `adfa scen` and of the benchmark tests.
//!
//! A cost matches when it is within one unit of the row's last printed digit of the stored
//! length, plus an allowance of 1e-9 per diagonal move for the √2 constant that generated the
//! 8-decimal files (see [`SQRT2_ALLOWANCE_PER_DIAGONAL`]). Stored length −1 (v2), or 0 with
//! start ≠ goal (v1), means "no path".
//!
//! [`run_files`] runs many files on a pool of worker threads (one engine per thread), in
//! parallel over files and over the queries of each file: v1 queries in chunks of
//! [`CHUNK`], dynamic (v2) queries in chunks within each run of queries between two pastes
//! (the pastes themselves are applied in file order). Partial reports are merged in query
//! order, so every report is identical to a sequential run's except the timing fields
//! (`search_seconds`).

use adfa::planner::Algorithm;
use adfa_grid_maps::movingai::{
    DynamicCommand, ScenKind, ScenQuery, detect_scen_kind, parse_dynamic_scen_with, parse_scen,
    read_map_with, read_patches_with,
};
use adfa_grid_maps::{Cell, GridMap, GridSpace, Limits, Octile};
use adfa_search_core::{Engine, SearchParams, Target, ZeroHeuristic};
use rayon::prelude::*;
use serde::Serialize;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The algorithms that answer scenario queries (one-shot searches, as the benchmark's
/// stored optima are for): `astar` (octile heuristic), `dijkstra` and `wastar`.
pub const SCEN_ALGOS: [Algorithm; 3] = [Algorithm::Astar, Algorithm::Dijkstra, Algorithm::Wastar];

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
        /// The distinct maps the queries name, each resolved to one file (shared with the
        /// other files of the run through a [`MapCache`]).
        maps: Vec<Arc<GridMap>>,
        /// For each query, its map's index in `maps`.
        map_of: Vec<usize>,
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

    /// A v1 file whose queries all use `grid` (for callers that built the map themselves).
    pub fn v1_on(queries: Vec<ScenQuery>, grid: GridMap) -> Self {
        let map_of = vec![0; queries.len()];
        ScenarioFile::V1 {
            queries,
            maps: vec![Arc::new(grid)],
            map_of,
        }
    }

    /// Padded cells of the largest grid a search over this file runs on.
    pub fn largest_padded_cells(&self) -> u64 {
        match self {
            ScenarioFile::V1 { maps, .. } => maps
                .iter()
                .map(|m| m.padded_len() as u64)
                .max()
                .unwrap_or(0),
            ScenarioFile::Dynamic { scen, .. } => {
                (u64::from(scen.width) + 2) * (u64::from(scen.height) + 2)
            }
        }
    }
}

/// Maps loaded during a run, keyed by their canonical path: each file is read once however
/// many scen files name it, and shared.
#[derive(Default)]
pub struct MapCache {
    maps: HashMap<PathBuf, Arc<GridMap>>,
}

impl MapCache {
    /// An empty cache.
    pub fn new() -> Self {
        Self::default()
    }

    /// Number of distinct maps loaded.
    pub fn len(&self) -> usize {
        self.maps.len()
    }

    /// Whether no map is loaded.
    pub fn is_empty(&self) -> bool {
        self.maps.is_empty()
    }

    /// Padded cells of all loaded maps together.
    pub fn padded_cells(&self) -> u64 {
        self.maps.values().map(|m| m.padded_len() as u64).sum()
    }

    /// The map at canonical path `key`, read within `limits` on first use.
    fn get_or_read(
        &mut self,
        key: PathBuf,
        limits: &Limits,
        scen: &Path,
        line: usize,
    ) -> Result<Arc<GridMap>, ScenarioError> {
        if let Some(m) = self.maps.get(&key) {
            return Ok(Arc::clone(m));
        }
        let grid = if crate::cli::map::is_ros_yaml(&key) {
            // A ROS map_server map (YAML + image), unknown cells blocked.
            crate::cli::map::read_grid(&key, limits).map_err(|m| {
                ScenarioError::new(format!(
                    "{}:{line}: map {}: {m}",
                    scen.display(),
                    key.display()
                ))
            })?
        } else {
            read_map_with(&key, limits).map_err(|e| map_error(scen, line, &key, &e))?
        };
        let grid = Arc::new(grid);
        self.maps.insert(key, Arc::clone(&grid));
        Ok(grid)
    }
}

/// A map that could not be read, naming the scen line and the map file and saying what is
/// wrong, never quoting the file's content (a map column could name any readable file).
fn map_error(
    scen: &Path,
    line: usize,
    map: &Path,
    e: &adfa_grid_maps::movingai::ParseError,
) -> ScenarioError {
    use adfa_grid_maps::movingai::ParseErrorKind as K;
    let what = match &e.kind {
        K::BadHeader { expected, .. } => format!("expected {expected}"),
        K::BadNumber { field, .. } => format!("bad {field}"),
        K::BadVersion { expected, .. } => format!("unsupported version, expected {expected}"),
        K::UnknownCell { column, .. } => format!("unknown cell character in column {column}"),
        K::UnknownCommand { .. } | K::UnexpectedLine { .. } => "unexpected text".to_string(),
        other => other.to_string(),
    };
    if matches!(e.kind, K::Io { .. } | K::FileTooLarge { .. } | K::Grid(_)) {
        // Not about the content: the reader's own message (file name, size, limit).
        return ScenarioError::new(format!(
            "{}:{line}: map {}: {}",
            scen.display(),
            map.display(),
            e.kind
        ));
    }
    let at = if e.line > 0 {
        format!(" (line {})", e.line)
    } else {
        String::new()
    };
    ScenarioError::new(format!(
        "{}:{line}: map {} is not a valid Moving AI map{at}: {what}",
        scen.display(),
        map.display()
    ))
}

/// How [`load_in`] finds the maps a v1 scen names.
#[derive(Copy, Clone, Debug, Default)]
pub struct LoadOptions<'a> {
    /// The map for every v1 query (`--map`), taken as given.
    pub map: Option<&'a Path>,
    /// A further folder where map columns are looked up (`--map-dir`).
    pub map_dir: Option<&'a Path>,
}

/// Where a v1 scen's map column points: the first existing candidate among the column's
/// relative path and its base name in the scen's folder, the base name one folder up (for
/// `alt_scen/`-style layouts), then the relative path and base name in `map_dir`. The file
/// found must lie, once canonical (symbolic links and `..` resolved), inside one of those
/// folders; absolute columns are refused. Returns the canonical path.
fn find_map(
    scen: &Path,
    line: usize,
    map_name: &str,
    base: &str,
    map_dir: Option<&Path>,
) -> Result<PathBuf, ScenarioError> {
    let dir = match scen.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    find_map_in(dir, scen, line, map_name, base, map_dir)
}

/// As [`find_map`] for a scen in `dir` (named `scen` in messages).
fn find_map_in(
    dir: &Path,
    scen: &Path,
    line: usize,
    map_name: &str,
    base: &str,
    map_dir: Option<&Path>,
) -> Result<PathBuf, ScenarioError> {
    let fail = |why: String| {
        ScenarioError::new(format!("{}:{line}: map '{map_name}' {why}", scen.display()))
    };
    let column = Path::new(map_name);
    if column.is_absolute() || column.has_root() || map_name.starts_with(['/', '\\']) {
        return Err(fail(
            "is an absolute path: map columns are looked up in the scen's folder, its parent \
             or --map-dir"
                .into(),
        ));
    }
    let mut roots: Vec<(PathBuf, bool)> = vec![(dir.to_path_buf(), true), (dir.join(".."), false)];
    if let Some(m) = map_dir {
        roots.push((m.to_path_buf(), true));
    }
    let canonical_roots: Vec<PathBuf> = roots
        .iter()
        .filter_map(|(r, _)| std::fs::canonicalize(r).ok())
        .collect();
    // Candidates: (root, relative name); the parent only by base name, as before.
    let mut candidates: Vec<PathBuf> = Vec::new();
    for (root, relative_too) in &roots {
        if *relative_too {
            candidates.push(root.join(column));
        }
        candidates.push(root.join(base));
    }
    let mut outside = None;
    for c in &candidates {
        if !c.is_file() {
            continue;
        }
        let Ok(canon) = std::fs::canonicalize(c) else {
            continue;
        };
        if canonical_roots.iter().any(|r| canon.starts_with(r)) {
            return Ok(canon);
        }
        outside.get_or_insert(c.clone());
    }
    match outside {
        Some(_) => Err(fail(
            "resolves outside the scen's folder, its parent and --map-dir: refused".into(),
        )),
        None => Err(fail(format!(
            "not found in {}{} (use --map or --map-dir)",
            dir.display(),
            map_dir.map_or(String::new(), |m| format!(", {}", m.display()))
        ))),
    }
}

/// Where the map named by a v1 scen's map column is, for a scen file in `scen_dir`: the
/// canonical file [`load`] would read (without `--map` or a map folder).
///
/// # Errors
/// Absolute columns, columns resolving outside `scen_dir` and its parent, and columns naming
/// no existing file: one line.
pub fn resolve_map(scen_dir: &Path, column: &str) -> Result<PathBuf, ScenarioError> {
    let base = column.rsplit(['/', '\\']).next().unwrap_or(column);
    find_map_in(scen_dir, &scen_dir.join("<scen>"), 0, column, base, None)
}

/// The only cost model of a version-2 file's `cost` line that [`load`] accepts
/// (whitespace-normalised): unit straight moves, √2 diagonals, octile heuristic.
pub const DYNAMIC_COST_MODEL: &str = "1 octile";

/// Reads a scenario file (v1 or v2, detected from its first line) and what it refers to,
/// within [`Limits::default`].
///
/// # Errors
/// Unreadable or malformed files, missing maps, size mismatches: one line naming file and line.
pub fn load(path: &Path, map_override: Option<&Path>) -> Result<ScenarioFile, ScenarioError> {
    load_with(path, map_override, &Limits::default())
}

/// As [`load`], refusing maps, dynamic-scenario maps and patches over `limits` (and files
/// longer than [`Limits::max_text_bytes`]) before allocating them.
///
/// # Errors
/// As [`load`].
pub fn load_with(
    path: &Path,
    map_override: Option<&Path>,
    limits: &Limits,
) -> Result<ScenarioFile, ScenarioError> {
    let opts = LoadOptions {
        map: map_override,
        map_dir: None,
    };
    load_in(path, &opts, limits, &mut MapCache::new())
}

/// As [`load_with`], finding maps as `opts` says and sharing them through `cache` (a map
/// named by several files, or by several spellings of its path, is read once).
///
/// # Errors
/// As [`load`]; also map columns that are absolute or resolve outside the allowed folders
/// (see [`LoadOptions`]), and maps that are not valid (named, never quoted).
pub fn load_in(
    path: &Path,
    opts: &LoadOptions<'_>,
    limits: &Limits,
    cache: &mut MapCache,
) -> Result<ScenarioFile, ScenarioError> {
    // A regular file only (a FIFO or device is refused unopened), at most `max_text_bytes`.
    let bytes = adfa_grid_maps::files::read_capped(path, limits.max_text_bytes())
        .map_err(|e| ScenarioError::new(format!("{}: {e}", path.display())))?;
    let text = std::str::from_utf8(&bytes)
        .map_err(|_| ScenarioError::new(format!("{}: not valid UTF-8 text", path.display())))?;
    let dir = path.parent().unwrap_or(Path::new("."));
    match detect_scen_kind(text) {
        ScenKind::V1 => {
            let scen = parse_scen(text).map_err(|e| e.with_file(path))?;
            // Map column -> index in `maps` (columns naming the same file share it).
            let mut by_column: HashMap<&str, usize> = HashMap::new();
            let mut by_file: HashMap<PathBuf, usize> = HashMap::new();
            let mut maps: Vec<Arc<GridMap>> = Vec::new();
            let mut map_of = Vec::with_capacity(scen.queries.len());
            for q in &scen.queries {
                if let Some(&i) = by_column.get(q.map_name.as_str()) {
                    map_of.push(i);
                    continue;
                }
                let key = match opts.map {
                    Some(m) => std::fs::canonicalize(m).map_err(|e| {
                        ScenarioError::new(format!("{}: map not found: {e}", m.display()))
                    })?,
                    None => find_map(path, q.line, &q.map_name, q.map_base_name(), opts.map_dir)?,
                };
                let i = match by_file.get(&key) {
                    Some(&i) => i,
                    None => {
                        let grid = cache.get_or_read(key.clone(), limits, path, q.line)?;
                        maps.push(grid);
                        by_file.insert(key, maps.len() - 1);
                        maps.len() - 1
                    }
                };
                by_column.insert(q.map_name.as_str(), i);
                map_of.push(i);
            }
            for (q, &i) in scen.queries.iter().zip(&map_of) {
                let grid = &maps[i];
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
                map_of,
            })
        }
        ScenKind::Dynamic => {
            if opts.map.is_some() {
                return Err(ScenarioError::new(format!(
                    "{}: --map would do nothing here: a version-2 (dynamic) scenario has no map file (its grid starts all passable and changes by its patches); --map is for version-1 files",
                    path.display()
                )));
            }
            let scen = parse_dynamic_scen_with(text, limits).map_err(|e| e.with_file(path))?;
            if scen.cost_model != DYNAMIC_COST_MODEL {
                return Err(ScenarioError::new(format!(
                    "{}: cost model `{}` is not supported: the stored costs are checked against 8-connected unit-cost octile paths, declared as `cost {DYNAMIC_COST_MODEL}`",
                    path.display(),
                    scen.cost_model
                )));
            }
            let patches = read_patches_with(&dir.join(&scen.patch_file), limits)
                .map_err(|e| ScenarioError::new(e.to_string()))?;
            Ok(ScenarioFile::Dynamic { scen, patches })
        }
    }
}

/// Runs the searches of scenario files, keeping one engine for all queries.
pub struct Runner {
    algo: Algorithm,
    eps: f64,
    engine: Engine<Cell, f64>,
    path: Vec<Cell>,
}

impl Runner {
    /// A runner for `algo`, one of [`SCEN_ALGOS`] (with weight `eps` for weighted A*).
    ///
    /// # Errors
    /// [`ScenarioError`] for an algorithm that is not a one-shot search.
    pub fn new(algo: Algorithm, eps: f64) -> Result<Self, ScenarioError> {
        if !SCEN_ALGOS.contains(&algo) {
            return Err(ScenarioError::new(format!(
                "{algo} does not answer scenario queries (choose from {})",
                SCEN_ALGOS.map(Algorithm::as_str).join(", ")
            )));
        }
        Ok(Runner::checked(algo, eps))
    }

    /// A runner for an algorithm already checked against [`SCEN_ALGOS`].
    fn checked(algo: Algorithm, eps: f64) -> Self {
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
            Algorithm::Dijkstra => self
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
            _ => {
                let w = if self.algo == Algorithm::Wastar {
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
    grid.free_cell(x, y)
        .map_err(|e| ScenarioError::new(format!("{}:{line}: {what} {e}", file.display())))
}

/// Queries per parallel work item (v1 files, and dynamic runs between pastes).
pub const CHUNK: usize = 16;

/// Largest `jobs` accepted by [`run_files`].
pub const MAX_JOBS: usize = 1024;

impl FileReport {
    /// Adds the counts of `part` (a later stretch of the same file's queries) to `self`.
    fn absorb(&mut self, part: FileReport) {
        self.checked += part.checked;
        self.mismatches += part.mismatches;
        self.no_path += part.no_path;
        self.expansions += part.expansions;
        self.search_seconds += part.search_seconds;
        self.max_abs_error = self.max_abs_error.max(part.max_abs_error);
        let room = 20usize.saturating_sub(self.mismatch_examples.len());
        self.mismatch_examples
            .extend(part.mismatch_examples.into_iter().take(room));
    }
}

/// Runs and checks v1 queries (each with its map), stopping at the first bad one.
fn run_v1_queries(
    runner: &mut Runner,
    file: &Path,
    queries: &[(&ScenQuery, &GridMap)],
    report: &mut FileReport,
    progress: &mut dyn FnMut(),
) -> Result<(), ScenarioError> {
    for &(q, grid) in queries {
        let expected = (!q.expects_no_path()).then_some((q.optimal, q.tolerance));
        let start = cell_of(grid, file, q.line, q.start, "start")?;
        let goal = cell_of(grid, file, q.line, q.goal, "goal")?;
        let found = runner.run_query(grid, start, goal, report)?;
        check(report, q.line, q.start, q.goal, expected, found);
        progress();
    }
    Ok(())
}

/// A dynamic query: line, start, goal, stored optimum, tolerance.
type DynQuery = (usize, (u32, u32), (u32, u32), f64, f64);

/// Runs and checks dynamic queries on the map as it is, stopping at the first bad one.
fn run_dynamic_queries(
    runner: &mut Runner,
    file: &Path,
    grid: &GridMap,
    queries: &[DynQuery],
    report: &mut FileReport,
    progress: &mut dyn FnMut(),
) -> Result<(), ScenarioError> {
    for &(line, start, goal, optimal, tolerance) in queries {
        let expected = (optimal >= 0.0).then_some((optimal, tolerance));
        let s = cell_of(grid, file, line, start, "start")?;
        let g = cell_of(grid, file, line, goal, "goal")?;
        let found = runner.run_query(grid, s, g, report)?;
        check(report, line, start, goal, expected, found);
        progress();
    }
    Ok(())
}

/// How queries of one file are run: sequentially on one runner, or in chunks on the current
/// rayon pool with one runner per worker thread.
enum Exec<'a> {
    Sequential(&'a mut Runner, &'a mut dyn FnMut()),
    Parallel(Algorithm, f64, &'a (dyn Fn() + Sync)),
}

thread_local! {
    /// The runner of a worker thread (its engine stays warm across chunks and files).
    static WORKER: RefCell<Option<Runner>> = const { RefCell::new(None) };
}

/// Runs `f` with this thread's runner, set to `algo` and `eps`.
fn with_worker<R>(algo: Algorithm, eps: f64, f: impl FnOnce(&mut Runner) -> R) -> R {
    WORKER.with(|w| {
        let mut w = w.borrow_mut();
        let runner = w.get_or_insert_with(|| Runner::checked(algo, eps));
        runner.algo = algo;
        runner.eps = eps;
        f(runner)
    })
}

/// Runs a stretch of queries on a runner, adding their results to a report.
type RunStretch<'a, T> = dyn Fn(&mut Runner, &[T], &mut FileReport, &mut dyn FnMut()) -> Result<(), ScenarioError>
    + Sync
    + 'a;

impl Exec<'_> {
    /// Runs `items` with `run` (sequentially, or in chunks of [`CHUNK`] in parallel) and adds
    /// the results to `report` in item order; the first error in item order wins.
    fn run<T: Sync>(
        &mut self,
        items: &[T],
        report: &mut FileReport,
        run: &RunStretch<'_, T>,
    ) -> Result<(), ScenarioError> {
        match self {
            Exec::Sequential(runner, progress) => run(runner, items, report, *progress),
            Exec::Parallel(algo, eps, progress) => {
                let (algo, eps, progress) = (*algo, *eps, *progress);
                let parts: Vec<Result<FileReport, ScenarioError>> = items
                    .par_chunks(CHUNK)
                    .map(|chunk| {
                        with_worker(algo, eps, |runner| {
                            let mut part = FileReport::default();
                            run(runner, chunk, &mut part, &mut || progress())?;
                            Ok(part)
                        })
                    })
                    .collect();
                for part in parts {
                    report.absorb(part?);
                }
                Ok(())
            }
        }
    }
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
    run_file_with(file, &loaded, every, Exec::Sequential(runner, progress))
}

fn run_file_with(
    file: &Path,
    loaded: &ScenarioFile,
    every: u64,
    mut exec: Exec<'_>,
) -> Result<FileReport, ScenarioError> {
    let mut report = FileReport {
        file: file.display().to_string(),
        ..FileReport::default()
    };
    report.queries = loaded.query_count();
    let every = every.max(1);
    match loaded {
        ScenarioFile::V1 {
            queries,
            maps,
            map_of,
        } => {
            report.kind = "v1".into();
            let mut selected: Vec<(&ScenQuery, &GridMap)> = Vec::new();
            for (i, q) in queries.iter().enumerate() {
                if i as u64 % every != 0 {
                    continue;
                }
                let grid = map_of.get(i).and_then(|&m| maps.get(m)).ok_or_else(|| {
                    ScenarioError::new(format!(
                        "{}:{}: map '{}' is not loaded",
                        file.display(),
                        q.line,
                        q.map_name
                    ))
                })?;
                selected.push((q, grid));
            }
            exec.run(&selected, &mut report, &|runner, qs, rep, progress| {
                run_v1_queries(runner, file, qs, rep, progress)
            })?;
        }
        ScenarioFile::Dynamic { scen, patches } => {
            report.kind = "dynamic".into();
            // The size was checked against the caller's limits when the file was loaded.
            let mut grid = scen
                .initial_grid_with(&Limits::unlimited())
                .map_err(|e| ScenarioError::new(format!("{}: {e}", file.display())))?;
            let mut query_index = 0u64;
            let mut pending: Vec<DynQuery> = Vec::new();
            for c in &scen.commands {
                match *c {
                    DynamicCommand::Paste {
                        patch, x, y, line, ..
                    } => {
                        if !pending.is_empty() {
                            let g = &grid;
                            exec.run(&pending, &mut report, &|runner, qs, rep, progress| {
                                run_dynamic_queries(runner, file, g, qs, rep, progress)
                            })?;
                            pending.clear();
                        }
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
                        if (query_index - 1) % every == 0 {
                            pending.push((line, start, goal, optimal, tolerance));
                        }
                    }
                }
            }
            let g = &grid;
            exec.run(&pending, &mut report, &|runner, qs, rep, progress| {
                run_dynamic_queries(runner, file, g, qs, rep, progress)
            })?;
        }
    }
    Ok(report)
}

/// Options of [`run_files`].
#[derive(Copy, Clone, Debug)]
pub struct RunOptions {
    /// The search algorithm, one of [`SCEN_ALGOS`].
    pub algo: Algorithm,
    /// Weight ε of weighted A*.
    pub eps: f64,
    /// Run every `every`-th query of each file (≥ 1).
    pub every: u64,
    /// Worker threads, 1 to [`MAX_JOBS`]; 0 means one per core. [`run_files`] runs exactly
    /// this many (see [`worker_plan`] for fitting them into memory).
    pub jobs: usize,
}

/// Engine bytes per padded cell of the largest map, per worker (`Engine<Cell, f64>`: 16).
pub const ENGINE_BYTES_PER_CELL: u64 = 16;

/// Bytes per worker besides its engine: its stack and the per-thread runner state.
pub const WORKER_OVERHEAD_BYTES: u64 = 4 << 20;

/// Address space a worker thread's allocator arena may reserve (glibc reserves 64 MiB per
/// thread arena): counted only against an address-space limit.
pub const ARENA_RESERVE_BYTES: u64 = 64 << 20;

/// How many workers of a run fit in memory, and why.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct WorkerPlan {
    /// Workers to run (≥ 1).
    pub workers: usize,
    /// Workers asked for.
    pub wanted: usize,
    /// Bytes each worker needs.
    pub per_worker: u64,
}

/// Fits `wanted` workers (≥ 1) for `files` into the memory `info` reports still free (three
/// quarters of it, [`crate::memory::SAFETY_NUMERATOR`]): each worker needs
/// [`ENGINE_BYTES_PER_CELL`] per padded cell of the largest map plus
/// [`WORKER_OVERHEAD_BYTES`] (plus [`ARENA_RESERVE_BYTES`] under an address-space limit),
/// and every dynamic file a 2-byte-per-cell grid while it runs. The maps are loaded (and
/// counted as in use) already.
///
/// # Errors
/// One line when not even one worker fits.
pub fn worker_plan(
    files: &[(PathBuf, ScenarioFile)],
    wanted: usize,
    info: &crate::memory::MemoryInfo,
) -> Result<WorkerPlan, ScenarioError> {
    use crate::memory::{SAFETY_DENOMINATOR, SAFETY_NUMERATOR};
    let wanted = wanted.max(1);
    let largest = files
        .iter()
        .map(|(_, f)| f.largest_padded_cells())
        .max()
        .unwrap_or(0);
    let grids: u64 = files
        .iter()
        .filter(|(_, f)| matches!(f, ScenarioFile::Dynamic { .. }))
        .map(|(_, f)| f.largest_padded_cells().saturating_mul(2))
        .sum();
    let engine = largest
        .saturating_mul(ENGINE_BYTES_PER_CELL)
        .saturating_add(WORKER_OVERHEAD_BYTES);
    let mut workers = wanted;
    let mut per_worker = engine;
    let mut tightest: Option<(u64, &str)> = None;
    let constraints = [
        (info.physical, 0, "physical memory"),
        (info.cgroup, 0, "the cgroup limit"),
        (
            info.address_space,
            ARENA_RESERVE_BYTES,
            "the address-space limit",
        ),
    ];
    for (c, extra, name) in constraints {
        let Some(c) = c else { continue };
        let room = c.free() / SAFETY_DENOMINATOR * SAFETY_NUMERATOR;
        let each = engine.saturating_add(extra);
        let fit = room.saturating_sub(grids) / each.max(1);
        let fit = usize::try_from(fit).unwrap_or(usize::MAX);
        if fit < workers {
            workers = fit;
            per_worker = each;
            tightest = Some((room, name));
        }
    }
    if workers == 0 {
        let (room, name) = tightest.unwrap_or((0, "memory"));
        return Err(ScenarioError::new(format!(
            "not enough memory for one worker: a search on the largest map ({largest} cells) \
             needs {} MB, {} MB are free under {name}",
            per_worker.saturating_add(grids).div_ceil(1 << 20),
            room >> 20
        )));
    }
    Ok(WorkerPlan {
        workers,
        wanted,
        per_worker,
    })
}

/// Runs loaded files on `opts.jobs` worker threads, in parallel over files and queries, and
/// returns the file reports in input order, each identical (but for `search_seconds`) to what
/// [`run_file`] gives. `progress` is called once per checked query, from any thread.
///
/// When a file fails, the reports of the files before it come back with its error (the first
/// failing file in input order, and its first failing query or paste): `(reports, Some(e))`.
///
/// # Errors
/// [`ScenarioError`] when `opts.jobs` exceeds [`MAX_JOBS`] or the thread pool cannot start.
#[allow(clippy::type_complexity)]
pub fn run_files(
    files: &[(PathBuf, ScenarioFile)],
    opts: &RunOptions,
    progress: &(dyn Fn() + Sync),
) -> Result<(Vec<FileReport>, Option<ScenarioError>), ScenarioError> {
    // Refuse an algorithm that is not a one-shot search before any work.
    Runner::new(opts.algo, opts.eps)?;
    if opts.jobs > MAX_JOBS {
        return Err(ScenarioError::new(format!(
            "--jobs must be at most {MAX_JOBS}, got {}",
            opts.jobs
        )));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(opts.jobs)
        .build()
        .map_err(|e| ScenarioError::new(format!("cannot start worker threads: {e}")))?;
    let results: Vec<Result<FileReport, ScenarioError>> = pool.install(|| {
        files
            .par_iter()
            .map(|(path, loaded)| {
                run_file_with(
                    path,
                    loaded,
                    opts.every,
                    Exec::Parallel(opts.algo, opts.eps, progress),
                )
            })
            .collect()
    });
    let mut reports = Vec::with_capacity(results.len());
    for r in results {
        match r {
            Ok(r) => reports.push(r),
            Err(e) => return Ok((reports, Some(e))),
        }
    }
    Ok((reports, None))
}
