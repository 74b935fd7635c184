//! `adfa replay`: the paper's dynamic experiment as a deterministic, seeded simulation.
//!
//! For each query (start, goal) the robot plans, then walks `step` cells per tick along its
//! current path. Every tick some older obstacle blobs vanish and new ones (small discs or
//! rectangles) appear within `sensor` cells ahead of the robot, on or next to its remaining
//! path, never on the robot's cell or the goal, and (by default) never sealing the goal off
//! nor holding the robot back: a tick's new blobs are taken back if they would cut the goal
//! off or leave the optimum from the robot above the initial optimum less a share
//! ([`ReplayConfig::min_progress`]) of the initial plan's pace per tick (blobs dropped ahead of whichever route the robot
//! takes can otherwise keep it oscillating between detours: on random512-30-0 no mission
//! finished, A\* included). The replanner then updates. After every
//! update the path is checked (from the robot to the goal, connected, through free cells,
//! costed correctly on the current map) and its cost compared with a fresh A* from the robot.
//!
//! **Same events for every algorithm.** Each algorithm replays its own robot. The events of
//! tick `t` of query `q` come from a generator seeded by `(seed, q, t)` and consume the same
//! number of draws whatever happens, so algorithms whose paths agree see exactly the same
//! map changes, and algorithms whose paths differ see blobs drawn the same way relative to
//! their own path (the `k`-th node ahead, the same offset and shape). Generating events from
//! a reference trajectory instead would favour the algorithms that leave it: blobs dropped
//! on A*'s path would miss DA*'s detours and make DA* look cheaper than it is.
//!
//! **Expansion ratio.** `expansion_ratio_vs_astar` is `fresh / own`, where `fresh` counts
//! the expansions of the A* from scratch run at the same states for the optimality check
//! (on the algorithm's own space: with the cost layer for FA*, DFA*, ADFA* and AD* over the
//! level, i.e. FA* from scratch; `expansion_ratio_reference` names it). The `astar` algorithm therefore has ratio
//! exactly 1. Ratios are computed over the missions every algorithm finished
//! (`ratios_over_missions`); `missions` and `finished` count all of them.
//!
//! ```
//! use adfa_cli::replay::{self, Algorithm, Query, ReplayConfig};
//! use adfa::grid::GridMap;
//! let mut map = GridMap::new(48, 32).unwrap();
//! for y in 4..28 { map.set_free(24, y, false).unwrap(); }
//! let queries = [Query { start: (2, 16), goal: (45, 16) }];
//! let config = ReplayConfig {
//!     algos: Algorithm::parse_list("astar,da,dstar-lite").unwrap(),
//!     ..ReplayConfig::default()
//! };
//! let report = replay::run(&map, &queries, &config).unwrap();
//! assert!(report.invalid_paths.values().all(|&n| n == 0));
//! assert_eq!(report.reached_goal["da"], 1);
//! let json = serde_json::to_value(&report).unwrap();
//! assert!(json["expansion_ratio_vs_astar"]["astar"] == 1.0);
//! println!("{report}");
//! ```

mod lattice;
mod report;
pub mod rng;
mod sim;
mod world;

pub use adfa::planner::Algorithm;
pub use lattice::{LatticeReplay, run_lattice};
pub use report::{AlgoTotals, QueryRow, ReplayReport};

use adfa::planner::PlannerError;
use adfa_grid_maps::{Connectivity, GridMap};
use adfa_search_core::replan::RelayRule;
use adfa_search_core::{ReplanError, SearchError, SpliceTarget};
use thiserror::Error;

/// The algorithms `adfa replay` runs when none are named: A* (the reference), the paper's
/// DA*, DFA* and ADFA*, and the baselines D* Lite and ARA*. Any name of the
/// [`Algorithm`] registry is accepted.
pub const DEFAULT_ALGOS: [Algorithm; 6] = [
    Algorithm::Astar,
    Algorithm::Da,
    Algorithm::Dfa,
    Algorithm::DstarLite,
    Algorithm::Ara,
    Algorithm::Adfa,
];

/// Parses a comma-separated list of registry names (`"astar,da"`), dropping repeats.
///
/// # Errors
/// [`ReplayError::UnknownAlgorithm`] for a name not in the registry,
/// [`ReplayError::NoAlgorithms`] for an empty list.
pub fn parse_algos(list: &str) -> Result<Vec<Algorithm>, ReplayError> {
    let out = Algorithm::parse_list(list).map_err(|e| ReplayError::UnknownAlgorithm(e.name))?;
    if out.is_empty() {
        return Err(ReplayError::NoAlgorithms);
    }
    Ok(out)
}

