//! `adfa plan`: one query on a Moving AI map (point robot, FA* layers, rectangular footprint,
//! (x, y, θ) lattice) or on a JSON graph.

use super::args::{parse_duration, parse_eps, parse_schedule, parse_xy};
use super::map::{UnknownArg, WorldPoint, parse_world};
use super::output::outln;
use super::{CliError, CliResult};
use crate::graph_file;
mod planner_run;

use adfa::planner::{Algorithm, Body, LayerChoice as PlannerLayer, PlannerOptions};
use adfa_footprint::{
    CellGoal, Footprint, LatticeCosts, LatticePose, LatticeSpace, OnCell, PoseChecker,
};
use adfa_grid_maps::render::Marker;
use adfa_grid_maps::{
    Cell, GridMap, Inflation, Limits, ObstacleLevel, SvgMap, min_clearance, quote,
};
use adfa_search_core::{
    AnytimeConfig, AnytimeSearch, AraStar, Budget, BudgetLimit, DenseSpace, Engine, Goal,
    Heuristic, Improvement, Layered, NodeCost, SearchOutcome, SearchParams, SearchQuery,
    SearchStatus, Target, ZeroHeuristic,
};
use clap::{Args, ValueEnum};
use planner_run::{
    footprint_layer, frame_of, holds_body, planner_options, planner_report, run_planner, too_close,
};
use serde::Serialize;
use std::path::PathBuf;
use std::time::Instant;

/// The registry's algorithms `adfa plan` runs: one search each (the replanners'
/// differences show only when the map changes: `adfa replay`). `adstar` plans on a map with a
/// point robot: on a still map it behaves like ARA*, ε falling along --eps-schedule.
pub const PLAN_ALGOS: [Algorithm; 7] = [
    Algorithm::Astar,
    Algorithm::Dijkstra,
    Algorithm::Wastar,
    Algorithm::Fa,
    Algorithm::Ara,
    Algorithm::Adfa,
    Algorithm::Adstar,
];

/// Parses `--algo`: one of [`PLAN_ALGOS`].
fn parse_plan_algo(s: &str) -> Result<Algorithm, String> {
    super::args::parse_algo_among(
        s,
        &PLAN_ALGOS,
        "plan",
        ": the replanners differ from these only when the map changes; run them with `adfa replay --algo`",
    )
}

/// The cost layer of a footprint plan.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum LayerChoice {
    /// The paper's obstacle level F (edge cells F0, corner cells F1, over `--rings` rings).
    Paper,
    /// Nav2-style inflation: cost falling exponentially from the inscribed radius.
    Inflation,
    /// No extra cost.
    None,
}

/// How the body is checked against obstacles.
#[derive(Copy, Clone, Debug, PartialEq, Eq, ValueEnum)]
pub enum BodyCheck {
    /// The exact rectangle on the 8-connected grid: the body faces each move (free along
    /// it), and turns in place of 45° where the heading changes, its sweep checked (each
    /// costing 0.5 like two lattice turn steps). The start heading is free (the heading of the
    /// first move) unless --start-m gives THETA.
    Exact,
    /// The paper's FA*: a point robot on the map dilated by the inscribed radius; the path
    /// found is then checked for the whole body (`collision_free`).
    Dilated,
}

