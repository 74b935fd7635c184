//! The tick loop of one query replayed by one algorithm.

use super::agent::{Agent, OctileTo, OnGrid, OnLayer};
use super::layer::{CostLayer, NoLayer};
use super::report::{AlgoTotals, QueryRow};
use super::rng::SplitMix64;
use super::world::{BlobParams, World};
use super::{AlgoName, ReplayConfig, ReplayError};
use adfa_grid_maps::{Cell, GridMap};
use adfa_search_core::{
    AnytimeConfig, AraStar, BestFirst, DStarLite, FromScratch, ReplanAction, ReplanOutcome,
    SearchStatus, Splicing, TimeLimited, costs_agree,
};
use std::time::Instant;

/// Replays query `qi` with `algo`, adding to `totals`.
#[allow(clippy::too_many_arguments)]
pub(crate) fn replay_query<L, M>(
    map: &GridMap,
    qi: usize,
    start: Cell,
    goal: Cell,
    algo: AlgoName,
    config: &ReplayConfig,
    make_layer: &M,
    totals: &mut AlgoTotals,
) -> Result<QueryRow, ReplayError>
where
    L: CostLayer + 'static,
    M: Fn(&GridMap) -> L,
{
    let conn = config.connectivity;
    let splicing =
        || Splicing::new(BestFirst::astar(), config.relay, OctileTo).with_target(config.splice);
    let plain = || World::new(map, NoLayer);
    // ARA* under the per-search time limit, always producing a first solution.
    let limit = config
        .time_limit
        .unwrap_or(std::time::Duration::from_secs(86_400));
    let ara = || {
        let cfg = AnytimeConfig::new(config.schedule.clone()).with_at_least_one_solution(true);
        TimeLimited::new(AraStar::new(cfg), limit)
    };
    let run = Run {
        qi,
        start,
        goal,
        algo,
        config,
    };
    match algo {
        AlgoName::Astar => run.simulate(
            plain(),
            &mut OnGrid::new(FromScratch::astar(OctileTo), conn),
            totals,
        ),
        AlgoName::Da => run.simulate(plain(), &mut OnGrid::new(splicing(), conn), totals),
        AlgoName::DstarLite => run.simulate(
            plain(),
            &mut OnGrid::new(DStarLite::new(OctileTo), conn),
            totals,
        ),
        AlgoName::Dfa => run.simulate(
            World::new(map, make_layer(map)),
            &mut OnLayer {
                inner: OnGrid::new(splicing(), conn),
            },
            totals,
        ),
        AlgoName::Ara => run.simulate(
            plain(),
            &mut OnGrid::new(FromScratch::new(ara(), OctileTo), conn),
            totals,
        ),
        AlgoName::Adfa => run.simulate(
            World::new(map, make_layer(map)),
            &mut OnLayer {
                inner: OnGrid::new(
                    Splicing::new(ara(), config.relay, OctileTo).with_target(config.splice),
                    conn,
                ),
            },
            totals,
        ),
    }
}

struct Run<'c> {
    qi: usize,
    start: Cell,
    goal: Cell,
    algo: AlgoName,
    config: &'c ReplayConfig,
}

/// Length of a walk in cells: 1 per straight move, √2 per diagonal.
fn walked_length(grid: &GridMap, cells: &[Cell]) -> f64 {
    cells
        .windows(2)
        .map(|w| {
            let (a, b) = (grid.xy(w[0]), grid.xy(w[1]));
            if a.0 != b.0 && a.1 != b.1 {
                core::f64::consts::SQRT_2
            } else {
                1.0
            }
        })
        .sum()
}

