//! The replay on the footprint lattice (`adfa replay --footprint LxW --resolution R
//! --lattice`): the robot is a pose (cell, heading) of a rectangular body, blobs change
//! cells, and every algorithm is a [`GridPlanner`] with [`BodyModel::Lattice`] (DFA*/ADFA*
//! with the obstacle level on the lattice), which keeps its pose checker in step with the
//! map and tells the replanner exactly the lattice poses each change affects.
//!
//! After every update each path is checked: it starts at the robot's pose and ends at the
//! goal pose, every step is a lattice move, its cost is the sum of its edges, every pose and
//! sampled intermediate pose of every move is collision-free by the replay's own R-tree/parry
//! [`CollisionChecker`] (not the cached stencils the lattice searches with), and its cost is
//! compared with a fresh lattice A*.

use super::report::{AlgoTotals, QueryRow, ReplayReport};
use super::rng::SplitMix64;
use super::sim::fresh_on;
use super::world::{BlobParams, World};
use super::{Algorithm, Query, ReplayConfig, ReplayError};
use adfa::planner::{Body, BodyModel, GridPlanner, MapFrame, PlannerOptions};
use adfa_footprint::{
    CollisionChecker, Footprint, LatticeCosts, LatticePose, LatticeSpace, PoseChecker,
    heading_angle,
};
use adfa_grid_maps::{Cell, CellChange, Connectivity, GridMap, ObstacleLevel};
use adfa_search_core::{Engine, ReplanOutcome, SearchError, SearchSpace, costs_agree};
use std::time::Instant;

/// Turn cost of one heading step (22.5°), in cells: as `adfa plan --lattice`.
const TURN: f64 = 0.25;

/// The planner options of `algo` on the lattice: the body `fp`, the paper's obstacle level
/// of [`ReplayConfig::level`] (at its own dilation radius) for the "F" algorithms, the time
/// limit on the anytime ones only.
fn lattice_options(config: &ReplayConfig, algo: Algorithm, fp: &Footprint) -> PlannerOptions {
    PlannerOptions {
        // The lattice has its own moves.
        connectivity: Connectivity::Eight,
        frame: MapFrame::with_resolution(fp.resolution()),
        body: Body::Footprint(*fp),
        body_model: BodyModel::Lattice,
        turn_cost: TURN,
        layer_radius: Some(config.level.radius),
        // The replay's reference heuristic, for every algorithm (as before the planner).
        cost_to_go: false,
        ..super::sim::planner_options(config, algo)
    }
}

/// The replay's own geometric checker, kept in step with the world: the validation oracle
/// (the planner searches with its cached stencils).
struct Geo {
    geo: CollisionChecker,
    free: Vec<bool>,
    scratch: Vec<CellChange>,
}

impl Geo {
    fn new(map: &GridMap, fp: &Footprint) -> Result<Self, ReplayError> {
        Ok(Geo {
            geo: CollisionChecker::new(map, fp).map_err(bad_footprint)?,
            free: map.raw().to_vec(),
            scratch: Vec::new(),
        })
    }

    /// Follows the cells the world flipped.
    fn sync(&mut self, grid: &GridMap, cells: &[Cell]) {
        self.scratch.clear();
        for &c in cells {
            let now = grid.is_free(c);
            if self.free[c.index()] != now {
                self.free[c.index()] = now;
                let (x, y) = grid.xy(c);
                self.scratch.push(CellChange { x, y, free: now });
            }
        }
        self.geo.update(&self.scratch);
    }
}

fn bad_footprint(e: adfa_footprint::FootprintError) -> ReplayError {
    ReplayError::InvalidParameter {
        name: "footprint",
        reason: e.to_string(),
    }
}

/// The fresh A* on the planner's current lattice.
fn fresh(
    planner: &GridPlanner,
    oracle: &mut Engine<LatticePose, f64>,
    scratch: &mut Vec<LatticePose>,
    from: LatticePose,
    goal: LatticePose,
) -> Result<(Option<f64>, u64), SearchError> {
    match planner.lattice_space() {
        Some(s) => {
            let h = s.lattice().euclidean(goal.cell);
            fresh_on(&s, &h, oracle, scratch, from, goal)
        }
        None => Ok((None, 0)),
    }
}

