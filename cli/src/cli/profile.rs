//! `adfa plan --profile`: the anytime quality profile of one query, and the AD* arm of
//! `adfa plan --algo adstar`.
//!
//! The profile runs ARA*, restarting weighted A* and AD* on the query, each with a 50 ms
//! horizon (each planner first runs the query once untimed, so that the timed run reuses
//! its allocations as a robot's long-lived planner does: the first touch of a large map's
//! arrays otherwise costs more than the search), and prints for each the best-so-far cost and proven bound at 1, 2, 5, 10,
//! 20 and 50 ms (from their improvement lists:
//! [`QualityProfile`](adfa_search_core::QualityProfile)). Then the map changes, twice (each
//! time from the original map): the cells within [`BLOCK_RADIUS`] of the optimal path's
//! cell [`AHEAD`] cells from the start (where a robot's sensor sees changes), then of its
//! middle cell, are blocked (start and goal kept free), and the three run again from the
//! start: AD* *updates* the search it had
//! converged on the old map (ε = 1, reached without a time limit: the robot had time
//! before the change), ARA* and restarting weighted A* start over. `--algo ara` and
//! `adstar` profile the plain grid, `adfa` the FA* obstacle level (F0/F1 rings around a
//! point robot, updated incrementally after the change; AD* is then "adstar-fa").

use super::map::{UnknownArg, WorldPoint, endpoint, load_map};
use super::output::outln;
use super::{CliError, CliResult};
use adfa_grid_maps::OctileTo;
use adfa_grid_maps::{
    Cell, CellChange, CellLayer, Connectivity, GridMap, GridSpace, LevelParams, Limits, MoveCosts,
    ObstacleLevel,
};
use adfa_search_core::{
    AdStar, AdStarStart, AnytimeConfig, AnytimeSearch, AraStar, Budget, DenseSpace, EpsList,
    HeuristicFactory, Layered, Predecessors, QualityProfile, RestartingWeighted, Target,
    profile_anytime,
};
use serde::Serialize;
use std::path::Path;
use std::time::Duration;

/// Cells within this Chebyshev distance of the optimal path's middle cell are blocked by the
/// profile's map change (a 5 × 5 square).
pub const BLOCK_RADIUS: i64 = 2;

/// What `--profile` needs from `adfa plan`'s arguments.
pub(super) struct ProfileQuery<'a> {
    pub map: &'a Path,
    pub start: Option<(i64, i64)>,
    pub goal: Option<(i64, i64)>,
    pub start_m: Option<WorldPoint>,
    pub goal_m: Option<WorldPoint>,
    pub unknown: UnknownArg,
    pub connectivity: u8,
    /// The FA* level's `--f0`, `--f1` (paper units) and `--rings`, for `--algo adfa`.
    pub fa_level: Option<(f64, f64, u32)>,
    pub schedule: &'a EpsList,
    pub json: bool,
}

/// One instant of a planner's profile.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct PointReport {
    /// Milliseconds since the query started.
    pub ms: f64,
    /// Best cost found by then, `null` before the first solution.
    pub cost: Option<f64>,
    /// Tightest proven bound by then (`cost ≤ bound × optimal`), `null` (∞) before the
    /// first solution.
    pub bound: Option<f64>,
    /// Expansions when that solution (or bound) was reported.
    pub expansions: u64,
}

/// One planner's profile.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct PlannerProfile {
    /// `ara`, `restart` (restarting weighted A*) or `adstar`.
    pub planner: String,
    /// One point per instant.
    pub points: Vec<PointReport>,
    /// Number of improvements reported within the horizon.
    pub improvements: usize,
}

/// Where the profile's map change blocks the optimal path.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Spot {
    /// [`AHEAD`] path cells from the robot (or the middle, on a shorter path): where a
    /// robot's sensor sees changes (the replay's default `--sensor`).
    Ahead,
    /// The middle of the path.
    Middle,
}

/// Path cells between the robot and the change of [`Spot::Ahead`].
pub const AHEAD: usize = 12;

impl Spot {
    /// `ahead` or `middle`.
    pub fn name(self) -> &'static str {
        match self {
            Spot::Ahead => "ahead",
            Spot::Middle => "middle",
        }
    }
}