impl Run<'_> {
    /// Whether the agent's reported outcome is a valid path from `robot` to the goal on the
    /// current world.
    fn path_ok<L, A: Agent<L>>(
        &self,
        w: &World<L>,
        agent: &A,
        out: &ReplanOutcome<Cell, f64>,
        robot: Cell,
    ) -> bool {
        let Some(cost) = out.cost else {
            return agent.path().is_empty();
        };
        let p = agent.path();
        out.status == SearchStatus::Found
            && p.first() == Some(&robot)
            && p.last() == Some(&self.goal)
            && agent
                .path_cost(w)
                .is_some_and(|c| costs_agree(c, cost, 1e-9))
    }

    fn simulate<L: CostLayer, A: Agent<L>>(
        &self,
        mut world: World<L>,
        agent: &mut A,
        t: &mut AlgoTotals,
    ) -> Result<QueryRow, ReplayError> {
        let err = |e| ReplayError::replan(self.algo, e);
        let cfg = self.config;
        let params = BlobParams {
            per_tick: cfg.blobs_per_tick,
            max_radius: cfg.blob_radius,
            sensor: cfg.sensor,
            vanish: cfg.vanish,
        };
        let first = agent.plan(&world, self.start, self.goal).map_err(err)?;
        let (opt0, fresh0) = agent
            .fresh(&world, self.start, self.goal)
            .map_err(|e| err(e.into()))?;
        t.plan_expansions += first.stats.expanded;
        t.record_bound(&first);
        if !self.path_ok(&world, agent, &first, self.start)
            || first.cost.is_some() != opt0.is_some()
        {
            t.invalid_paths += 1;
        }
        let max_ticks = cfg.max_ticks.unwrap_or_else(|| {
            let n = agent.path().len() as u64;
            (4 * n / u64::from(cfg.step) + 50).min(u64::from(u32::MAX)) as u32
        });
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
        // The pace of the initial plan (cost per tick walking it) times `min_progress`.
        let nodes0 = agent.path().len().saturating_sub(1).max(1) as f64;
        let progress = opt0.map_or(0.0, |o0| {
            o0 / nodes0 * f64::from(cfg.step) * cfg.min_progress.clamp(0.0, 1.0)
        });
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
                row.travelled += walked_length(&world.grid, &path[..=k]);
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
            let mut changed = world.tick(&mut rng, tick, robot, self.goal, &remaining, &params);
            // The optimum at the new state (for the check below, and to keep the goal
            // reachable: blobs that would cut it off are taken back).
            let (mut opt, mut fresh) = agent
                .fresh(&world, robot, self.goal)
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
                changed.extend(world.undo_appeared(tick));
                changed = world.dedup(changed);
                (opt, fresh) = agent
                    .fresh(&world, robot, self.goal)
                    .map_err(|e| err(e.into()))?;
            }
            // Replan, timed.
            let t0 = Instant::now();
            let out = agent.update(&world, robot, &changed).map_err(err)?;
            t.seconds += t0.elapsed().as_secs_f64();
            t.replans += 1;
            t.expansions += out.stats.expanded;
            t.record_bound(&out);
            row.expansions += out.stats.expanded;
            match out.action {
                _ if out.solution().is_none() => t.no_path += 1,
                // Out of budget with the whole old path still valid: it was kept.
                ReplanAction::Kept | ReplanAction::KeptPrefix { .. } => t.kept += 1,
                ReplanAction::Spliced { target } => {
                    t.spliced += 1;
                    if target == adfa_search_core::SpliceTarget::Rejoin {
                        t.rejoined += 1;
                    }
                }
                ReplanAction::Full => t.full += 1,
                ReplanAction::Repaired => t.repaired += 1,
            }
            // Check it.
            t.fresh_expansions += fresh;
            row.fresh_expansions += fresh;
            let mut valid = self.path_ok(&world, agent, &out, robot);
            match (out.solution(), opt) {
                (Some(c), Some(o)) => {
                    let r = if costs_agree(c, o, 1e-9) {
                        1.0
                    } else if o > 0.0 {
                        c / o
                    } else {
                        f64::INFINITY
                    };
                    t.ratio_sum += r;
                    t.ratio_count += 1;
                    t.ratio_max = t.ratio_max.max(r);
                }
                (None, None) => {}
                _ => valid = false,
            }
            if !valid {
                t.invalid_paths += 1;
            }
        }
        row.reached = robot == self.goal;
        t.queries += 1;
        t.travelled += row.travelled;
        if row.reached {
            t.reached_goal += 1;
        }
        Ok(row)
    }
}