/// Arguments of `adfa plan`.
#[derive(Args, Debug)]
pub struct PlanArgs {
    /// Moving AI `.map` file, or ROS map_server `.yaml` (its image beside it).
    #[arg(long, required_unless_present = "graph", conflicts_with = "graph")]
    map: Option<PathBuf>,
    /// Start cell as X,Y (column, row; 0,0 is top-left).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_xy, required_unless_present_any = ["graph", "start_m"])]
    start: Option<(i64, i64)>,
    /// Goal cell as X,Y.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_xy, required_unless_present_any = ["graph", "goal_m"])]
    goal: Option<(i64, i64)>,
    /// Start in the map frame as X,Y[,THETA] (metres, radians; ROS YAML maps). THETA sets the
    /// --lattice start heading (nearest of 16).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_world, conflicts_with = "start")]
    start_m: Option<WorldPoint>,
    /// Goal in the map frame as X,Y[,THETA] (metres, radians). With --lattice, THETA is
    /// checked for collision; the goal is reached at any heading.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_world, conflicts_with = "goal")]
    goal_m: Option<WorldPoint>,
    /// What unknown cells of a ROS map are: obstacles (default) or free.
    #[arg(long, value_enum, default_value_t = UnknownArg::Obstacle)]
    unknown: UnknownArg,
    /// JSON graph file (see the README) instead of a map.
    #[arg(long, requires_all = ["start_node", "goal_node"])]
    graph: Option<PathBuf>,
    /// Start node id of `--graph`.
    #[arg(long, allow_hyphen_values = true)]
    start_node: Option<u64>,
    /// Goal node id of `--graph`.
    #[arg(long, allow_hyphen_values = true)]
    goal_node: Option<u64>,
    /// 4 or 8 neighbours (8: no corner cutting, diagonals cost √2).
    #[arg(long, allow_hyphen_values = true, default_value_t = 8, value_parser = parse_connectivity)]
    connectivity: u8,
    /// Search algorithm.
    #[arg(long, default_value = "astar", value_parser = parse_plan_algo)]
    algo: Algorithm,
    /// Heuristic weight ε for `wastar` (≥ 1).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_eps, default_value = "2.0")]
    eps: f64,
    /// ε schedule of `ara` and `adfa`: decreasing numbers ≥ 1; the last is the final bound
    /// (usually 1).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_schedule, default_value = "2.5,1.5,1")]
    eps_schedule: adfa_search_core::EpsList,
    /// Wall-clock limit of the search itself (e.g. 20ms, at least 1us), counted from its
    /// start: loading the map and building layers and caches are not charged to it.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_duration)]
    time_limit: Option<std::time::Duration>,
    /// With --time-limit on `ara`/`adfa`: produce a first solution even after the deadline.
    #[arg(long)]
    at_least_one: bool,
    /// Rectangular body LENGTHxWIDTH in metres (e.g. 0.7x0.3); needs --resolution (or a ROS
    /// map, whose YAML gives it).
    #[arg(long, allow_hyphen_values = true)]
    footprint: Option<String>,
    /// Cell size in metres (ROS maps: taken from the YAML).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_positive)]
    resolution: Option<f64>,
    /// Cost layer around obstacles (with --footprint).
    #[arg(long, value_enum, default_value_t = LayerChoice::Paper)]
    layer: LayerChoice,
    /// F0, the edge-cell level, in the paper's units (a straight move costs 10).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_non_negative, default_value = "15")]
    f0: f64,
    /// F1, the corner-cell level, in the paper's units.
    #[arg(long, allow_hyphen_values = true, value_parser = parse_non_negative, default_value = "5")]
    f1: f64,
    /// Rings of cells beyond the dilation that carry a level (≤ 64).
    #[arg(long, allow_hyphen_values = true, default_value_t = 2, value_parser = clap::value_parser!(u32).range(0..=64))]
    rings: u32,
    /// Plan over (x, y, θ) with 16 headings and turns in place (with --footprint).
    #[arg(long, requires = "footprint")]
    lattice: bool,
    /// Body check of footprint plans.
    #[arg(long, value_enum, default_value_t = BodyCheck::Exact)]
    body: BodyCheck,
    /// Also report the path smoothed (with --footprint): shortcuts wherever the body's whole
    /// motion stays free (footprint-checked, not point line of sight) and the reference point
    /// keeps --smooth-clearance from obstacles.
    #[arg(long, requires = "footprint")]
    smooth: bool,
    /// Clearance in metres that --smooth's shortcuts keep between the reference point and the
    /// obstacles (default: the body's inscribed radius, which the raw path keeps too).
    #[arg(long, allow_hyphen_values = true, requires = "smooth", value_parser = parse_non_negative)]
    smooth_clearance: Option<f64>,
    /// Write an SVG of the map, the layer and the path (grid plans).
    #[arg(long)]
    svg: Option<PathBuf>,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Instead of one plan, print the anytime quality profile of the query: ARA*,
    /// restarting weighted A* and AD* at 1, 2, 5, 10, 20 and 50 ms, then after blocking
    /// the optimal path 12 cells ahead and at its middle (AD* updates its search, the others
    /// start over). `ara`/`adstar` profile the grid, `adfa` the FA* level (point robot).
    #[arg(long, conflicts_with_all = ["graph", "footprint", "time_limit", "at_least_one", "svg"])]
    profile: bool,
}

