//! The static part of the demo: one query, no changes; A*, FA*, footprint-exact A* and
//! ADFA* (ARA* over the FA* level), with the pictures of Fig. 2/9 and Fig. 6.

use super::DemoError;
use adfa_footprint::{
    CellGoal, Footprint, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace, OnCell,
    PoseChecker,
};
use adfa_grid_maps::render::Marker;
use adfa_grid_maps::{
    Cell, GridMap, GridSpace, LevelParams, ObstacleLevel, Octile, SvgMap, min_clearance,
};
use adfa_search_core::{
    AnytimeConfig, AnytimeSearch, AraStar, DenseSpace, Engine, EpsList, Goal, Heuristic, Layered,
    SearchOutcome, SearchParams, SearchQuery, SearchSpace, Target,
};
use serde::Serialize;
use std::path::Path;

/// The body, its FA* level and the map dilated by its inscribed radius.
pub(crate) struct FaSetup {
    pub footprint: Footprint,
    pub level: ObstacleLevel<f64>,
    pub dilated: GridMap,
    pub inscribed: f64,
    pub start: Cell,
    pub goal: Cell,
    /// Metres per cell.
    pub resolution: f64,
    /// Start and goal as (column, row).
    pub start_xy: (i64, i64),
    pub goal_xy: (i64, i64),
}

impl FaSetup {
    pub fn new(grid: &GridMap, scene: &super::DemoScene) -> Result<Self, DemoError> {
        let (l, w) = scene.body;
        let footprint =
            Footprint::new(l, w, scene.resolution).map_err(|e| DemoError::Setup(e.to_string()))?;
        let inscribed = footprint.inscribed_cells();
        let level = ObstacleLevel::new(grid, LevelParams::unit(inscribed))
            .map_err(|e| DemoError::Setup(e.to_string()))?;
        let dilated = level.dilated_map(grid);
        let (sx, sy) = scene.start;
        let (gx, gy) = scene.goal;
        let cell = |x: i64, y: i64| {
            let (Ok(x), Ok(y)) = (u32::try_from(x), u32::try_from(y)) else {
                return Err(DemoError::Setup(format!(
                    "cell ({x}, {y}) is outside the map"
                )));
            };
            Ok(dilated.free_cell(x, y)?)
        };
        let start = cell(sx, sy)?;
        let goal = cell(gx, gy)?;
        Ok(FaSetup {
            footprint,
            level,
            dilated,
            inscribed,
            start,
            goal,
            resolution: scene.resolution,
            start_xy: scene.start,
            goal_xy: scene.goal,
        })
    }
}

/// One static plan (a row of the static table).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct StaticRow {
    /// Algorithm and body model.
    pub algo: String,
    /// Path length through the cell centres in metres.
    pub length_m: Option<f64>,
    /// Path cost on the algorithm's own space (moves 1 / √2 plus level costs; the exact
    /// footprint model adds 0.25 per 22.5° turned in place).
    pub cost: Option<f64>,
    /// Moves.
    pub steps: usize,
    /// Expansions.
    pub expansions: u64,
    /// Search time in seconds.
    pub seconds: f64,
    /// Proven bound `cost ≤ bound × optimal` on its space.
    pub bound: Option<f64>,
    /// Smallest distance from a path cell centre to an obstacle, in metres.
    pub min_clearance_m: Option<f64>,
    /// The footprint model's path as lattice poses `(x, y, heading)` (heading 0..16 as
    /// [`PRIMITIVES`](adfa_footprint::PRIMITIVES); a turn in place repeats the cell), so its
    /// whole motion can be checked; empty for the point models. Not in the JSON.
    #[serde(skip)]
    pub poses: Vec<(u32, u32, u8)>,
}

/// One improvement of ADFA* on the static query.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct StepReport {
    /// ε of the iteration.
    pub eps: f64,
    /// Path cost.
    pub cost: f64,
    /// Proven bound.
    pub bound: f64,
    /// Seconds since the search started.
    pub seconds: f64,
    /// Expansions since the search started.
    pub expansions: u64,
    /// Path length in metres.
    pub length_m: f64,
    /// The path (cells), for the pictures.
    #[serde(skip)]
    pub path: Vec<(u32, u32)>,
}

/// The static results with their paths.
pub(crate) struct Statics {
    pub rows: Vec<StaticRow>,
    pub steps: Vec<StepReport>,
    pub astar_path: Vec<Cell>,
    pub fa_path: Vec<Cell>,
    pub exact_path: Vec<Cell>,
    /// Weighted FA* at ε = 2.5, 1.5 and FA* (ε = 1): row and path.
    pub eps_paths: Vec<(f64, StaticRow, Vec<Cell>)>,
}