/// Parses a splice target for the command line: `goal` (the paper), `rejoin` or
/// `rejoin-cheapest`.
///
/// # Errors
/// [`ReplayError::InvalidParameter`] for anything else.
pub fn parse_splice(s: &str) -> Result<SpliceTarget, ReplayError> {
    match s.trim() {
        "goal" => Ok(SpliceTarget::Goal),
        "rejoin" => Ok(SpliceTarget::Rejoin),
        "rejoin-cheapest" => Ok(SpliceTarget::RejoinCheapest),
        other => Err(ReplayError::InvalidParameter {
            name: "splice",
            reason: format!("`{other}` (choose goal, rejoin or rejoin-cheapest)"),
        }),
    }
}

/// Parses a relay policy for the command line: `min-f` (the paper), `robot` or
/// `last-before:N` (N ≥ 1 nodes before the first invalid node).
///
/// # Errors
/// [`ReplayError::InvalidParameter`] for anything else.
pub fn parse_relay(s: &str) -> Result<RelayRule, ReplayError> {
    let bad = |why: String| ReplayError::InvalidParameter {
        name: "relay",
        reason: why,
    };
    match s.trim() {
        "min-f" => Ok(RelayRule::MinF),
        "robot" => Ok(RelayRule::Robot),
        other => {
            let n = other
                .strip_prefix("last-before:")
                .ok_or_else(|| bad(format!("`{other}` (choose min-f, robot or last-before:N)")))?;
            match n.parse::<usize>() {
                Ok(m) if m >= 1 => Ok(RelayRule::LastBefore(m)),
                _ => Err(bad(format!("`{n}` is not a margin >= 1"))),
            }
        }
    }
}

/// One start–goal pair, in map coordinates (column, row).
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub struct Query {
    /// Start cell.
    pub start: (u32, u32),
    /// Goal cell.
    pub goal: (u32, u32),
}

/// Parameters of a replay.
#[derive(Clone, Debug, PartialEq)]
pub struct ReplayConfig {
    /// Replay at most this many queries (all when `None`).
    pub queries: Option<usize>,
    /// Cells walked per tick (≥ 1).
    pub step: u32,
    /// New blobs appear within this many path nodes ahead of the robot (≥ 1).
    pub sensor: u32,
    /// Seed of the event generator.
    pub seed: u64,
    /// Algorithms, side by side.
    pub algos: Vec<Algorithm>,
    /// Blobs appearing per tick.
    pub blobs_per_tick: u32,
    /// Largest blob radius in cells (discs of radius 1..=r, rectangles of half-sides 0..=r).
    pub blob_radius: u32,
    /// Probability that a blob from an earlier tick vanishes, each tick (in `[0, 1]`).
    pub vanish: f64,
    /// Ticks per query before giving up; `None`: `4 × initial path nodes / step + 50`.
    pub max_ticks: Option<u32>,
    /// Grid connectivity (8: costs 1 and √2, no corner cutting).
    pub connectivity: Connectivity,
    /// Relay policy of DA* and DFA* (default: the paper's minimum-f rule).
    pub relay: RelayRule,
    /// Splice target of DA* and DFA* (default: the goal, as in the paper).
    pub splice: SpliceTarget,
    /// Take back a tick's new blobs when they would cut the robot off from the goal
    /// (default `true`: the paper's scenario keeps the goal reachable; an unreachable goal
    /// makes every planner search its robot's whole component and says nothing about
    /// replanning).
    pub keep_goal_reachable: bool,
    /// With [`ReplayConfig::keep_goal_reachable`]: the progress every mission is guaranteed,
    /// as a share (0 to 1) of the pace of the initial plan (its cost per node × `step` per
    /// tick). A tick's new blobs are also taken back when they would leave the optimum from
    /// the robot above `initial optimum − (tick + 1) × min_progress × pace`, so blobs cannot
    /// keep the robot from its goal: the bound reaches 0 after `2 × nodes / step` ticks at
    /// the default 0.5, within the default tick limit. An optimal robot walking undisturbed
    /// gains a whole pace per tick, so blobs stay possible most of the mission. 0: only
    /// the initial optimum bounds it.
    pub min_progress: f64,
    /// DFA*/ADFA*'s obstacle level (default: the paper's F0/F1 in unit costs, two rings, no
    /// dilation: benchmark maps are drawn for a point robot).
    pub level: adfa_grid_maps::LevelParams,
    /// Wall-clock limit of each search of `ara` and `adfa` (`None`: no limit).
    pub time_limit: Option<std::time::Duration>,
    /// The ε schedule of `ara` and `adfa` (at least one solution is always produced, so the
    /// robot never stands without a path).
    pub schedule: adfa_search_core::EpsList,
    /// Whether AD* plans afresh when a broken path's repair outgrows a fresh first
    /// iteration (`PlannerOptions::adstar_fresh_fallback`, default `false`).
    pub fresh_fallback: bool,
    /// Worker threads (1: sequential); the report is the same for any value but timings.
    pub jobs: usize,
}