impl PlanArgs {
    /// Refuses combinations in which a flag would do nothing, before any file is read: one
    /// line naming the flag and saying what would make it meaningful.
    pub fn validate(&self, given: &super::Given) -> Result<(), CliError> {
        use super::inert;
        let anytime = self.algo.is_anytime();
        if self.algo == Algorithm::Adstar && (self.graph.is_some() || self.footprint.is_some()) {
            return Err(CliError::new(
                "--algo adstar plans on a map with a point robot (no --graph, no --footprint)",
            ));
        }
        if self.profile && !anytime {
            return Err(inert(
                "--profile",
                "it profiles the anytime planners: use --algo ara, adfa or adstar",
            ));
        }
        if given.has("eps") && self.algo != Algorithm::Wastar {
            return Err(inert(
                "--eps",
                if anytime {
                    "it is the weight of --algo wastar (ara and adfa take --eps-schedule)"
                } else {
                    "it is the weight of --algo wastar"
                },
            ));
        }
        if given.has("eps_schedule") && !anytime {
            return Err(inert(
                "--eps-schedule",
                "it is the schedule of --algo ara or adfa (wastar takes --eps)",
            ));
        }
        if given.has("at_least_one") {
            if !matches!(self.algo, Algorithm::Ara | Algorithm::Adfa) {
                return Err(inert(
                    "--at-least-one",
                    "it applies to --algo ara or adfa with --time-limit",
                ));
            }
            if self.time_limit.is_none() {
                return Err(inert(
                    "--at-least-one",
                    "without --time-limit the search always runs to its first solution; add --time-limit",
                ));
            }
        }
        if self.graph.is_some() {
            const GRID_ONLY: [(&str, &str); 15] = [
                ("start", "--start"),
                ("goal", "--goal"),
                ("start_m", "--start-m"),
                ("goal_m", "--goal-m"),
                ("unknown", "--unknown"),
                ("svg", "--svg"),
                ("footprint", "--footprint"),
                ("resolution", "--resolution"),
                ("connectivity", "--connectivity"),
                ("layer", "--layer"),
                ("body", "--body"),
                ("lattice", "--lattice"),
                ("f0", "--f0"),
                ("f1", "--f1"),
                ("rings", "--rings"),
            ];
            if let Some((_, flag)) = GRID_ONLY.iter().find(|(id, _)| given.has(id)) {
                return Err(inert(
                    flag,
                    "it applies to plans on a map (--map), not to --graph",
                ));
            }
            if self.algo.uses_layer() {
                return Err(CliError::new(format!(
                    "--algo {} needs a map (it searches over the FA* obstacle level of a grid); on a --graph use --algo {}",
                    self.algo,
                    if self.algo.is_anytime() {
                        "ara"
                    } else {
                        "astar"
                    }
                )));
            }
            return Ok(());
        }
        if given.has("unknown") && !self.map.as_deref().is_some_and(super::map::is_ros_yaml) {
            return Err(inert(
                "--unknown",
                "it applies to ROS YAML maps (--map M.yaml), whose cells can be unknown",
            ));
        }
        for (id, flag) in [("start_node", "--start-node"), ("goal_node", "--goal-node")] {
            if given.has(id) {
                return Err(inert(
                    flag,
                    "it names a node of --graph; plans on a map take --start/--goal",
                ));
            }
        }
        let levels = [("f0", "--f0"), ("f1", "--f1"), ("rings", "--rings")];
        let level_given = levels.iter().find(|(id, _)| given.has(id)).map(|(_, f)| *f);
        if self.footprint.is_none() {
            for (id, flag) in [("layer", "--layer"), ("body", "--body")] {
                if given.has(id) {
                    return Err(inert(
                        flag,
                        "it applies to footprint plans: add --footprint LENGTHxWIDTH --resolution R",
                    ));
                }
            }
            if let Some(flag) = level_given.filter(|_| !self.algo.uses_layer()) {
                return Err(inert(
                    flag,
                    "a point robot has no cost layer but with --algo fa or adfa (the paper's F0/F1 rings); or plan a body with --footprint",
                ));
            }
            return Ok(());
        }
        if self.lattice {
            if given.has("body") {
                return Err(inert(
                    "--body",
                    "--lattice always checks the exact body at every heading",
                ));
            }
            if given.has("connectivity") {
                return Err(inert(
                    "--connectivity",
                    "--lattice plans have their own moves (16 headings, turns in place)",
                ));
            }
        } else if self.connectivity == 4 {
            return Err(CliError::new(
                "--connectivity 4 does not apply to footprint plans: they are 8-connected (--lattice has its own moves)",
            ));
        }
        match self.layer {
            LayerChoice::None => {
                if let Some(flag) = level_given {
                    return Err(inert(
                        flag,
                        "--layer none has no levels; use --layer paper (or inflation, for --f0 and --rings)",
                    ));
                }
            }
            LayerChoice::Inflation if given.has("f1") => {
                return Err(inert(
                    "--f1",
                    "the inflation layer has no corner level (--f0 is its peak, --rings its width); --f1 is for --layer paper",
                ));
            }
            _ => {}
        }
        Ok(())
    }
}

impl PlanArgs {
    /// What `--profile` reads (see `profile.rs`).
    fn profile_query(&self) -> super::profile::ProfileQuery<'_> {
        super::profile::ProfileQuery {
            map: self.map.as_deref().unwrap_or(std::path::Path::new("")),
            start: self.start,
            goal: self.goal,
            start_m: self.start_m,
            goal_m: self.goal_m,
            unknown: self.unknown,
            connectivity: self.connectivity,
            fa_level: (self.algo == Algorithm::Adfa).then_some((self.f0, self.f1, self.rings)),
            schedule: &self.eps_schedule,
            json: self.json,
        }
    }
}

/// Parses a connectivity: 4 or 8.
pub fn parse_connectivity(s: &str) -> Result<u8, String> {
    match s.trim() {
        "4" => Ok(4),
        "8" => Ok(8),
        _ => Err(format!("connectivity must be 4 or 8, got '{s}'")),
    }
}

/// Parses a finite number > 0.
pub fn parse_positive(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v > 0.0 => Ok(v),
        _ => Err(format!("expected a finite number > 0, got '{s}'")),
    }
}

/// Largest layer level (`--f0`, `--f1`) accepted, in the paper's units: path costs summed
/// over every cell of the largest map stay far from overflowing.
pub const MAX_LEVEL: f64 = 1e12;

/// Parses a layer level: a number from 0 to [`MAX_LEVEL`].
pub fn parse_non_negative(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if (0.0..=MAX_LEVEL).contains(&v) => Ok(v),
        _ => Err(format!(
            "expected a number from 0 to {MAX_LEVEL:e}, got '{s}'"
        )),
    }
}