/// The free heading at `cell` closest to the direction of `toward`, and the one closest to the
/// opposite direction (the heading of arriving from `toward`).
fn pose_at(
    checker: &PoseChecker,
    grid: &GridMap,
    cell: Cell,
    toward: Cell,
) -> Option<(LatticePose, LatticePose)> {
    let (x, y) = grid.xy(cell);
    let (tx, ty) = grid.xy(toward);
    let want = (f64::from(ty) - f64::from(y)).atan2(f64::from(tx) - f64::from(x));
    let there = best_heading(checker, grid, cell, want)?;
    let back = best_heading(checker, grid, cell, want + std::f64::consts::PI)?;
    Some((there, back))
}

fn best_heading(
    checker: &PoseChecker,
    grid: &GridMap,
    cell: Cell,
    want: f64,
) -> Option<LatticePose> {
    (0..16usize)
        .filter(|&h| grid.is_free(cell) && checker.pose_free(cell, h))
        .min_by(|&a, &b| {
            let d = |h: usize| {
                let mut d = (heading_angle(h) - want).abs() % (2.0 * std::f64::consts::PI);
                if d > std::f64::consts::PI {
                    d = 2.0 * std::f64::consts::PI - d;
                }
                d
            };
            d(a).total_cmp(&d(b))
        })
        .map(|h| LatticePose {
            cell,
            heading: h as u8,
        })
}

/// [`pose_at`] at the nearest cell to `cell` (rings of growing Chebyshev radius up to
/// `reach`) where the body has a free pose: benchmark queries are drawn for point robots.
fn near_pose(
    checker: &PoseChecker,
    grid: &GridMap,
    cell: Cell,
    toward: Cell,
    reach: i64,
) -> Option<(LatticePose, LatticePose)> {
    let at = grid.xy(cell);
    // First where the body can turn all the way round (a pose by a wall may only drive
    // straight on), then anywhere it stands free.
    let spins = |c: Cell| grid.is_free(c) && (0..16).all(|t| checker.turn_free(c, t));
    for r in 0..=reach {
        for dy in -r..=r {
            for dx in -r..=r {
                if dx.abs().max(dy.abs()) != r {
                    continue;
                }
                if let Some(c) = grid.offset(at, dx, dy).filter(|&c| spins(c)) {
                    if let Some(p) = pose_at(checker, grid, c, toward) {
                        return Some(p);
                    }
                }
            }
        }
    }
    for r in 0..=reach {
        for dy in -r..=r {
            for dx in -r..=r {
                if dx.abs().max(dy.abs()) != r {
                    continue;
                }
                if let Some(c) = grid.offset(at, dx, dy) {
                    if let Some(p) = pose_at(checker, grid, c, toward) {
                        return Some(p);
                    }
                }
            }
        }
    }
    None
}

/// Whether the body stays collision-free along `path` by the geometric checker: every pose,
/// and 8 intermediate poses of every move (translation or rotation).
fn body_free(geo: &CollisionChecker, grid: &GridMap, path: &[LatticePose]) -> bool {
    let at = |p: LatticePose| {
        let (x, y) = grid.xy(p.cell);
        (
            f64::from(x),
            f64::from(y),
            heading_angle(p.heading as usize),
        )
    };
    if let Some(&p) = path.first() {
        let (x, y, a) = at(p);
        if geo.collides(x, y, a) {
            return false;
        }
    }
    path.windows(2).all(|w| {
        let ((x0, y0, a0), (x1, y1, a1)) = (at(w[0]), at(w[1]));
        let mut d = a1 - a0;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        (1..=8).all(|k| {
            let t = f64::from(k) / 8.0;
            !geo.collides(x0 + t * (x1 - x0), y0 + t * (y1 - y0), a0 + t * d)
        })
    })
}

/// What [`run_lattice`] returns: the report and the queries it left out.
#[derive(Debug)]
pub struct LatticeReplay {
    /// The report, with the keys of [`super::run`]'s.
    pub report: ReplayReport,
    /// Indices of the queries left out: no free pose of the body near the start or the goal,
    /// or the goal pose unreachable on the base map.
    pub skipped: Vec<usize>,
}