/// A map change and the profiles after it.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ChangeReport {
    /// Where the path was blocked: `ahead` (12 path cells from the robot) or `middle`.
    pub at: String,
    /// Cells blocked (free before).
    pub blocked: usize,
    /// Nodes handed to AD*'s update (the blocked cells and, on the FA* level, every cell
    /// whose entry cost changed).
    pub changed: usize,
    /// Optimal cost after the change (A*), `null` when the goal became unreachable.
    pub optimal: Option<f64>,
    /// AD* (updating its converged search) and ARA*, restarting weighted A* (from scratch).
    pub planners: Vec<PlannerProfile>,
}

/// The JSON report of `adfa plan --profile`.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct ProfileReport {
    /// `grid` (`--algo ara`/`adstar`) or `fa-level` (`--algo adfa`).
    pub space: String,
    /// Start cell `[x, y]`.
    pub start: [u32; 2],
    /// Goal cell `[x, y]`.
    pub goal: [u32; 2],
    /// The profile's instants in milliseconds.
    pub instants_ms: Vec<f64>,
    /// Optimal cost (A*), `null` when the goal is unreachable.
    pub optimal: Option<f64>,
    /// ARA*, restarting weighted A* and AD* on the query.
    pub planners: Vec<PlannerProfile>,
    /// After each map change: blocked ahead of the robot, then at the path's middle (empty
    /// when the path is too short to block).
    pub changes: Vec<ChangeReport>,
}

/// Runs `adfa plan --profile`.
pub(super) fn run(q: &ProfileQuery<'_>, limits: &Limits) -> CliResult {
    let loaded = load_map(q.map, limits, q.unknown)?;
    let s = endpoint(&loaded, q.start, q.start_m, "start")?.xy;
    let g = endpoint(&loaded, q.goal, q.goal_m, "goal")?.xy;
    let grid = loaded.grid;
    let cell_of = |(x, y): (i64, i64)| {
        grid.offset((0, 0), x, y)
            .ok_or_else(|| CliError::new(format!("cell ({x},{y}) is outside the map")))
    };
    let (start, goal) = (cell_of(s)?, cell_of(g)?);
    let conn = if q.connectivity == 4 {
        Connectivity::Four
    } else {
        Connectivity::Eight
    };
    let instants = adfa_search_core::anytime::default_instants();
    let report = match q.fa_level {
        None => profile_grid(&grid, conn, start, goal, q.schedule, &instants)?,
        Some(levels) => profile_level(&grid, conn, levels, start, goal, q.schedule, &instants)?,
    };
    if q.json {
        outln!("{}", serde_json::to_string(&report)?)?;
    } else {
        print_text(&report)?;
    }
    Ok(0)
}

fn profile_grid(
    grid: &GridMap,
    conn: Connectivity,
    start: Cell,
    goal: Cell,
    schedule: &EpsList,
    instants: &[Duration],
) -> Result<ProfileReport, CliError> {
    let space = GridSpace::new(grid, conn, MoveCosts::unit());
    let mut report = before_change(grid, &space, "grid", start, goal, schedule, instants)?;
    for spot in [Spot::Ahead, Spot::Middle] {
        let mut ad = converged(&space, start, goal, schedule)?;
        let Some((after, blocked)) = blocked_copy(grid, ad.current_path(), spot, start, goal)
        else {
            break;
        };
        let space2 = GridSpace::new(&after, conn, MoveCosts::unit());
        let query = (start, goal, schedule, instants);
        report.changes.push(after_change(
            &space2, &mut ad, spot, &blocked, &blocked, query,
        )?);
    }
    Ok(report)
}