impl Default for ReplayConfig {
    fn default() -> Self {
        ReplayConfig {
            queries: None,
            step: 2,
            sensor: 12,
            seed: 1,
            algos: DEFAULT_ALGOS.to_vec(),
            blobs_per_tick: 1,
            blob_radius: 2,
            vanish: 0.2,
            max_ticks: None,
            connectivity: Connectivity::Eight,
            relay: RelayRule::MinF,
            splice: SpliceTarget::Goal,
            keep_goal_reachable: true,
            min_progress: 0.5,
            level: adfa_grid_maps::LevelParams::unit(0.0),
            time_limit: None,
            schedule: adfa_search_core::EpsList::paper(),
            fresh_fallback: false,
            jobs: 1,
        }
    }
}

/// Largest accepted blob radius (a blob covers at most `(2r+1)²` cells).
pub const MAX_BLOB_RADIUS: u32 = 64;

impl ReplayConfig {
    /// Checks the parameters.
    ///
    /// # Errors
    /// [`ReplayError::InvalidParameter`] or [`ReplayError::NoAlgorithms`].
    pub fn validate(&self) -> Result<(), ReplayError> {
        let bad = |name: &'static str, reason: String| {
            Err(ReplayError::InvalidParameter { name, reason })
        };
        if self.algos.is_empty() {
            return Err(ReplayError::NoAlgorithms);
        }
        if self.queries == Some(0) {
            return bad("queries", "must be at least 1".into());
        }
        if self.step == 0 {
            return bad("step", "must be at least 1 cell per tick".into());
        }
        if self.sensor == 0 {
            return bad("sensor", "must be at least 1 cell".into());
        }
        if self.blob_radius > MAX_BLOB_RADIUS {
            return bad(
                "blob_radius",
                format!("{} is above the limit {MAX_BLOB_RADIUS}", self.blob_radius),
            );
        }
        if !(0.0..=1.0).contains(&self.vanish) {
            return bad(
                "vanish",
                format!("{} is not a probability in [0, 1]", self.vanish),
            );
        }
        if !(0.0..=1.0).contains(&self.min_progress) {
            return bad(
                "min_progress",
                format!("{} is not a share in [0, 1]", self.min_progress),
            );
        }
        if self.max_ticks == Some(0) {
            return bad("max_ticks", "must be at least 1".into());
        }
        if let RelayRule::LastBefore(m) = self.relay {
            if m == 0 {
                return bad(
                    "relay",
                    "the margin of last-before must be at least 1".into(),
                );
            }
        }
        Ok(())
    }
}

/// What can go wrong in a replay. Everything but [`ReplayError::Replan`] is bad input.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ReplayError {
    /// No algorithm was asked for.
    #[error("no algorithm given (choose from {names})", names = Algorithm::names())]
    NoAlgorithms,
    /// An algorithm name that does not exist.
    #[error("unknown algorithm `{0}` (choose from {names})", names = Algorithm::names())]
    UnknownAlgorithm(String),
    /// A parameter out of range.
    #[error("invalid {name}: {reason}")]
    InvalidParameter {
        /// The parameter.
        name: &'static str,
        /// Why.
        reason: String,
    },
    /// The query list is empty.
    #[error("no queries to replay")]
    NoQueries,
    /// A query whose start or goal is outside the map or blocked.
    #[error("query {index}: {reason}")]
    InvalidQuery {
        /// Index of the query.
        index: usize,
        /// Why.
        reason: String,
    },
    /// A replanner failed (a bug, not bad input).
    #[error("{algo} failed: {source}")]
    Replan {
        /// The algorithm.
        algo: Algorithm,
        /// The failure.
        source: PlannerError,
    },
}

impl ReplayError {
    fn replan(algo: Algorithm, source: impl Into<PlannerError>) -> Self {
        ReplayError::Replan {
            algo,
            source: source.into(),
        }
    }
}