/// The JSON report of `adfa plan`.
#[derive(Serialize, Debug, Default)]
pub struct PlanReport {
    /// Whether a path was found.
    pub found: bool,
    /// Path cost (moves of 1 and √2, plus layer costs), `null` without a path.
    pub cost: Option<f64>,
    /// Number of moves (lattice: forward moves and turns).
    pub steps: usize,
    /// Nodes expanded.
    pub expansions: u64,
    /// Nodes put on the open list.
    pub generated: u64,
    /// Search time in seconds (the search only, what `--time-limit` limits).
    pub seconds: f64,
    /// Seconds spent before the search started: reading the map or graph, building the
    /// layers, body checkers and caches.
    pub setup_seconds: f64,
    /// Proven suboptimality bound of the path (`cost ≤ bound × optimal`).
    pub bound: Option<f64>,
    /// Algorithm name.
    pub algo: String,
    /// The path as `[x, y]` cells (grids), empty without a path.
    pub path: Vec<[u32; 2]>,
    /// The path as node ids (graphs).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub path_ids: Option<Vec<u64>>,
    /// Headings (0..16, see `adfa_footprint::PRIMITIVES`) of the poses along the path, with
    /// --lattice and --body exact (even headings only): a pose per move, so a turn in place
    /// repeats its cell of `path`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub headings: Option<Vec<u8>>,
    /// The path in the map frame (ROS maps): cell centres `[x, y]` in metres, one per `path`
    /// cell; with --lattice and --body exact `[x, y, θ]` (θ in radians), one per pose like
    /// `headings`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub path_m: Option<Vec<Vec<f64>>>,
    /// Geometric length of the path in metres (with --resolution or a ROS map).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub length_m: Option<f64>,
    /// Smallest distance in metres from a path cell centre to an obstacle cell.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub min_clearance: Option<f64>,
    /// The footprint model (`exact`, `dilated`, `lattice`), with --footprint.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub model: Option<String>,
    /// With --footprint and a path: whether the body is free along the whole motion (driving
    /// each move with its heading along it, turning in place where the heading changes).
    /// Always true for the exact models, which check every move and turn; checked after the
    /// search for `dilated`, whose search only keeps a point clear of the dilated map.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub collision_free: Option<bool>,
    /// Direction changes of the path (footprint plans; turns in place of the lattice that do
    /// not change the direction of travel do not count).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub turns: Option<usize>,
    /// The smoothed path (`--smooth`): `{length_m, turns, min_clearance, path}`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothed: Option<super::smooth::SmoothedReport>,
    /// A footprint plan's note: with no path, the model that found none and the others to
    /// try; with a `dilated` path that collides, where.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hint: Option<String>,
    /// Every improved solution of `ara` / `adfa`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub improvements: Option<Vec<ImprovementReport>>,
    /// How the search ended: `found`, `no_path`, `deadline`, `expansions`, `cancelled`.
    pub status: String,
}

/// One improvement of an anytime plan.
#[derive(Serialize, Debug, Clone)]
pub struct ImprovementReport {
    /// ε of the iteration.
    pub eps: f64,
    /// Path cost.
    pub cost: f64,
    /// Proven bound: cost ≤ bound × optimal.
    pub bound: f64,
    /// Seconds since the search started (setup not included).
    pub seconds: f64,
    /// Expansions since the search started.
    pub expansions: u64,
}

impl From<&Improvement<f64>> for ImprovementReport {
    fn from(imp: &Improvement<f64>) -> Self {
        ImprovementReport {
            eps: imp.eps,
            cost: imp.cost,
            bound: imp.bound,
            seconds: imp.seconds,
            expansions: imp.expansions,
        }
    }
}

/// A finished search: its outcome and path.
struct Planned<N> {
    outcome: SearchOutcome<N, f64>,
    path: Vec<N>,
    improvements: Option<Vec<ImprovementReport>>,
    /// Seconds from the command's start to the search's start.
    setup_seconds: f64,
}

/// What `search` runs.
struct Method<'a> {
    algo: Algorithm,
    eps: f64,
    schedule: &'a adfa_search_core::EpsList,
    /// Relative: resolved when the search starts, so setup is not charged to it.
    budget: Budget,
    at_least_one: bool,
    /// When the command started (setup is measured from here).
    started: Instant,
}

/// Runs the selected algorithm on any dense space with `f64` costs.
fn search<S, G, H>(
    space: &S,
    (start, start_label): (S::Node, &str),
    goal: &G,
    heuristic: &H,
    m: &Method<'_>,
) -> Result<Planned<S::Node>, CliError>
where
    S: DenseSpace<Cost = f64>,
    G: Goal<S::Node>,
    H: Heuristic<S::Node, f64>,
{
    if !space.is_valid_node(start) {
        return Err(CliError::new(format!(
            "start {start_label} is not a valid position: the body collides there, or the cost layer makes it impassable"
        )));
    }
    let mut engine = Engine::new();
    let mut path = Vec::new();
    let mut improvements = None;
    let setup_seconds = m.started.elapsed().as_secs_f64();
    let outcome = match m.algo {
        Algorithm::Dijkstra => engine.search_into(
            space,
            start,
            goal,
            &ZeroHeuristic,
            &SearchParams::astar().with_budget(m.budget.clone()),
            &mut path,
            &mut (),
        )?,
        _ if !m.algo.is_anytime() => {
            let w = if m.algo == Algorithm::Wastar {
                m.eps
            } else {
                1.0
            };
            engine.search_into(
                space,
                start,
                goal,
                heuristic,
                &SearchParams::weighted(w).with_budget(m.budget.clone()),
                &mut path,
                &mut (),
            )?
        }
        Algorithm::Adstar => {
            return Err(CliError::new(
                "--algo adstar plans on a map with a point robot",
            ));
        }
        _ => {
            let cfg =
                AnytimeConfig::new(m.schedule.clone()).with_at_least_one_solution(m.at_least_one);
            let mut ara = AraStar::new(cfg);
            let mut list = Vec::new();
            let o = ara.search_anytime(
                space,
                SearchQuery::new(start, goal, heuristic).within(&m.budget),
                &mut path,
                |imp, _| list.push(ImprovementReport::from(imp)),
            )?;
            improvements = Some(list);
            o.into()
        }
    };
    Ok(Planned {
        outcome,
        path,
        improvements,
        setup_seconds,
    })
}

