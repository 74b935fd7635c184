//! The tick loop of one query replayed by one algorithm: the robot is a
//! [`GridPlanner`](adfa::planner::GridPlanner), which owns the map, its layer and the
//! replanner; the world draws the blobs and hands the planner the same changes.

use super::report::{AlgoTotals, QueryRow};
use super::rng::SplitMix64;
use super::world::{BlobParams, World};
use super::{ReplayConfig, ReplayError};
use adfa::planner::{Algorithm, Body, GridPlanner, LayerChoice, MapFrame, PlannerOptions};
use adfa_grid_maps::{Cell, GridDistance, GridMap, OnGrid};
use adfa_search_core::{
    DenseSpace, Engine, Heuristic, ReplanOutcome, SearchError, SearchParams, Target, costs_agree,
};
use std::time::Instant;

/// The planner options of `algo` in a replay with `config`: the paper's obstacle level
/// (dilated by its radius) for the "F" algorithms only, the others on the map as drawn; the
/// time limit on the anytime ones only (A* and the other exact replanners are the
/// references and run to completion).
pub(crate) fn planner_options(config: &ReplayConfig, algo: Algorithm) -> PlannerOptions {
    let radius = if algo.uses_layer() {
        config.level.radius
    } else {
        0.0
    };
    PlannerOptions {
        connectivity: config.connectivity,
        frame: MapFrame::default(),
        body: if radius > 0.0 {
            Body::Disc(radius)
        } else {
            Body::Point
        },
        layer: LayerChoice::Level(config.level),
        relay: config.relay,
        splice: config.splice,
        schedule: config.schedule.clone(),
        adstar_fresh_fallback: config.fresh_fallback,
        time_limit: if algo.is_anytime() {
            config.time_limit
        } else {
            None
        },
        ..PlannerOptions::default()
    }
}

/// Replays query `qi` with `algo`, adding to `totals`.
pub(crate) fn replay_query(
    map: &GridMap,
    qi: usize,
    start: Cell,
    goal: Cell,
    algo: Algorithm,
    config: &ReplayConfig,
    totals: &mut AlgoTotals,
) -> Result<QueryRow, ReplayError> {
    let planner =
        GridPlanner::new(map.clone(), algo, planner_options(config, algo)).map_err(|e| {
            ReplayError::InvalidParameter {
                name: "level",
                reason: e.to_string(),
            }
        })?;
    let run = Run {
        qi,
        start,
        goal,
        algo,
        config,
    };
    run.simulate(World::new(map), planner, totals)
}

struct Run<'c> {
    qi: usize,
    start: Cell,
    goal: Cell,
    algo: Algorithm,
    config: &'c ReplayConfig,
}

/// A fresh A* from `from` to `goal` on the planner's current space: optimal cost and
/// expansions.
fn fresh(
    planner: &GridPlanner,
    engine: &mut Engine<Cell, f64>,
    scratch: &mut Vec<Cell>,
    from: Cell,
    goal: Cell,
) -> Result<(Option<f64>, u64), SearchError> {
    let space = planner.space();
    let h = GridDistance::new(space.grid_space(), goal);
    fresh_on(&space, &h, engine, scratch, from, goal)
}

/// A fresh A* (with `h`) from `from` to `goal` on `space`: optimal cost (`None` without a
/// path) and expansions. The reference of every replay's optimality check.
pub(super) fn fresh_on<S, H>(
    space: &S,
    h: &H,
    engine: &mut Engine<S::Node, f64>,
    scratch: &mut Vec<S::Node>,
    from: S::Node,
    goal: S::Node,
) -> Result<(Option<f64>, u64), SearchError>
where
    S: DenseSpace<Cost = f64>,
    S::Node: PartialEq,
    H: Heuristic<S::Node, f64>,
{
    let o = engine.search_into(
        space,
        from,
        &Target(goal),
        h,
        &SearchParams::astar(),
        scratch,
        &mut (),
    )?;
    Ok((
        o.status.is_found().then_some(o.cost).flatten(),
        o.stats.expanded,
    ))
}