fn profile_level(
    grid: &GridMap,
    conn: Connectivity,
    (f0, f1, rings): (f64, f64, u32),
    start: Cell,
    goal: Cell,
    schedule: &EpsList,
    instants: &[Duration],
) -> Result<ProfileReport, CliError> {
    let params = LevelParams {
        f0: f0 / 10.0,
        f1: f1 / 10.0,
        rings,
        ..LevelParams::unit(0.0)
    };
    let level = ObstacleLevel::new(grid, params).map_err(|e| CliError::new(e.to_string()))?;
    let space = Layered::new(GridSpace::new(grid, conn, MoveCosts::unit()), &level);
    let mut report = before_change(grid, &space, "fa-level", start, goal, schedule, instants)?;
    for spot in [Spot::Ahead, Spot::Middle] {
        let mut ad = converged(&space, start, goal, schedule)?;
        let Some((after, blocked)) = blocked_copy(grid, ad.current_path(), spot, start, goal)
        else {
            break;
        };
        let level2 = updated_level(&level, &after, &blocked)?;
        let mut changed = blocked.clone();
        changed.extend(level2.1);
        let space2 = Layered::new(GridSpace::new(&after, conn, MoveCosts::unit()), &level2.0);
        let query = (start, goal, schedule, instants);
        report.changes.push(after_change(
            &space2, &mut ad, spot, &blocked, &changed, query,
        )?);
    }
    Ok(report)
}

/// `level` updated incrementally for the cells `blocked` on `after`, and the cells whose
/// entry cost changed.
fn updated_level(
    level: &ObstacleLevel<f64>,
    after: &GridMap,
    blocked: &[Cell],
) -> Result<(ObstacleLevel<f64>, Vec<Cell>), CliError> {
    let mut level2 = level.clone();
    let changes: Vec<CellChange> = blocked
        .iter()
        .map(|&c| {
            let (x, y) = after.xy(c);
            CellChange { x, y, free: false }
        })
        .collect();
    let update = level2
        .update(after, &changes)
        .map_err(|e| CliError::new(e.to_string()))?;
    Ok((level2, update.changed))
}

/// The three profiles on the query.
fn before_change<S>(
    grid: &GridMap,
    space: &S,
    name: &str,
    start: Cell,
    goal: Cell,
    schedule: &EpsList,
    instants: &[Duration],
) -> Result<ProfileReport, CliError>
where
    S: DenseSpace<Node = Cell, Cost = f64> + Predecessors,
    OctileTo: HeuristicFactory<S>,
{
    if !space.is_valid_node(start) {
        return Err(CliError::new(
            "the start is not a valid position: the cost layer makes it impassable",
        ));
    }
    let mut planners = fresh_profiles(space, start, goal, schedule, instants)?;
    let mut ad = adstar(schedule)?;
    let plan = AdStarStart::Plan { start, goal };
    let mut run = || ad.run_anytime(space, plan, &horizon(instants));
    run().map_err(|e| CliError::new(e.to_string()))?; // warm-up, as for the others
    let run = run().map_err(|e| CliError::new(e.to_string()))?;
    planners.push(row(
        "adstar",
        &QualityProfile::from_improvements(&run.improvements, instants),
    ));
    let xy = |c: Cell| {
        let (x, y) = grid.xy(c);
        [x, y]
    };
    Ok(ProfileReport {
        space: name.to_string(),
        start: xy(start),
        goal: xy(goal),
        instants_ms: instants.iter().map(|d| d.as_secs_f64() * 1e3).collect(),
        optimal: optimal(space, start, goal)?,
        planners,
        changes: Vec::new(),
    })
}

/// The previous search of a change case: AD* run to ε = 1 without a time limit.
fn converged<S>(
    space: &S,
    start: Cell,
    goal: Cell,
    schedule: &EpsList,
) -> Result<AdStar<Cell, f64, OctileTo>, CliError>
where
    S: DenseSpace<Node = Cell, Cost = f64> + Predecessors,
    OctileTo: HeuristicFactory<S>,
{
    let mut ad = adstar(schedule)?;
    ad.run_anytime(
        space,
        AdStarStart::Plan { start, goal },
        &Budget::unlimited(),
    )
    .map_err(|e| CliError::new(e.to_string()))?;
    Ok(ad)
}