fn base_report<N>(p: &Planned<N>, algo: Algorithm) -> PlanReport {
    let found = p.outcome.status.is_found();
    PlanReport {
        found,
        cost: found.then(|| p.outcome.cost.unwrap_or(0.0)),
        steps: if found {
            p.path.len().saturating_sub(1)
        } else {
            0
        },
        expansions: p.outcome.stats.expanded,
        generated: p.outcome.stats.generated,
        seconds: p.outcome.stats.elapsed.as_secs_f64(),
        setup_seconds: p.setup_seconds,
        bound: found.then_some(p.outcome.bound),
        algo: algo.as_str().to_string(),
        improvements: p.improvements.clone(),
        status: status_name(p.outcome.status).to_string(),
        ..PlanReport::default()
    }
}

/// The JSON `status` of a search status.
pub(super) fn status_name(status: SearchStatus) -> &'static str {
    match status {
        SearchStatus::Found => "found",
        SearchStatus::NoPath => "no_path",
        SearchStatus::BudgetExhausted(BudgetLimit::Deadline) => "deadline",
        SearchStatus::BudgetExhausted(BudgetLimit::Expansions) => "expansions",
        SearchStatus::BudgetExhausted(BudgetLimit::Cancelled) => "cancelled",
    }
}

/// The layer chosen on the command line, as one [`NodeCost`] type.
enum CliLayer {
    None,
    Paper(ObstacleLevel<f64>),
    Inflation(Inflation<f64>),
}

impl NodeCost<Cell, f64> for CliLayer {
    #[inline]
    fn entry_cost(&self, cell: Cell) -> Option<f64> {
        match self {
            CliLayer::None => Some(0.0),
            CliLayer::Paper(l) => l.entry_cost(cell),
            CliLayer::Inflation(l) => l.entry_cost(cell),
        }
    }
}

impl NodeCost<Cell, f64> for &CliLayer {
    #[inline]
    fn entry_cost(&self, cell: Cell) -> Option<f64> {
        (**self).entry_cost(cell)
    }
}

/// The layer of the exact footprint models (the planner builds the dilated model's).
fn build_layer(grid: &GridMap, fp: &Footprint, args: &PlanArgs) -> Result<CliLayer, CliError> {
    let err = |e: adfa_grid_maps::LayerError| CliError::new(e.to_string());
    Ok(match footprint_layer(args, fp.inscribed_cells()) {
        PlannerLayer::None => CliLayer::None,
        PlannerLayer::Level(p) => CliLayer::Paper(ObstacleLevel::new(grid, p).map_err(err)?),
        PlannerLayer::Inflation(p) => CliLayer::Inflation(Inflation::new(grid, p).map_err(err)?),
    })
}

fn cells_xy(grid: &GridMap, cells: &[Cell]) -> Vec<[u32; 2]> {
    cells
        .iter()
        .map(|&c| {
            let (x, y) = grid.xy(c);
            [x, y]
        })
        .collect()
}

fn method(args: &PlanArgs, started: Instant) -> Method<'_> {
    let mut budget = Budget::unlimited();
    if let Some(limit) = args.time_limit {
        budget = budget.with_time_limit(limit);
    }
    Method {
        algo: args.algo,
        eps: args.eps,
        schedule: &args.eps_schedule,
        budget,
        at_least_one: args.at_least_one,
        started,
    }
}

pub fn run(args: PlanArgs, limits: &Limits) -> CliResult {
    let started = Instant::now();
    if args.profile {
        return super::profile::run(&args.profile_query(), limits);
    }
    let report = match &args.graph {
        Some(file) => plan_graph(file, &args, limits, started)?,
        None => plan_grid(&args, limits, started)?,
    };
    if args.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        print_text(&report)?;
    }
    Ok(0)
}

fn plan_graph(
    file: &std::path::Path,
    args: &PlanArgs,
    limits: &Limits,
    started: Instant,
) -> Result<PlanReport, CliError> {
    let g = graph_file::load_with(file, limits)
        .map_err(|e| CliError::new(format!("{}: {e}", quote::path(file))))?;
    let node = |id: Option<u64>, role: &str| {
        let id = id.ok_or_else(|| CliError::new(format!("--graph needs --{role}-node")))?;
        g.node_of(id)
            .ok_or_else(|| CliError::new(format!("{role} node {id} is not in the graph")))
    };
    let (s, t) = (
        node(args.start_node, "start")?,
        node(args.goal_node, "goal")?,
    );
    let method = method(args, started);
    let p = search(&g, (s, "node"), &Target(t), &g.heuristic(t), &method)?;
    let mut report = base_report(&p, args.algo);
    if report.found {
        report.path_ids = Some(p.path.iter().filter_map(|&n| g.id(n)).collect());
    } else {
        report.path_ids = Some(Vec::new());
    }
    Ok(report)
}