/// Euclidean length through the cell centres, in metres.
pub(crate) fn length_m(grid: &GridMap, resolution: f64, cells: &[Cell]) -> f64 {
    grid.path_length(cells) * resolution
}

fn row(
    grid: &GridMap,
    resolution: f64,
    algo: &str,
    o: &SearchOutcome<Cell, f64>,
    path: &[Cell],
) -> StaticRow {
    let found = o.status.is_found();
    StaticRow {
        algo: algo.into(),
        length_m: found.then(|| length_m(grid, resolution, path)),
        cost: if found { o.cost } else { None },
        steps: if found {
            path.len().saturating_sub(1)
        } else {
            0
        },
        expansions: o.stats.expanded,
        seconds: o.stats.elapsed.as_secs_f64(),
        bound: found.then_some(o.bound),
        min_clearance_m: found.then(|| min_clearance(grid, path, resolution)),
        poses: Vec::new(),
    }
}

/// One search with a fresh engine: its outcome and path.
fn plan<S, G, H>(
    space: &S,
    start: Cell,
    goal: &G,
    h: &H,
    params: &SearchParams,
) -> Result<(SearchOutcome<Cell, f64>, Vec<Cell>), DemoError>
where
    S: DenseSpace<Node = Cell, Cost = f64>,
    G: Goal<Cell>,
    H: Heuristic<Cell, f64>,
{
    let mut engine = Engine::new();
    let mut path = Vec::new();
    let o = engine.search_into(space, start, goal, h, params, &mut path, &mut ())?;
    Ok((o, path))
}

pub(crate) fn run(grid: &GridMap, fa: &FaSetup) -> Result<Statics, DemoError> {
    let (start, goal) = (fa.start, fa.goal);
    let mut rows = Vec::new();
    // A*: a point robot on the raw map.
    let raw = GridSpace::eight(grid);
    let astar = SearchParams::astar();
    let (o, astar_path) = plan(&raw, start, &Target(goal), &Octile::new(&raw, goal), &astar)?;
    rows.push(row(
        grid,
        fa.resolution,
        "A* (point robot)",
        &o,
        &astar_path,
    ));
    // FA*: the map dilated by the inscribed radius, plus the paper's level.
    let inner = GridSpace::eight(&fa.dilated);
    let fa_space = Layered::new(inner, &fa.level);
    let h = Octile::new(&inner, goal);
    let (o, fa_path) = plan(&fa_space, start, &Target(goal), &h, &astar)?;
    rows.push(row(
        grid,
        fa.resolution,
        "FA* (dilated + level)",
        &o,
        &fa_path,
    ));
    // Weighted FA* at the paper's ε values (Fig. 6): each a separate search.
    let mut eps_paths = Vec::new();
    for eps in [2.5, 1.5] {
        let weighted = SearchParams::weighted(eps);
        let (o, path) = plan(&fa_space, start, &Target(goal), &h, &weighted)?;
        let r = row(
            grid,
            fa.resolution,
            &format!("FA* eps={eps} (weighted)"),
            &o,
            &path,
        );
        eps_paths.push((eps, r.clone(), path));
        rows.push(r);
    }
    eps_paths.push((1.0, rows[1].clone(), fa_path.clone()));
    // Footprint-exact A*: the model of `plan --body exact` (the 8 grid headings, the
    // rectangle checked along every move and across every turn in place, 0.25 per 22.5° of
    // turn, any start heading), plus the level; the lattice cost-to-go as the heuristic.
    let checker =
        PoseChecker::new(grid, &fa.footprint).map_err(|e| DemoError::Setup(e.to_string()))?;
    let exact = LatticeSpace::eight_headings(grid, &checker, LatticeCosts::unit(0.25))
        .map_err(|e| DemoError::Setup(e.to_string()))?
        .with_unheaded_starts();
    let exact_space = Layered::new(exact, OnCell(&fa.level));
    let s = LatticePose::unheaded(start);
    if !exact_space.is_valid_node(s) {
        return Err(DemoError::Setup(
            "the body collides at the demo start".into(),
        ));
    }
    let ctg = LatticeCostToGo::new(grid);
    let exact_h = ctg.heuristic(&exact, &fa.level, goal, start);
    let mut poses = Vec::new();
    let o = Engine::new().search_into(
        &exact_space,
        s,
        &CellGoal(goal),
        &exact_h,
        &astar,
        &mut poses,
        &mut (),
    )?;
    // Turns in place repeat a cell: the path drawn and measured is the cells visited.
    let mut exact_path: Vec<Cell> = poses.iter().map(|p| p.cell).collect();
    exact_path.dedup();
    let found = o.status.is_found();
    rows.push(StaticRow {
        algo: "A* (exact footprint)".into(),
        length_m: found.then(|| length_m(grid, fa.resolution, &exact_path)),
        cost: if found { o.cost } else { None },
        steps: if found {
            exact_path.len().saturating_sub(1)
        } else {
            0
        },
        expansions: o.stats.expanded,
        seconds: o.stats.elapsed.as_secs_f64(),
        bound: found.then_some(o.bound),
        min_clearance_m: found.then(|| min_clearance(grid, &exact_path, fa.resolution)),
        // The unheaded start stands at the heading of its first move.
        poses: poses
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let h = if p.is_unheaded() {
                    poses.get(i + 1).map_or(0, |n| n.heading)
                } else {
                    p.heading
                };
                let (x, y) = grid.xy(p.cell);
                (x, y, h)
            })
            .collect(),
    });
    // ADFA* on one query: ARA* over the FA* space, ε = 2.5, 1.5, 1.
    let mut ara = AraStar::new(AnytimeConfig::new(EpsList::paper()));
    let mut path = Vec::new();
    let mut steps = Vec::new();
    let o = ara.search_anytime(
        &fa_space,
        SearchQuery::new(start, &Target(goal), &h),
        &mut path,
        |imp, p| {
            steps.push(StepReport {
                eps: imp.eps,
                cost: imp.cost,
                bound: imp.bound,
                seconds: imp.seconds,
                expansions: imp.expansions,
                length_m: length_m(grid, fa.resolution, p),
                path: p.iter().map(|&c| grid.xy(c)).collect(),
            })
        },
    )?;
    let o: SearchOutcome<Cell, f64> = o.into();
    rows.push(row(
        grid,
        fa.resolution,
        "ADFA* (ARA* 2.5,1.5,1)",
        &o,
        &path,
    ));
    Ok(Statics {
        rows,
        steps,
        astar_path,
        fa_path,
        exact_path,
        eps_paths,
    })
}

