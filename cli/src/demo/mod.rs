//! The paper's experiment on the embedded demo map, with pictures: what `adfa demo` runs.
//!
//! [`run`] plans once from [`START`](crate::demo_map::START) to
//! [`GOAL`](crate::demo_map::GOAL) with A*, FA*, footprint-exact A* and ADFA* (ARA* over the
//! FA* level, ε = 2.5, 1.5, 1), replays the dynamic experiment (a robot walking while
//! obstacles appear) with A*, DA*, DFA*, D* Lite, ARA* and ADFA*, walks the robot once more
//! with a splicing replanner to draw its trajectory and a splice, and writes SVG pictures and
//! an `index.html` into the output directory. Every table printed and every picture comes
//! from one [`DemoReport`], which is also the `--json` output.

mod html;
mod plot;
mod statics;
mod walk;

use crate::demo_map;
use crate::replay::{self, DEFAULT_ALGOS, Query, ReplayConfig, ReplayError};
use adfa_grid_maps::{GridError, GridMap};
use adfa_search_core::{SearchError, SpliceTarget};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::Duration;
use thiserror::Error;

pub use statics::{StaticRow, StepReport};
pub use walk::{ReplanPoint, WalkReport};

/// What can go wrong in the demo.
#[derive(Debug, Error)]
pub enum DemoError {
    /// A grid operation failed (e.g. the start is blocked).
    #[error("grid: {0}")]
    Grid(#[from] GridError),
    /// A search failed.
    #[error("search: {0}")]
    Search(#[from] SearchError),
    /// The replay failed.
    #[error("replay: {0}")]
    Replay(#[from] ReplayError),
    /// A layer, footprint or replanner could not be built or run.
    #[error("{0}")]
    Setup(String),
    /// Writing the pictures failed.
    #[error("{}: {source}", adfa_grid_maps::quote::path(path))]
    Io {
        /// The file.
        path: PathBuf,
        /// The failure.
        source: std::io::Error,
    },
}

/// Parameters of the demo.
#[derive(Clone, Debug, PartialEq)]
pub struct DemoConfig {
    /// Seed of the dynamic part (obstacles appearing).
    pub seed: u64,
    /// Runs of the dynamic experiment (each a different event stream of the same query).
    pub runs: usize,
    /// Wall-clock limit of each ARA* / ADFA* search in the dynamic part.
    pub time_limit: Duration,
    /// Cells walked per tick.
    pub step: u32,
    /// Ticks of the drawn walk before giving up.
    pub max_walk_ticks: u32,
    /// The map, query and body (`None`: the embedded demo map, [`DemoScene::embedded`]).
    pub scene: Option<DemoScene>,
}

/// The map, query and body of the demo.
#[derive(Clone, Debug, PartialEq)]
pub struct DemoScene {
    /// The map.
    pub grid: GridMap,
    /// Metres per cell.
    pub resolution: f64,
    /// Start cell (column, row).
    pub start: (i64, i64),
    /// Goal cell.
    pub goal: (i64, i64),
    /// Body length × width in metres.
    pub body: (f64, f64),
}

impl DemoScene {
    /// The embedded demo map ([`demo_map`]) with its start, goal and 0.7 × 0.3 m body.
    pub fn embedded() -> Self {
        DemoScene {
            grid: demo_map::grid(),
            resolution: demo_map::RESOLUTION,
            start: demo_map::START,
            goal: demo_map::GOAL,
            body: demo_map::BODY,
        }
    }
}

impl Default for DemoConfig {
    fn default() -> Self {
        DemoConfig {
            seed: 1,
            runs: 5,
            time_limit: Duration::from_millis(20),
            step: 2,
            max_walk_ticks: 600,
            scene: None,
        }
    }
}

/// One algorithm of the dynamic experiment (totals over every run).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct DynamicRow {
    /// Algorithm name (`astar`, `da`, `dfa`, `dstar-lite`, `ara`, `adfa`).
    pub algo: String,
    /// Update calls.
    pub replans: u64,
    /// Expansions over every update.
    pub expansions: u64,
    /// How many times fewer cells than A* from scratch at the same states.
    pub ratio_to_astar: Option<f64>,
    /// Mean of path cost / fresh optimum over the updates.
    pub cost_ratio_mean: Option<f64>,
    /// Maximum of path cost / fresh optimum.
    pub cost_ratio_max: Option<f64>,
    /// Seconds spent in updates.
    pub seconds: f64,
    /// Runs whose robot reached the goal.
    pub reached: u64,
    /// Runs.
    pub runs: u64,
    /// Length walked in metres, summed over the runs.
    pub walked_m: f64,
    /// Broken paths returned (must be 0).
    pub invalid_paths: u64,
}

/// Everything the demo measured: the tables, the anytime improvements, the walk and the
/// files written. This is the `--json` object.
#[derive(Clone, Debug, Serialize)]
pub struct DemoReport {
    /// Map size in cells and metres per cell.
    pub map: MapInfo,
    /// The static plans (one query, no changes).
    pub static_plans: Vec<StaticRow>,
    /// ADFA*'s improvements on the static query (the cost-vs-time plot).
    pub improvements: Vec<StepReport>,
    /// The dynamic experiment.
    pub dynamic: DynamicInfo,
    /// The drawn walk (DFA*-style splicing, rejoin target).
    pub walk: WalkReport,
    /// Files written, relative to the output directory.
    pub files: Vec<String>,
}

/// The map of the demo.
#[derive(Clone, Debug, Serialize)]
pub struct MapInfo {
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
    /// Metres per cell.
    pub resolution: f64,
    /// Start cell.
    pub start: (i64, i64),
    /// Goal cell.
    pub goal: (i64, i64),
    /// Body length × width in metres.
    pub body: (f64, f64),
    /// Inscribed radius of the body in cells (the dilation).
    pub inscribed_cells: f64,
}

/// Parameters and rows of the dynamic experiment.
#[derive(Clone, Debug, Serialize)]
pub struct DynamicInfo {
    /// Seed.
    pub seed: u64,
    /// Runs (event streams).
    pub runs: usize,
    /// Splice target of DA*/DFA*/ADFA* (`rejoin`).
    pub splice: String,
    /// Time limit of ARA*/ADFA* per search, in milliseconds.
    pub time_limit_ms: f64,
    /// Cells walked per tick.
    pub step: u32,
    /// One row per algorithm.
    pub rows: Vec<DynamicRow>,
}

/// Runs the demo and writes its pictures and `index.html` into `out_dir` (created if
/// missing).
///
/// # Errors
/// [`DemoError`] if a search or replay fails or a file cannot be written.
pub fn run(config: &DemoConfig, out_dir: &Path) -> Result<DemoReport, DemoError> {
    if config.runs == 0 || config.step == 0 {
        return Err(DemoError::Setup(
            "the demo needs at least one run and a step of at least one cell".into(),
        ));
    }
    let scene = config.scene.clone().unwrap_or_else(DemoScene::embedded);
    let grid = &scene.grid;
    let fa = statics::FaSetup::new(grid, &scene)?;
    let st = statics::run(grid, &fa)?;
    let dynamic = run_dynamic(&fa.dilated, &fa, config)?;
    let w = walk::run(grid, &fa, config)?;
    std::fs::create_dir_all(out_dir).map_err(|source| DemoError::Io {
        path: out_dir.to_path_buf(),
        source,
    })?;
    let mut report = DemoReport {
        map: MapInfo {
            width: grid.width(),
            height: grid.height(),
            resolution: scene.resolution,
            start: scene.start,
            goal: scene.goal,
            body: scene.body,
            inscribed_cells: fa.inscribed,
        },
        static_plans: st.rows.clone(),
        improvements: st.steps.clone(),
        dynamic,
        walk: w.report.clone(),
        files: Vec::new(),
    };
    let mut files = statics::pictures(grid, &fa, &st, out_dir)?;
    files.extend(walk::pictures(grid, &fa, &w, out_dir)?);
    files.push(plot::cost_time(&st.steps, out_dir)?);
    report.files = files;
    html::write(&report, out_dir)?;
    Ok(report)
}

fn run_dynamic(
    dilated: &GridMap,
    fa: &statics::FaSetup,
    config: &DemoConfig,
) -> Result<DynamicInfo, DemoError> {
    let (sx, sy) = fa.start_xy;
    let (gx, gy) = fa.goal_xy;
    let q = Query {
        start: (sx as u32, sy as u32),
        goal: (gx as u32, gy as u32),
    };
    let queries = vec![q; config.runs];
    let cfg = ReplayConfig {
        seed: config.seed,
        step: config.step,
        algos: DEFAULT_ALGOS.to_vec(),
        splice: SpliceTarget::Rejoin,
        time_limit: Some(config.time_limit),
        ..ReplayConfig::default()
    };
    let r = replay::run(dilated, &queries, &cfg)?;
    let rows = r
        .totals
        .iter()
        .map(|(algo, t)| DynamicRow {
            algo: algo.clone(),
            replans: t.replans,
            expansions: t.expansions,
            ratio_to_astar: t.expansion_ratio_vs_astar().filter(|v| v.is_finite()),
            cost_ratio_mean: t.cost_ratio_mean(),
            cost_ratio_max: t.cost_ratio_max(),
            seconds: t.seconds,
            reached: t.reached_goal,
            runs: t.queries,
            walked_m: t.travelled * fa.resolution,
            invalid_paths: t.invalid_paths,
        })
        .collect();
    Ok(DynamicInfo {
        seed: config.seed,
        runs: config.runs,
        splice: "rejoin".into(),
        time_limit_ms: config.time_limit.as_secs_f64() * 1e3,
        step: config.step,
        rows,
    })
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".to_string(), |x| format!("{x:.digits$}"))
}

impl DemoReport {
    /// The static table as text (the numbers of [`DemoReport::static_plans`]).
    pub fn static_table(&self) -> String {
        let mut s = format!(
            "{:<22} {:>9} {:>9} {:>10} {:>9} {:>6} {:>13}\n",
            "algorithm", "length m", "cost", "expansions", "time ms", "bound", "clearance m"
        );
        for r in &self.static_plans {
            let _ = writeln!(
                s,
                "{:<22} {:>9} {:>9} {:>10} {:>9.3} {:>6} {:>13}",
                r.algo,
                opt(r.length_m, 3),
                opt(r.cost, 3),
                r.expansions,
                r.seconds * 1e3,
                opt(r.bound, 3),
                opt(r.min_clearance_m, 3)
            );
        }
        s
    }

    /// The anytime improvements as text.
    pub fn improvements_table(&self) -> String {
        let mut s = format!(
            "{:>5} {:>9} {:>9} {:>6} {:>9} {:>10}\n",
            "eps", "length m", "cost", "bound", "time ms", "expansions"
        );
        for i in &self.improvements {
            let _ = writeln!(
                s,
                "{:>5.2} {:>9.3} {:>9.3} {:>6.3} {:>9.3} {:>10}",
                i.eps,
                i.length_m,
                i.cost,
                i.bound,
                i.seconds * 1e3,
                i.expansions
            );
        }
        s
    }

    /// The dynamic table as text (the numbers of [`DynamicInfo::rows`]).
    pub fn dynamic_table(&self) -> String {
        let mut s = format!(
            "{:<11} {:>7} {:>11} {:>7} {:>9} {:>9} {:>8} {:>8} {:>9}\n",
            "algorithm",
            "replans",
            "expansions",
            "vs A*",
            "cost mean",
            "cost max",
            "seconds",
            "reached",
            "walked m"
        );
        for r in &self.dynamic.rows {
            let _ = writeln!(
                s,
                "{:<11} {:>7} {:>11} {:>7} {:>9} {:>9} {:>8.3} {:>8} {:>9.2}",
                r.algo,
                r.replans,
                r.expansions,
                opt(r.ratio_to_astar, 2),
                opt(r.cost_ratio_mean, 4),
                opt(r.cost_ratio_max, 4),
                r.seconds,
                format!("{}/{}", r.reached, r.runs),
                r.walked_m
            );
        }
        s
    }

    /// The walk's summary as one line.
    pub fn walk_line(&self) -> String {
        let w = &self.walk;
        format!(
            "drawn walk (DA* on the dilated map, rejoin splice): {} ticks, {} blobs, {} replans ({} spliced, {} kept, {} full), {} expansions, walked {:.2} m, reached {}",
            w.ticks,
            w.blobs,
            w.replans.len(),
            w.spliced,
            w.kept,
            w.full,
            w.expansions,
            w.walked_m,
            w.reached
        )
    }
}