fn plan_grid(args: &PlanArgs, limits: &Limits, started: Instant) -> Result<PlanReport, CliError> {
    let map = args
        .map
        .as_ref()
        .ok_or_else(|| CliError::new("--map is required"))?;
    let loaded = super::map::load_map(map, limits, args.unknown)?;
    let start_pt = super::map::endpoint(&loaded, args.start, args.start_m, "start")?;
    let goal_pt = super::map::endpoint(&loaded, args.goal, args.goal_m, "goal")?;
    let resolution = super::map::resolution(args.resolution, &loaded)?;
    let super::map::LoadedMap { grid, robot, .. } = loaded;
    let robot = robot.as_ref();
    let (start_xy, goal_xy) = (start_pt.xy, goal_pt.xy);
    let cell_of = |(x, y): (i64, i64)| {
        grid.offset((0, 0), x, y)
            .ok_or_else(|| CliError::new(format!("cell ({x},{y}) is outside the map")))
    };
    let (start, goal) = (cell_of(start_xy)?, cell_of(goal_xy)?);
    let label = format!("({},{})", start_xy.0, start_xy.1);
    let method = method(args, started);
    let Some(fp_text) = &args.footprint else {
        if args.lattice {
            return Err(CliError::new("--lattice needs --footprint"));
        }
        return planner_run::plan_point(
            args,
            grid,
            robot,
            resolution,
            (start_xy, goal_xy),
            started,
        );
    };
    if args.connectivity == 4 {
        return Err(CliError::new(
            "footprint planning is 8-connected (or --lattice)",
        ));
    }
    let res = resolution
        .ok_or_else(|| CliError::new("--footprint needs --resolution (or a ROS YAML map)"))?;
    let fp = Footprint::parse(fp_text, res).map_err(|e| CliError::new(e.to_string()))?;
    fp.check_fits(&grid)
        .map_err(|e| CliError::new(e.to_string()))?;
    // Built once the start and goal are known to be valid (the exact models check them
    // with a few exact tests first): a refused query pays for no layer or cache.
    // The paper's level, kept for drawing.
    let mut level: Option<ObstacleLevel<f64>> = None;
    let model = FootprintModel::of(args);
    let mut pose_path_m = None;
    let mut dilated_fault = None;
    let mut body_checker: Option<PoseChecker> = None;
    let (p_cells, mut report, headings) = if model != FootprintModel::Dilated {
        // Both exact models plan over (cell, heading) poses with every turn in place checked:
        // the lattice with 16 headings, the 8-connected grid with the 8 grid directions (and
        // a free start heading).
        let lattice = model == FootprintModel::Lattice;
        let step = if lattice { 1 } else { 2 };
        let per_cell = adfa_footprint::HEADINGS + usize::from(!lattice);
        let poses = grid.padded_len() as u64 * per_cell as u64;
        if poses > limits.max_cells {
            return Err(CliError::new(format!(
                "{} on this {}x{} map needs {poses} poses ({per_cell} per cell), over the limit of {} (--max-cells)",
                if lattice {
                    "a lattice plan"
                } else {
                    "an exact footprint plan"
                },
                grid.width(),
                grid.height(),
                limits.max_cells
            )));
        }
        let of_headings = if lattice {
            "of 16"
        } else {
            "of the 8 grid directions"
        };
        // Refuse a start or goal in collision before building the checker (distance field,
        // caches): each costs a few exact tests here.
        let free_at = |cell: Cell| -> Vec<usize> {
            PoseChecker::free_headings(&grid, &fp, cell)
                .into_iter()
                .filter(|h| h % step == 0)
                .collect()
        };
        let start_free = free_at(start);
        if start_free.is_empty() {
            return Err(CliError::new(format!(
                "start ({},{}) is not a valid position: the body collides there at every heading ({of_headings})",
                start_xy.0, start_xy.1
            )));
        }
        let heading = match start_pt.grid_theta {
            Some(t) => {
                let h = nearest_heading(t, step);
                if !start_free.contains(&h) {
                    return Err(CliError::new(format!(
                        "start ({},{}) is not a valid position: the body collides there at heading {h} ({of_headings}) nearest the given THETA",
                        start_xy.0, start_xy.1
                    )));
                }
                h as u8
            }
            None if lattice => start_heading(&grid, &start_free, start, goal),
            None => LatticePose::UNHEADED,
        };
        let goal_free = free_at(goal);
        let goal_ok = match goal_pt.grid_theta {
            Some(t) => goal_free.contains(&nearest_heading(t, step)),
            None => !goal_free.is_empty(),
        };
        if !goal_ok {
            return Err(CliError::new(format!(
                "goal ({},{}) is not a valid position: the body collides there{}",
                goal_xy.0,
                goal_xy.1,
                if goal_pt.grid_theta.is_some() {
                    " at the given THETA"
                } else {
                    " at every heading"
                }
            )));
        }
        let layer = build_layer(&grid, &fp, args)?;
        let checker = PoseChecker::new(&grid, &fp).map_err(|e| CliError::new(e.to_string()))?;
        let base = if lattice {
            LatticeSpace::new(&grid, &checker, LatticeCosts::unit(0.25))
        } else {
            LatticeSpace::eight_headings(&grid, &checker, LatticeCosts::unit(0.25))
                .map(LatticeSpace::with_unheaded_starts)
        }
        .map_err(|e| CliError::new(e.to_string()))?;
        let space = Layered::new(base, OnCell(&layer));
        let s = LatticePose {
            cell: start,
            heading,
        };
        // The obstacle-aware lattice heuristic (same optimal costs as Euclidean, fewer
        // expansions): a lazy 2D cost-to-go from the goal with the same layer.
        let ctg = adfa_footprint::LatticeCostToGo::new(&grid);
        let h = ctg.heuristic(&base, &layer, goal, start);
        let p = search(&space, (s, &label), &CellGoal(goal), &h, &method)?;
        let report = base_report(&p, args.algo);
        let mut cells: Vec<Cell> = p.path.iter().map(|q| q.cell).collect();
        cells.dedup();
        // An unheaded start stands at the heading of its first move.
        let headings: Vec<u8> = p
            .path
            .iter()
            .enumerate()
            .map(|(i, q)| {
                if q.is_unheaded() {
                    p.path.get(i + 1).map_or(start_free[0] as u8, |n| n.heading)
                } else {
                    q.heading
                }
            })
            .collect();
        if let Some(r) = robot {
            let pose_cells = cells_xy(&grid, &p.path.iter().map(|q| q.cell).collect::<Vec<_>>());
            let angles: Vec<f64> = headings
                .iter()
                .map(|&h| adfa_footprint::heading_angle(usize::from(h)))
                .collect();
            pose_path_m = Some(super::map::path_m(r, &pose_cells, Some(&angles)));
        }
        body_checker = Some(checker);
        if let CliLayer::Paper(l) = layer {
            level = Some(l);
        }
        (cells, report, Some(headings))
    } else {
        // The paper's FA*: a point on the map dilated by the inscribed radius, charged the
        // layer's costs whatever the algorithm (as the exact models are).
        let r = fp.inscribed_cells();
        // Refuse a start or goal the body cannot hold before the planner builds its
        // whole-map layer (distance field, dilation): a few cells around each tell.
        let paper = args.layer == LayerChoice::Paper;
        for (xy, what) in [(start_xy, "start"), (goal_xy, "goal")] {
            if !holds_body(&grid, xy, r, paper) {
                return Err(too_close(what, xy));
            }
        }
        let options = PlannerOptions {
            frame: frame_of(robot, Some(res)),
            body: Body::Footprint(fp),
            layer: footprint_layer(args, r),
            layer_costs_always: true,
            ..planner_options(args)
        };
        let (planner, out, setup) =
            run_planner(grid.clone(), args, options, (start_xy, goal_xy), started)?;
        let report = planner_report(&planner, &out, args.algo, setup);
        let path = if report.found { planner.path() } else { &[] };
        if report.found {
            // FA* plans a point: check the whole body along the path, and say so when it
            // collides.
            let checker = PoseChecker::new(&grid, &fp).map_err(|e| CliError::new(e.to_string()))?;
            dilated_fault = super::smooth::motion_fault(&grid, &checker, path)?;
            body_checker = Some(checker);
        }
        if args.svg.is_some() {
            level = planner.level().cloned();
        }
        (path.to_vec(), report, None)
    };
    report.model = Some(model.name().to_string());
    if report.found {
        report.path = cells_xy(&grid, &p_cells);
        report.path_m =
            pose_path_m.or_else(|| robot.map(|r| super::map::path_m(r, &report.path, None)));
        report.length_m = Some(grid.path_length(&p_cells) * res);
        report.min_clearance = Some(min_clearance(&grid, &p_cells, res));
        report.headings = headings;
        if model == FootprintModel::Dilated {
            report.collision_free = Some(dilated_fault.is_none());
            report.hint = dilated_fault;
        } else {
            report.collision_free = Some(true);
        }
        report.turns = Some(super::smooth::turns(&grid, &p_cells));
        if let (true, Some(checker)) = (args.smooth, &body_checker) {
            match super::smooth::smooth(
                &grid,
                checker,
                &p_cells,
                args.smooth_clearance,
                model != FootprintModel::Dilated,
                robot,
            )? {
                Ok(s) => report.smoothed = Some(s),
                // A dilated path that collides says so already.
                Err(why) => {
                    report.hint = Some(match report.hint.take() {
                        Some(h) => format!("{h}; not smoothed"),
                        None => why,
                    })
                }
            }
        }
    } else if report.status == "no_path" {
        report.hint = Some(model.no_path_hint().to_string());
    }
    write_svg(
        args,
        &grid,
        robot,
        level.as_ref(),
        &p_cells,
        start_xy,
        goal_xy,
    )?;
    Ok(report)
}