/// The profiles after the change: AD* updates `ad`, ARA* and restarting WA* start over.
fn after_change<S>(
    space: &S,
    ad: &mut AdStar<Cell, f64, OctileTo>,
    spot: Spot,
    blocked: &[Cell],
    changed: &[Cell],
    (start, goal, schedule, instants): (Cell, Cell, &EpsList, &[Duration]),
) -> Result<ChangeReport, CliError>
where
    S: DenseSpace<Node = Cell, Cost = f64> + Predecessors,
    OctileTo: HeuristicFactory<S>,
{
    let run = ad
        .run_anytime(
            space,
            AdStarStart::Update {
                robot: start,
                changed,
            },
            &horizon(instants),
        )
        .map_err(|e| CliError::new(e.to_string()))?;
    let mut planners = vec![row(
        "adstar",
        &QualityProfile::from_improvements(&run.improvements, instants),
    )];
    planners.extend(fresh_profiles(space, start, goal, schedule, instants)?);
    Ok(ChangeReport {
        at: spot.name().to_string(),
        blocked: blocked.len(),
        changed: changed.len(),
        optimal: optimal(space, start, goal)?,
        planners,
    })
}

/// ARA* and restarting weighted A* from scratch.
fn fresh_profiles<S>(
    space: &S,
    start: Cell,
    goal: Cell,
    schedule: &EpsList,
    instants: &[Duration],
) -> Result<Vec<PlannerProfile>, CliError>
where
    S: DenseSpace<Node = Cell, Cost = f64>,
    OctileTo: HeuristicFactory<S>,
{
    let h = OctileTo.toward(space, goal);
    let cfg = AnytimeConfig::new(schedule.clone());
    let query = (space, start, goal, &h, instants);
    Ok(vec![
        row("ara", &profile_of(AraStar::new(cfg.clone()), query)?),
        row("restart", &profile_of(RestartingWeighted::new(cfg), query)?),
    ])
}

/// The profile of one anytime search on (space, start, goal, heuristic, instants).
fn profile_of<S, A, H>(
    mut search: A,
    (space, start, goal, h, instants): (&S, Cell, Cell, &H, &[Duration]),
) -> Result<QualityProfile<f64>, CliError>
where
    S: DenseSpace<Node = Cell, Cost = f64>,
    A: AnytimeSearch<S>,
    H: adfa_search_core::Heuristic<Cell, f64>,
{
    let budget = Budget::unlimited();
    // Warm-up: the same run untimed, so the timed one reuses the allocations.
    profile_anytime(
        &mut search,
        space,
        start,
        &Target(goal),
        h,
        &budget,
        instants,
    )?;
    Ok(profile_anytime(
        &mut search,
        space,
        start,
        &Target(goal),
        h,
        &budget,
        instants,
    )?)
}

fn adstar(schedule: &EpsList) -> Result<AdStar<Cell, f64, OctileTo>, CliError> {
    Ok(AdStar::new(OctileTo).with_schedule(schedule)?)
}

/// The profile's horizon: its last instant.
fn horizon(instants: &[Duration]) -> Budget {
    Budget::unlimited().with_time_limit(instants.iter().copied().max().unwrap_or_default())
}

fn optimal<S>(space: &S, start: Cell, goal: Cell) -> Result<Option<f64>, CliError>
where
    S: DenseSpace<Node = Cell, Cost = f64>,
    OctileTo: HeuristicFactory<S>,
{
    let r = adfa_search_core::astar(space, start, goal, OctileTo.toward(space, goal))?;
    Ok(r.solution().map(|p| p.cost))
}

fn row(name: &str, p: &QualityProfile<f64>) -> PlannerProfile {
    PlannerProfile {
        planner: name.to_string(),
        points: p
            .points
            .iter()
            .map(|pt| PointReport {
                ms: pt.at.as_secs_f64() * 1e3,
                cost: pt.cost,
                bound: pt.cost.map(|_| pt.bound),
                expansions: pt.expansions,
            })
            .collect(),
        improvements: p.improvements.len(),
    }
}

/// A copy of `grid` with the free cells within [`BLOCK_RADIUS`] of the `spot` cell of
/// `path` blocked (never `start` or `goal`), and those cells; `None` when the path is too
/// short.
fn blocked_copy(
    grid: &GridMap,
    path: &[Cell],
    spot: Spot,
    start: Cell,
    goal: Cell,
) -> Option<(GridMap, Vec<Cell>)> {
    if path.len() < 2 * BLOCK_RADIUS as usize + 3 {
        return None;
    }
    let at = match spot {
        Spot::Ahead => AHEAD.min(path.len() / 2),
        Spot::Middle => path.len() / 2,
    };
    let (mx, my) = grid.xy(path[at]);
    let mut after = grid.clone();
    let mut blocked = Vec::new();
    for dy in -BLOCK_RADIUS..=BLOCK_RADIUS {
        for dx in -BLOCK_RADIUS..=BLOCK_RADIUS {
            let Some(c) = grid.offset((mx, my), dx, dy) else {
                continue;
            };
            if c != start && c != goal && grid.is_free(c) {
                after.set(c, false);
                blocked.push(c);
            }
        }
    }
    Some((after, blocked))
}

