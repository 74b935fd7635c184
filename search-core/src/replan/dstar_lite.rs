//! [`DStarLite`]: optimal incremental replanning (Koenig & Likhachev 2002, optimized version).

use super::backward::{Backward, Rules, min_c};
use super::{HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner};
use crate::{Budget, Cost, DenseSpace, Heuristic, Predecessors, SearchStats};
use std::time::Instant;

/// D* Lite: a backward search from the goal whose `g`/`rhs` values are repaired after every
/// change instead of recomputed, with the `km` key modifier so the queue survives the robot's
/// moves. Every path it returns is optimal on the current space.
///
/// State lives in flat arrays over the space's dense indices (`g`, `rhs`, an indexed heap):
/// no hashing. Needs [`Predecessors`] and a symmetric heuristic (the factory is asked for the
/// estimate toward the robot's node). Expansions count vertex expansions (a node's `g` set
/// to `rhs` or to infinity), comparable with A*'s node expansions.
///
/// [`update`](Replanner::update) relies on `changed`: for each changed node `v`, the `rhs` of
/// `v`, of its predecessors and of its successors on the current space is recomputed. That
/// covers every edge incident to `v` and, on grids, the diagonal moves passing `v`'s corner.
///
/// Budget: [`DStarLite::budget`] is resolved when each `plan`/`update` call starts; the
/// clock is read every [`CHECK_INTERVAL`](crate::budget::CHECK_INTERVAL) vertex expansions
/// and the expansion limit counts the call's expansions. An interrupted repair keeps its
/// queue and resumes on the next update (with or without new changes). While it is
/// interrupted the `g` values are half-repaired, so no path is extracted from them: the old
/// path's longest still-valid prefix from the robot is kept instead (status
/// `BudgetExhausted`, action [`ReplanAction::KeptPrefix`]); an interrupted first `plan`
/// holds an empty path.
#[derive(Debug)]
pub struct DStarLite<N, C: Cost, F> {
    /// Builds the heuristic toward a node.
    pub heuristics: F,
    /// Budget of each `plan`/`update` call.
    pub budget: Budget,
    core: Backward<N, C>,
}

/// D* Lite's rules in the shared backward core: the key `[min(g, rhs) + h + km; min(g, rhs)]`,
/// every inconsistent node queued.
#[derive(Debug)]
struct Lite;

impl<C: Cost> Rules<C> for Lite {
    const REMOVE_RAISED: bool = false;

    #[inline]
    fn key(&self, g: C, rhs: C, h: C, km: C) -> (C, C) {
        let inf = C::max_value();
        let m = min_c(g, rhs);
        if m >= inf {
            return (inf, inf);
        }
        (m.add_saturating(h).add_saturating(km), m)
    }

    #[inline]
    fn start_unsettled(&self, g: C, rhs: C) -> bool {
        rhs > g
    }

    #[inline]
    fn admit(&mut self, _index: usize, _under: bool) -> bool {
        true
    }

    #[inline]
    fn settled(&mut self, _index: usize) {}
}

impl<N, C: Cost, F> DStarLite<N, C, F> {
    /// D* Lite with the given heuristic factory.
    pub fn new(heuristics: F) -> Self {
        DStarLite {
            heuristics,
            budget: Budget::unlimited(),
            core: Backward::default(),
        }
    }

    /// Replaces the budget of each `plan`/`update` call.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// The current `g` of the node with dense index `index` (cost to the goal; the maximum
    /// cost value stands for infinity).
    pub fn g_of(&self, index: usize) -> Option<C> {
        self.core.g.get(index).copied()
    }
}

impl<S, F> Replanner<S> for DStarLite<S::Node, S::Cost, F>
where
    S: DenseSpace + Predecessors,
    F: HeuristicFactory<S>,
{
    fn plan(
        &mut self,
        space: &S,
        start: S::Node,
        goal: S::Node,
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let t0 = Instant::now();
        let budget = self.budget.resolve_at(t0);
        let core = &mut self.core;
        core.reset(space, start, goal)?;
        let h = self.heuristics.toward(space, start);
        let mut stats = SearchStats::default();
        if space.is_valid_node(goal) {
            core.update_state(space.index(goal), goal, &h, &mut Lite, &mut stats);
        }
        let mut out = match core.repair(space, &h, &mut Lite, &budget, &mut stats)? {
            Some(limit) => {
                core.pending = true;
                core.keep_prefix(space, 0, limit, stats)
            }
            None => core.finish(space, ReplanAction::Full, stats, 1.0),
        };
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let t0 = Instant::now();
        let budget = self.budget.resolve_at(t0);
        let core = &mut self.core;
        let (_, keep) = core.begin_update(space, robot, changed)?;
        let h = self.heuristics.toward(space, robot);
        let mut stats = SearchStats::default();
        // With changes, or with an interrupted repair to resume, the queue's keys are
        // re-based at the robot (km) and the repair runs.
        let mut interrupted = None;
        if core.has_affected() || core.pending {
            let last = core.last.unwrap_or(robot);
            core.km = core.km.add_saturating(h.estimate(last));
            core.last = Some(robot);
            core.repair_affected(space, &h, &mut Lite, &mut stats)?;
            interrupted = core.repair(space, &h, &mut Lite, &budget, &mut stats)?;
            core.pending = interrupted.is_some();
        }
        let mut out = match interrupted {
            Some(limit) => core.keep_prefix(space, keep, limit, stats),
            None => core.finish(space, ReplanAction::Repaired, stats, 1.0),
        };
        out.stats.elapsed = t0.elapsed();
        Ok(out)
    }

    fn path(&self) -> &[S::Node] {
        &self.core.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.core.goal
    }
}

impl<N: Copy, C: Cost, F> DStarLite<N, C, F> {
    /// The current path (as [`Replanner::path`], without naming the space type).
    pub fn path(&self) -> &[N] {
        &self.core.path
    }

    /// The goal of the current plan (as [`Replanner::goal`], without naming the space type).
    pub fn goal(&self) -> Option<N> {
        self.core.goal
    }
}