/// The heading among `free` (headings at which the body stands free at `start`, not empty)
/// pointing most directly at the goal (lattice plans start from a standing robot of unknown
/// heading).
fn start_heading(grid: &GridMap, free: &[usize], start: Cell, goal: Cell) -> u8 {
    let (sx, sy) = grid.xy(start);
    let (gx, gy) = grid.xy(goal);
    let want = (f64::from(gy) - f64::from(sy)).atan2(f64::from(gx) - f64::from(sx));
    free.iter()
        .copied()
        .min_by(|&a, &b| {
            let da = angle_gap(adfa_footprint::heading_angle(a), want);
            let db = angle_gap(adfa_footprint::heading_angle(b), want);
            da.total_cmp(&db)
        })
        .unwrap_or(0) as u8
}

/// The heading (0..16, a multiple of `step`) nearest grid angle `theta`.
fn nearest_heading(theta: f64, step: usize) -> usize {
    (0..adfa_footprint::HEADINGS)
        .step_by(step)
        .min_by(|&a, &b| {
            angle_gap(adfa_footprint::heading_angle(a), theta)
                .total_cmp(&angle_gap(adfa_footprint::heading_angle(b), theta))
        })
        .unwrap_or(0)
}

/// The footprint model of a plan (`--lattice`, `--body`).
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
enum FootprintModel {
    /// The exact body on the 8-connected grid, turns in place checked.
    Exact,
    /// The paper's FA*: a point on the map dilated by the inscribed radius.
    Dilated,
    /// The (x, y, θ) lattice with 16 headings.
    Lattice,
}