fn cell_text(p: &PointReport) -> String {
    match (p.cost, p.bound) {
        (Some(c), Some(b)) => format!("{c:.1}/{b:.2}"),
        _ => "-".to_string(),
    }
}

fn print_table(planners: &[PlannerProfile], instants: &[f64]) -> Result<(), CliError> {
    let mut head = format!("  {:<9}", "planner");
    for ms in instants {
        head.push_str(&format!(" {:>13}", format!("{ms} ms")));
    }
    outln!("{head}")?;
    for p in planners {
        let mut line = format!("  {:<9}", p.planner);
        for pt in &p.points {
            line.push_str(&format!(" {:>13}", cell_text(pt)));
        }
        outln!("{line}")?;
    }
    Ok(())
}

fn print_text(r: &ProfileReport) -> Result<(), CliError> {
    let opt = |o: Option<f64>| o.map_or("no path".to_string(), |c| format!("{c:.3}"));
    outln!(
        "profile ({}) from ({},{}) to ({},{}), optimal {}: best cost/proven bound so far",
        r.space,
        r.start[0],
        r.start[1],
        r.goal[0],
        r.goal[1],
        opt(r.optimal)
    )?;
    print_table(&r.planners, &r.instants_ms)?;
    for c in &r.changes {
        let at = match c.at.as_str() {
            "ahead" => format!("{AHEAD} cells ahead of the robot"),
            _ => "at the path's middle".to_string(),
        };
        outln!(
            "after blocking {} cells {at} ({} changed nodes), optimal {}; adstar updates its converged search, ara and restart start over:",
            c.blocked,
            c.changed,
            opt(c.optimal)
        )?;
        print_table(&c.planners, &r.instants_ms)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use adfa_search_core::dijkstra;

    /// A 40 × 30 map with a wall across the middle (a gap at the bottom) and scattered
    /// blocks.
    fn map() -> GridMap {
        let mut g = GridMap::filled(40, 30, true).unwrap();
        for y in 0..26 {
            g.set_free(20, y, false).unwrap();
        }
        for i in 0..60u32 {
            let (x, y) = ((i * 7) % 40, (i * 11) % 30);
            if x != 20 && (x, y) != (2, 3) && (x, y) != (37, 5) {
                g.set_free(x, y, false).unwrap();
            }
        }
        g
    }

    fn dijkstra_cost<S: DenseSpace<Node = Cell, Cost = f64>>(
        s: &S,
        a: Cell,
        b: Cell,
    ) -> Option<f64> {
        dijkstra(s, a, b).unwrap().solution().map(|p| p.cost)
    }

    /// Every profile point is within its bound of Dijkstra, before and after the change, and
    /// the change blocks free cells only.
    fn check(report: &ProfileReport, before: Option<f64>, after: [Option<f64>; 2]) {
        let within = |p: &PlannerProfile, opt: Option<f64>| {
            assert_eq!(p.points.len(), 6);
            for pt in &p.points {
                match (pt.cost, pt.bound, opt) {
                    (Some(c), Some(b), Some(o)) => {
                        assert!(
                            b >= 1.0 && c <= b * o + 1e-9,
                            "{}: {c} > {b} x {o}",
                            p.planner
                        )
                    }
                    (None, None, _) => {}
                    other => panic!("{}: {other:?}", p.planner),
                }
            }
        };
        assert_eq!(report.instants_ms, [1.0, 2.0, 5.0, 10.0, 20.0, 50.0]);
        assert_eq!(report.optimal.is_some(), before.is_some());
        let names: Vec<&str> = report.planners.iter().map(|p| p.planner.as_str()).collect();
        assert_eq!(names, ["ara", "restart", "adstar"]);
        for p in &report.planners {
            within(p, before);
        }
        assert_eq!(report.changes.len(), 2, "a long enough path");
        for (c, (after, at)) in report
            .changes
            .iter()
            .zip(after.into_iter().zip(["ahead", "middle"]))
        {
            assert_eq!(c.at, at);
            assert!(c.blocked > 0 && c.changed >= c.blocked);
            assert_eq!(c.optimal.is_some(), after.is_some());
            if let (Some(a), Some(b)) = (c.optimal, after) {
                assert!((a - b).abs() < 1e-9, "{at}: {a} vs Dijkstra {b}");
            }
            let names: Vec<&str> = c.planners.iter().map(|p| p.planner.as_str()).collect();
            assert_eq!(names, ["adstar", "ara", "restart"]);
            for p in &c.planners {
                within(p, after);
            }
        }
    }

    /// The test query: map, start, goal, the paper's schedule, the default instants.
    fn query() -> (GridMap, Cell, Cell, EpsList, Vec<Duration>) {
        let grid = map();
        let (start, goal) = (grid.cell(2, 3).unwrap(), grid.cell(37, 5).unwrap());
        let instants = adfa_search_core::anytime::default_instants();
        (grid, start, goal, EpsList::paper(), instants)
    }

    /// The map as the profile changes it: blocked around the middle of the optimal path
    /// AD* converges to on `space`.
    fn changed_map<S>(
        grid: &GridMap,
        space: &S,
        spot: Spot,
        start: Cell,
        goal: Cell,
    ) -> (GridMap, Vec<Cell>)
    where
        S: DenseSpace<Node = Cell, Cost = f64> + Predecessors,
        OctileTo: HeuristicFactory<S>,
    {
        let mut ad = adstar(&EpsList::paper()).unwrap();
        let plan = AdStarStart::Plan { start, goal };
        ad.run_anytime(space, plan, &Budget::unlimited()).unwrap();
        blocked_copy(grid, ad.current_path(), spot, start, goal).unwrap()
    }

    #[test]
    fn grid_profile_against_dijkstra() {
        let (grid, start, goal, schedule, instants) = query();
        let r = profile_grid(
            &grid,
            Connectivity::Eight,
            start,
            goal,
            &schedule,
            &instants,
        )
        .unwrap();
        let space = GridSpace::new(&grid, Connectivity::Eight, MoveCosts::unit());
        let before = dijkstra_cost(&space, start, goal);
        let after = [Spot::Ahead, Spot::Middle].map(|spot| {
            let (after, blocked) = changed_map(&grid, &space, spot, start, goal);
            assert!(
                blocked
                    .iter()
                    .all(|&c| grid.is_free(c) && !after.is_free(c))
            );
            let i = usize::from(spot == Spot::Middle);
            assert_eq!(blocked.len(), r.changes[i].blocked);
            let space2 = GridSpace::new(&after, Connectivity::Eight, MoveCosts::unit());
            dijkstra_cost(&space2, start, goal)
        });
        check(&r, before, after);
    }

    #[test]
    fn level_profile_against_dijkstra() {
        let (grid, start, goal, schedule, instants) = query();
        let r = profile_level(
            &grid,
            Connectivity::Eight,
            (15.0, 5.0, 2),
            start,
            goal,
            &schedule,
            &instants,
        )
        .unwrap();
        assert_eq!(r.space, "fa-level");
        let params = LevelParams {
            f0: 1.5,
            f1: 0.5,
            rings: 2,
            ..LevelParams::unit(0.0)
        };
        let level = ObstacleLevel::new(&grid, params).unwrap();
        let space = Layered::new(
            GridSpace::new(&grid, Connectivity::Eight, MoveCosts::unit()),
            &level,
        );
        let before = dijkstra_cost(&space, start, goal);
        let after = [Spot::Ahead, Spot::Middle].map(|spot| {
            let (after, _) = changed_map(&grid, &space, spot, start, goal);
            // The level rebuilt from scratch on the changed map (the profile updates it).
            let level2 = ObstacleLevel::new(&after, params).unwrap();
            let space2 = Layered::new(
                GridSpace::new(&after, Connectivity::Eight, MoveCosts::unit()),
                &level2,
            );
            dijkstra_cost(&space2, start, goal)
        });
        check(&r, before, after);
    }
}