/// Replays `queries` on `map` with the body `fp` on the 16-heading lattice, every algorithm
/// of `config` (DFA*/ADFA* with the obstacle level of [`ReplayConfig::level`]). `step` is
/// lattice moves (forward moves and turn steps) per tick. Sequential (`jobs` is ignored).
///
/// Benchmark queries are drawn for point robots: each start and goal moves to the nearest
/// cell (within twice the body's circumscribed radius, plus 2) where the body can turn in
/// place all the way round (else where it has a free pose); the start faces the goal and the goal pose faces away from the start (the heading
/// of arriving from it), as near as free headings allow.
///
/// # Errors
/// As [`super::run`]; [`ReplayError::InvalidParameter`] for a body that does not fit.
pub fn run_lattice(
    map: &GridMap,
    queries: &[Query],
    config: &ReplayConfig,
    fp: &Footprint,
) -> Result<LatticeReplay, ReplayError> {
    config.validate()?;
    ObstacleLevel::<f64>::new(map, config.level).map_err(|e| ReplayError::InvalidParameter {
        name: "level",
        reason: e.to_string(),
    })?;
    if queries.is_empty() {
        return Err(ReplayError::NoQueries);
    }
    let n = config.queries.unwrap_or(queries.len()).min(queries.len());
    let checker = PoseChecker::new(map, fp).map_err(bad_footprint)?;
    let base = LatticeSpace::new(map, &checker, LatticeCosts::unit(TURN)).map_err(bad_footprint)?;
    let (mut oracle, mut scratch) = (Engine::new(), Vec::new());
    let mut picked = Vec::new();
    let mut skipped = Vec::new();
    for (index, q) in queries[..n].iter().enumerate() {
        let cell = |(x, y): (u32, u32), what: &str| {
            map.free_cell(x, y).map_err(|e| ReplayError::InvalidQuery {
                index,
                reason: format!("{what} ({x}, {y}): {e}"),
            })
        };
        let (s, g) = (cell(q.start, "start")?, cell(q.goal, "goal")?);
        let reach = 2 * fp.circumscribed_cells().ceil() as i64 + 2;
        let there = near_pose(&checker, map, s, g, reach).map(|p| p.0);
        let back = near_pose(&checker, map, g, s, reach).map(|p| p.1);
        let poses = there.zip(back);
        let reachable = poses.is_some_and(|(sp, gp)| {
            matches!(
                fresh_on(
                    &base,
                    &base.euclidean(gp.cell),
                    &mut oracle,
                    &mut scratch,
                    sp,
                    gp
                ),
                Ok((Some(_), _))
            )
        });
        match poses {
            Some(p) if reachable && p.0.cell != p.1.cell => picked.push((index, p)),
            _ => skipped.push(index),
        }
    }
    if picked.is_empty() {
        return Err(ReplayError::InvalidParameter {
            name: "footprint",
            reason: format!(
                "the body has no free pose, or no path, for any of the {n} queries (try a smaller body)"
            ),
        });
    }
    let mut parts: Vec<super::Part> = Vec::new();
    for &algo in &config.algos {
        for &(qi, (start, goal)) in &picked {
            let run = LatRun {
                qi,
                start,
                goal,
                algo,
                config,
            };
            let planner = GridPlanner::new(map.clone(), algo, lattice_options(config, algo, fp))
                .map_err(|e| ReplayError::InvalidParameter {
                    name: "footprint",
                    reason: e.to_string(),
                })?;
            let mut t = AlgoTotals::default();
            let row = run.simulate(World::new(map), Geo::new(map, fp)?, planner, &mut t)?;
            parts.push((algo, qi, t, row));
        }
    }
    let queries: Vec<usize> = picked.iter().map(|&(q, _)| q).collect();
    Ok(LatticeReplay {
        report: super::merge_parts(parts, &queries),
        skipped,
    })
}

struct LatRun<'c> {
    qi: usize,
    start: LatticePose,
    goal: LatticePose,
    algo: Algorithm,
    config: &'c ReplayConfig,
}