impl Run<'_> {
    /// Whether the planner's reported outcome is a valid path from `robot` to the goal on
    /// the current map: a found path, or (out of time) a kept old path that still reaches
    /// the goal. A kept prefix short of the goal is not.
    fn path_ok(&self, p: &GridPlanner, out: &ReplanOutcome<Cell, f64>, robot: Cell) -> bool {
        let Some(cost) = out.cost else {
            return p.path().is_empty();
        };
        let path = p.path();
        out.solution().is_some()
            && path.first() == Some(&robot)
            && path.last() == Some(&self.goal)
            && p.path_cost().is_some_and(|c| costs_agree(c, cost, 1e-9))
    }

    fn simulate(
        &self,
        mut world: World,
        mut agent: GridPlanner,
        t: &mut AlgoTotals,
    ) -> Result<QueryRow, ReplayError> {
        let err = |e| ReplayError::replan(self.algo, e);
        let (mut engine, mut scratch) = (Engine::new(), Vec::new());
        let cfg = self.config;
        let params = BlobParams {
            per_tick: cfg.blobs_per_tick,
            max_radius: cfg.blob_radius,
            sensor: cfg.sensor,
            vanish: cfg.vanish,
        };
        let first = agent
            .plan(world.grid.xy(self.start), world.grid.xy(self.goal))
            .map_err(err)?;
        let (opt0, fresh0) = fresh(&agent, &mut engine, &mut scratch, self.start, self.goal)
            .map_err(|e| err(e.into()))?;
        t.plan_expansions += first.stats.expanded;
        t.record_bound(&first);
        if !self.path_ok(&agent, &first, self.start) || first.cost.is_some() != opt0.is_some() {
            t.invalid_paths += 1;
        }
        let (max_ticks, progress) = super::report::mission_pace(cfg, agent.path().len(), opt0);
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
        for tick in 0..max_ticks {
            if robot == self.goal {
                break;
            }
            row.ticks = tick + 1;
            // Walk along the current path.
            let path = agent.path();
            if path.len() > 1 {
                let k = (cfg.step as usize).min(path.len() - 1);
                row.travelled += world.grid.path_length(&path[..=k]);
                robot = path[k];
            }
            if robot == self.goal {
                break;
            }
            // The map changes ahead of the robot.
            let mut rng = SplitMix64::for_tick(cfg.seed, self.qi, tick);
            let remaining: Vec<Cell> = match agent.path().iter().position(|&c| c == robot) {
                Some(r) => agent.path()[r..].to_vec(),
                None => Vec::new(),
            };
            let changed = world.tick(&mut rng, tick, robot, self.goal, &remaining, &params);
            agent.apply(&world.changes_of(&changed)).map_err(err)?;
            // The optimum at the new state (for the check below, and to keep the goal
            // reachable: blobs that would cut it off are taken back).
            let (mut opt, mut fresh_x) = fresh(&agent, &mut engine, &mut scratch, robot, self.goal)
                .map_err(|e| err(e.into()))?;
            // Progress bound: the optimum from the robot may not exceed the initial optimum
            // less `progress` per tick, or the tick's new blobs are taken back. Blobs
            // placed ahead of whichever route the robot takes can otherwise keep it
            // oscillating between detours forever (random512-30-0: no mission finished).
            let over_bound = match (opt, opt0) {
                (None, _) => true,
                (Some(o), Some(o0)) => {
                    let bound = (o0 - f64::from(tick + 1) * progress).max(0.0);
                    o > bound + 1e-9
                }
                (Some(_), None) => false,
            };
            if over_bound && cfg.keep_goal_reachable {
                let back = world.undo_appeared(tick);
                agent.apply(&world.changes_of(&back)).map_err(err)?;
                (opt, fresh_x) = fresh(&agent, &mut engine, &mut scratch, robot, self.goal)
                    .map_err(|e| err(e.into()))?;
            }
            // Replan, timed.
            let t0 = Instant::now();
            let out = agent.update_at(robot).map_err(err)?;
            let seconds = t0.elapsed().as_secs_f64();
            let valid = self.path_ok(&agent, &out, robot);
            t.record_update(&mut row, &out, seconds, fresh_x, opt, valid);
        }
        t.finish_query(&mut row, robot == self.goal);
        Ok(row)
    }
}