pub(crate) fn save(svg: SvgMap, dir: &Path, name: &str) -> Result<String, DemoError> {
    let file = dir.join(name);
    svg.save(&file)
        .map_err(|source| DemoError::Io { path: file, source })?;
    Ok(name.to_string())
}

pub(crate) fn endpoints(svg: SvgMap, fa: &FaSetup) -> SvgMap {
    let (sx, sy) = fa.start_xy;
    let (gx, gy) = fa.goal_xy;
    svg.marker(sx as u32, sy as u32, Marker::Start, "start")
        .marker(gx as u32, gy as u32, Marker::Goal, "goal")
}

/// Writes `levels.svg` (Fig. 2/9) and `anytime_paths.svg` (Fig. 6).
pub(crate) fn pictures(
    grid: &GridMap,
    fa: &FaSetup,
    st: &Statics,
    dir: &Path,
) -> Result<Vec<String>, DemoError> {
    let px = 3.0;
    let levels = SvgMap::new(grid)
        .cell_size(px)
        .title(
            "FA* obstacle levels (dilated by the body's inscribed radius, F0/F1 rings) and paths",
        )
        .level(grid, &fa.level)
        .path(grid, &st.astar_path, "#7f7f7f", "A* (point robot)")
        .path(grid, &st.fa_path, "#1f77b4", "FA*")
        .path(grid, &st.exact_path, "#9467bd", "A* (exact footprint)");
    let mut files = vec![save(endpoints(levels, fa), dir, "levels.svg")?];
    let colours = ["#d62728", "#ff7f0e", "#1f77b4"];
    let mut any = SvgMap::new(grid)
        .cell_size(px)
        .title("FA* paths at ε = 2.5, 1.5, 1 (weighted A* over the FA* level)")
        .level(grid, &fa.level);
    for (i, (eps, r, path)) in st.eps_paths.iter().enumerate() {
        any = any.path(
            grid,
            path,
            colours[i % colours.len()],
            &format!(
                "ε = {eps}: cost {}, {} m, {} expansions",
                super::opt(r.cost, 2),
                super::opt(r.length_m, 2),
                r.expansions
            ),
        );
    }
    files.push(save(endpoints(any, fa), dir, "anytime_paths.svg")?);
    Ok(files)
}