impl LatRun<'_> {
    fn path_ok(
        &self,
        geo: &Geo,
        p: &GridPlanner,
        out: &ReplanOutcome<LatticePose, f64>,
        robot: LatticePose,
    ) -> bool {
        let Some(cost) = out.cost else {
            return p.poses().is_empty();
        };
        let path = p.poses();
        out.solution().is_some()
            && path.first() == Some(&robot)
            && path.last() == Some(&self.goal)
            && p.path_cost().is_some_and(|c| costs_agree(c, cost, 1e-9))
            && body_free(&geo.geo, p.grid(), path)
    }

    fn simulate(
        &self,
        mut world: World,
        mut geo: Geo,
        mut agent: GridPlanner,
        t: &mut AlgoTotals,
    ) -> Result<QueryRow, ReplayError> {
        let err = |e| ReplayError::replan(self.algo, e);
        let serr = |e: SearchError| ReplayError::from((self.algo, e));
        let (mut oracle, mut scratch) = (Engine::new(), Vec::new());
        let cfg = self.config;
        let params = BlobParams {
            per_tick: cfg.blobs_per_tick,
            max_radius: cfg.blob_radius,
            sensor: cfg.sensor,
            vanish: cfg.vanish,
        };
        let first = agent.plan_poses(self.start, self.goal).map_err(err)?;
        let (opt0, fresh0) =
            fresh(&agent, &mut oracle, &mut scratch, self.start, self.goal).map_err(serr)?;
        t.plan_expansions += first.stats.expanded;
        t.record_bound(&first);
        if !self.path_ok(&geo, &agent, &first, self.start) || first.cost.is_some() != opt0.is_some()
        {
            t.invalid_paths += 1;
        }
        let (max_ticks, progress) = super::report::mission_pace(cfg, agent.poses().len(), opt0);
        let mut row = QueryRow {
            query: self.qi,
            algo: self.algo.as_str().to_string(),
            reached: false,
            ticks: 0,
            travelled: 0.0,
            initial_cost: first.cost,
            expansions: first.stats.expanded,
            fresh_expansions: fresh0,
        };
        let mut robot = self.start;
        let goal_cell = self.goal.cell;
        for tick in 0..max_ticks {
            if robot == self.goal {
                break;
            }
            row.ticks = tick + 1;
            let path = agent.poses();
            if path.len() > 1 {
                let k = (cfg.step as usize).min(path.len() - 1);
                // Turns in place add nothing.
                row.travelled += world
                    .grid
                    .polyline_length(path[..=k].iter().map(|p| p.cell));
                robot = path[k];
            }
            if robot == self.goal {
                break;
            }
            // The cells ahead on the path (the world draws blobs there).
            let mut remaining: Vec<Cell> = Vec::new();
            if let Some(r) = agent.poses().iter().position(|&p| p == robot) {
                for p in &agent.poses()[r..] {
                    if remaining.last() != Some(&p.cell) {
                        remaining.push(p.cell);
                    }
                }
            }
            let mut rng = SplitMix64::for_tick(cfg.seed, self.qi, tick);
            let changed = world.tick(&mut rng, tick, robot.cell, goal_cell, &remaining, &params);
            agent.apply(&world.changes_of(&changed)).map_err(err)?;
            geo.sync(&world.grid, &changed);
            let ends_valid = |a: &GridPlanner| {
                a.lattice_space()
                    .is_some_and(|s| s.is_valid_node(robot) && s.is_valid_node(self.goal))
            };
            let (mut opt, mut fresh_x) = (None, 0);
            let valid_ends = ends_valid(&agent);
            if valid_ends {
                (opt, fresh_x) =
                    fresh(&agent, &mut oracle, &mut scratch, robot, self.goal).map_err(serr)?;
            }
            let over_bound = match (opt, opt0) {
                (None, _) => true,
                (Some(o), Some(o0)) => {
                    let bound = (o0 - f64::from(tick + 1) * progress).max(0.0);
                    o > bound + 1e-9
                }
                (Some(_), None) => false,
            };
            // Blobs under the body are always taken back (the robot stands there).
            if !valid_ends || (over_bound && cfg.keep_goal_reachable) {
                let back = world.undo_appeared(tick);
                agent.apply(&world.changes_of(&back)).map_err(err)?;
                geo.sync(&world.grid, &back);
                (opt, fresh_x) =
                    fresh(&agent, &mut oracle, &mut scratch, robot, self.goal).map_err(serr)?;
            }
            let t0 = Instant::now();
            let out = agent.update_pose(robot).map_err(err)?;
            let seconds = t0.elapsed().as_secs_f64();
            let valid = self.path_ok(&geo, &agent, &out, robot);
            t.record_update(&mut row, &out, seconds, fresh_x, opt, valid);
        }
        t.finish_query(&mut row, robot == self.goal);
        Ok(row)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 48×40 room with walls and gaps; the replay on the lattice for every algorithm.
    #[test]
    fn every_algorithm_is_valid_on_the_lattice_and_dstar_lite_is_optimal() {
        let mut grid = GridMap::new(48, 40).unwrap();
        for y in 0..28 {
            grid.set_free(16, y, false).unwrap();
        }
        for y in 12..40 {
            grid.set_free(32, y, false).unwrap();
        }
        let fp = Footprint::new(0.4, 0.2, 0.1).unwrap();
        let queries = [
            Query {
                start: (4, 4),
                goal: (44, 36),
            },
            Query {
                start: (6, 34),
                goal: (42, 6),
            },
        ];
        let config = ReplayConfig {
            blobs_per_tick: 2,
            ..ReplayConfig::default()
        };
        let r = run_lattice(&grid, &queries, &config, &fp).unwrap();
        assert!(r.skipped.is_empty(), "skipped {:?}", r.skipped);
        let rep = r.report;
        for a in crate::replay::DEFAULT_ALGOS {
            let name = a.as_str();
            assert_eq!(rep.invalid_paths[name], 0, "{name}");
            assert_eq!(rep.missions[name], 2, "{name}");
            assert!(rep.replans[name] > 10, "{name}");
        }
        assert_eq!(rep.cost_ratio_max["dstar-lite"], Some(1.0));
        assert!(rep.expansion_ratio_vs_astar["dstar-lite"].unwrap() > 1.0);
        // Blobs did change the map: A* from scratch ran on every update.
        assert!(rep.expansions["astar"] > rep.expansions["dstar-lite"]);
    }

    /// The algorithms beyond the default set (AD*, plain and over the level, FA*, weighted
    /// A*) run on the lattice too: valid paths, every mission finished, AD*'s paths within
    /// its first ε of the fresh optimum and within their proven bounds.
    #[test]
    fn adstar_and_the_rest_of_the_registry_run_on_the_lattice() {
        let mut grid = GridMap::new(40, 32).unwrap();
        for y in 0..22 {
            grid.set_free(20, y, false).unwrap();
        }
        let fp = Footprint::new(0.4, 0.2, 0.1).unwrap();
        let queries = [Query {
            start: (4, 4),
            goal: (36, 28),
        }];
        let algos = [
            Algorithm::Astar,
            Algorithm::Fa,
            Algorithm::Wastar,
            Algorithm::Adstar,
            Algorithm::AdstarFa,
        ];
        let config = ReplayConfig {
            blobs_per_tick: 2,
            algos: algos.to_vec(),
            ..ReplayConfig::default()
        };
        let rep = run_lattice(&grid, &queries, &config, &fp).unwrap().report;
        for a in algos {
            let name = a.as_str();
            assert_eq!(rep.invalid_paths[name], 0, "{name}");
            assert_eq!(rep.finished[name], 1, "{name}");
        }
        for name in ["adstar", "adstar-fa"] {
            let worst = rep.cost_ratio_max[name].unwrap();
            assert!(
                (1.0 - 1e-9..=2.5 + 1e-9).contains(&worst),
                "{name}: {worst}"
            );
            assert!(rep.bound_max[name].unwrap() <= 2.5, "{name}");
            assert_eq!(rep.bound_unproven[name], 0, "{name}");
        }
    }

    /// A body that fits nowhere near the queries is refused with a typed error.
    #[test]
    fn a_body_that_fits_nowhere_is_an_error() {
        let grid = GridMap::new(20, 20).unwrap();
        let fp = Footprint::new(1.9, 1.9, 0.1).unwrap();
        let q = [Query {
            start: (1, 1),
            goal: (18, 18),
        }];
        let e = run_lattice(&grid, &q, &ReplayConfig::default(), &fp).unwrap_err();
        assert!(
            matches!(
                e,
                ReplayError::InvalidParameter {
                    name: "footprint",
                    ..
                }
            ),
            "{e}"
        );
    }
}