impl From<(Algorithm, SearchError)> for ReplayError {
    fn from((algo, e): (Algorithm, SearchError)) -> Self {
        ReplayError::replan(algo, ReplanError::from(e))
    }
}

/// Replays `queries` on `map` with every algorithm of `config`, each robot a
/// [`GridPlanner`](adfa::planner::GridPlanner) (DFA*, ADFA* and the other "F" algorithms
/// over the paper's obstacle level with [`ReplayConfig::level`]).
///
/// # Errors
/// [`ReplayError`] for bad parameters or queries; [`ReplayError::Replan`] if a replanner
/// fails.
pub fn run(
    map: &GridMap,
    queries: &[Query],
    config: &ReplayConfig,
) -> Result<ReplayReport, ReplayError> {
    config.validate()?;
    if queries.is_empty() {
        return Err(ReplayError::NoQueries);
    }
    let n = config.queries.unwrap_or(queries.len()).min(queries.len());
    let mut cells = Vec::with_capacity(n);
    for (index, q) in queries[..n].iter().enumerate() {
        let cell = |(x, y): (u32, u32), what: &str| {
            map.free_cell(x, y).map_err(|e| ReplayError::InvalidQuery {
                index,
                reason: format!("{what} ({x}, {y}): {e}"),
            })
        };
        cells.push((cell(q.start, "start")?, cell(q.goal, "goal")?));
    }
    // Every (algorithm, query) pair is an independent simulation: run them on `jobs` worker
    // threads, then merge in the fixed (algorithm, query) order, so the report does not
    // depend on the number of threads (timings aside).
    let tasks: Vec<(Algorithm, usize)> = config
        .algos
        .iter()
        .flat_map(|&a| (0..cells.len()).map(move |q| (a, q)))
        .collect();
    let run_one = |&(algo, qi): &(Algorithm, usize)| {
        let (start, goal) = cells[qi];
        let mut t = AlgoTotals::default();
        sim::replay_query(map, qi, start, goal, algo, config, &mut t).map(|row| (t, row))
    };
    let results: Vec<Result<(AlgoTotals, QueryRow), ReplayError>> = if config.jobs <= 1 {
        tasks.iter().map(run_one).collect()
    } else {
        use rayon::prelude::*;
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(config.jobs)
            .build()
            .map_err(|e| ReplayError::InvalidParameter {
                name: "jobs",
                reason: format!("cannot start worker threads: {e}"),
            })?;
        pool.install(|| tasks.par_iter().map(run_one).collect())
    };
    let mut parts = Vec::with_capacity(tasks.len());
    for (&(algo, qi), r) in tasks.iter().zip(results) {
        let (t, row) = r?;
        parts.push((algo, qi, t, row));
    }
    let queries: Vec<usize> = (0..cells.len()).collect();
    Ok(merge_parts(parts, &queries))
}

/// One simulated mission: the algorithm, the query's index, its totals and its row.
pub(crate) type Part = (Algorithm, usize, AlgoTotals, QueryRow);

/// Merges the missions (in (algorithm, query) order) into the report: totals over all
/// missions, and over the `queries` every algorithm finished (a mission one robot never
/// finished weighs differently on each algorithm's totals, so ratios are compared there).
pub(crate) fn merge_parts(parts: Vec<Part>, queries: &[usize]) -> ReplayReport {
    let finished_by_all = |q: usize| parts.iter().filter(|p| p.1 == q).all(|p| p.3.reached);
    let finished_queries: Vec<usize> = queries
        .iter()
        .copied()
        .filter(|&q| finished_by_all(q))
        .collect();
    let mut totals: Vec<(String, AlgoTotals)> = Vec::new();
    let mut finished: Vec<(String, AlgoTotals)> = Vec::new();
    let mut rows = Vec::new();
    for (algo, qi, t, row) in parts {
        let all = finished_queries.contains(&qi);
        for (list, take) in [(&mut totals, true), (&mut finished, all)] {
            let t = if take {
                t.clone()
            } else {
                AlgoTotals::default()
            };
            match list.last_mut() {
                Some((name, acc)) if name == algo.as_str() => acc.merge(&t),
                _ => list.push((algo.as_str().to_string(), t)),
            }
        }
        rows.push(row);
    }
    let common = finished_queries.len() as u64;
    ReplayReport::with_finished(totals, finished, common, rows)
}

#[cfg(test)]
mod tests;