impl FootprintModel {
    fn of(args: &PlanArgs) -> Self {
        match (args.lattice, args.body) {
            (true, _) => FootprintModel::Lattice,
            (false, BodyCheck::Exact) => FootprintModel::Exact,
            (false, BodyCheck::Dilated) => FootprintModel::Dilated,
        }
    }

    /// The name in the JSON report (`model`).
    fn name(self) -> &'static str {
        match self {
            FootprintModel::Exact => "exact",
            FootprintModel::Dilated => "dilated",
            FootprintModel::Lattice => "lattice",
        }
    }

    /// What to say when the model finds no path: its name and the other models.
    fn no_path_hint(self) -> &'static str {
        match self {
            FootprintModel::Exact => {
                "no path for the exact body on the 8-connected grid (--body exact: 8 headings, turns in place checked); the other models may find one: --lattice (16 headings, also exact) or --body dilated (the paper's FA*: a point on the map dilated by the inscribed radius, whose path is then checked for the whole body)"
            }
            FootprintModel::Lattice => {
                "no path on the (x, y, θ) lattice (--lattice: 16 headings, turns in place checked); --body dilated (the paper's FA*: a point on the map dilated by the inscribed radius) may find one, whose path is then checked for the whole body; --body exact (8 headings) is stricter but starts at any heading"
            }
            FootprintModel::Dilated => {
                "no path for a point on the map dilated by the body's inscribed radius (--body dilated, the paper's FA*); the exact models (--body exact, --lattice) keep at least that clearance too, so they are unlikely to find one"
            }
        }
    }
}

fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(std::f64::consts::TAU);
    d.min(std::f64::consts::TAU - d)
}

fn write_svg(
    args: &PlanArgs,
    grid: &GridMap,
    robot: Option<&adfa_grid_maps::ros::RobotMap>,
    level: Option<&ObstacleLevel<f64>>,
    path: &[Cell],
    start: (i64, i64),
    goal: (i64, i64),
) -> Result<(), CliError> {
    let Some(file) = &args.svg else { return Ok(()) };
    let mut svg = SvgMap::new(grid).title(format!("adfa plan ({})", args.algo));
    if let Some(r) = robot {
        svg = svg.cells(
            super::map::unknown_cells(r),
            super::map::UNKNOWN_COLOUR,
            1.0,
            "unknown",
        );
    }
    if let Some(l) = level {
        svg = svg.level(grid, l);
    }
    if !path.is_empty() {
        svg = svg.path(grid, path, "#1f77b4", "path");
    }
    svg = svg
        .marker(start.0 as u32, start.1 as u32, Marker::Start, "start")
        .marker(goal.0 as u32, goal.1 as u32, Marker::Goal, "goal");
    svg.save(file)
        .map_err(|e| CliError::new(format!("{}: cannot write: {e}", quote::path(file))))
}

fn print_text(r: &PlanReport) -> Result<(), CliError> {
    match r.cost {
        Some(cost) => {
            let mut line = format!(
                "found: cost {cost:.6}, {} steps, bound {:.3}, {} expansions, {:.3} ms search + {:.3} ms setup ({})",
                r.steps,
                r.bound.unwrap_or(f64::INFINITY),
                r.expansions,
                r.seconds * 1e3,
                r.setup_seconds * 1e3,
                r.algo
            );
            if let Some(l) = r.length_m {
                line.push_str(&format!(", length {l:.3} m"));
            }
            if let Some(c) = r.min_clearance {
                line.push_str(&format!(", min clearance {c:.3} m"));
            }
            if let Some(t) = r.turns {
                line.push_str(&format!(", {t} turns"));
            }
            outln!("{line}")?;
            if let Some(s) = &r.smoothed {
                outln!(
                    "{}",
                    super::smooth::text_line(s, r.length_m.unwrap_or(0.0), r.turns.unwrap_or(0))
                )?;
            } else if r.collision_free == Some(true) {
                if let Some(h) = &r.hint {
                    outln!("{h}")?;
                }
            }
            if let Some(ids) = &r.path_ids {
                outln!("path: {ids:?}")?;
            }
            if r.collision_free == Some(false) {
                outln!(
                    "warning: {}",
                    r.hint
                        .as_deref()
                        .unwrap_or("the body collides along the path")
                )?;
            }
            Ok(())
        }
        None => {
            outln!(
                "{}: {} expansions, {:.3} ms search + {:.3} ms setup ({})",
                // Out of budget is not "no path": a path may exist.
                match r.status.as_str() {
                    "no_path" => "no path",
                    other => other,
                },
                r.expansions,
                r.seconds * 1e3,
                r.setup_seconds * 1e3,
                r.algo
            )?;
            match &r.hint {
                Some(h) => outln!("{h}"),
                None => Ok(()),
            }
        }
    }
}
