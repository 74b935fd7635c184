//! [`FromScratch`]: a fresh search from the robot on every update, the honest reference.

use super::{
    HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner, check_plan, check_update,
};
use crate::{
    BestFirst, Budget, Cost, DenseSpace, PathSearch, SearchQuery, SearchSpace, SearchStatus,
    Target, path_cost,
};

/// Replans from scratch: every [`update`](Replanner::update) runs the inner search from the
/// robot to the goal, ignoring the list of changes (the paper's A* baseline).
///
/// Budget: [`FromScratch::budget`] is resolved when each `plan`/`update` call starts. When the
/// search runs out of it, the old path is not thrown away: its longest still-valid prefix
/// from the robot is kept (the whole old path when it is still valid), with status
/// `BudgetExhausted` and action [`ReplanAction::KeptPrefix`]; the next update searches from
/// the robot again. A first `plan` that runs out of budget holds an empty path.
#[derive(Debug)]
pub struct FromScratch<N, P, F> {
    /// The inner search.
    pub search: P,
    /// Builds the heuristic toward the goal.
    pub heuristics: F,
    /// Budget of each `plan`/`update` call (resolved when the call starts).
    pub budget: Budget,
    goal: Option<N>,
    path: Vec<N>,
    piece: Vec<N>,
}

impl<N: Copy + core::fmt::Debug, C: Cost, F> FromScratch<N, BestFirst<N, C>, F> {
    /// A* from scratch.
    pub fn astar(heuristics: F) -> Self {
        FromScratch::new(BestFirst::astar(), heuristics)
    }
}

impl<N, P, F> FromScratch<N, P, F> {
    /// From-scratch replanning with the given inner search and heuristic factory.
    pub fn new(search: P, heuristics: F) -> Self {
        FromScratch {
            search,
            heuristics,
            budget: Budget::unlimited(),
            goal: None,
            path: Vec::new(),
            piece: Vec::new(),
        }
    }

    /// Replaces the budget of each `plan`/`update` call.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }

    /// The current path (as [`Replanner::path`], without naming the space type).
    pub fn path(&self) -> &[N] {
        &self.path
    }
}

impl<N: Copy, P, F> FromScratch<N, P, F> {
    /// The goal of the current plan (as [`Replanner::goal`], without naming the space type).
    pub fn goal(&self) -> Option<N> {
        self.goal
    }
}

impl<N: Copy + Eq + core::hash::Hash + core::fmt::Debug, P, F> FromScratch<N, P, F> {
    /// Drops the old path's travelled part up to `robot` and returns the length of its
    /// still-valid prefix (0 when the robot is not on it).
    fn valid_prefix<S: SearchSpace<Node = N>>(&mut self, space: &S, robot: N) -> usize {
        let Some(r) = self.path.iter().position(|&n| n == robot) else {
            return 0;
        };
        self.path.drain(..r);
        (1..self.path.len())
            .find(|&i| {
                !space.is_valid_node(self.path[i])
                    || space.edge_cost(self.path[i - 1], self.path[i]).is_none()
            })
            .unwrap_or(self.path.len())
    }

    /// Searches from `from`; out of budget, keeps the first `keep` nodes of the old path.
    fn search_from<S>(
        &mut self,
        space: &S,
        from: N,
        goal: N,
        keep: usize,
    ) -> Result<ReplanOutcome<N, S::Cost>, ReplanError>
    where
        S: DenseSpace<Node = N>,
        P: PathSearch<S>,
        F: HeuristicFactory<S>,
    {
        if !space.is_valid_node(goal) {
            self.path.clear();
            return Ok(ReplanOutcome::empty(
                SearchStatus::NoPath,
                ReplanAction::Full,
            ));
        }
        let h = self.heuristics.toward(space, goal);
        let budget = self.budget.resolve();
        let target = Target(goal);
        let query = SearchQuery::new(from, &target, &h).within(&budget);

        let o = self.search.search_path(space, query, &mut self.piece)?;
        if let SearchStatus::BudgetExhausted(_) = o.status {
            self.path.truncate(keep);
            let complete = keep > 0 && self.path.last() == Some(&goal);
            let mut out = ReplanOutcome::empty(
                o.status,
                ReplanAction::KeptPrefix {
                    nodes: keep,
                    complete,
                },
            );
            out.cost = path_cost(space, &self.path);
            out.stats = o.stats;
            out.searches = 1;
            return Ok(out);
        }
        core::mem::swap(&mut self.path, &mut self.piece);
        let mut out = ReplanOutcome::empty(o.status, ReplanAction::Full);
        out.stats = o.stats;
        out.searches = 1;
        if o.status.is_found() {
            out.cost = path_cost(space, &self.path);
            out.bound = o.bound;
            if out.cost.is_none() {
                out.status = SearchStatus::NoPath;
            }
        }
        if out.cost.is_none() {
            self.path.clear();
        }
        Ok(out)
    }
}

impl<S, P, F> Replanner<S> for FromScratch<S::Node, P, F>
where
    S: DenseSpace,
    P: PathSearch<S>,
    F: HeuristicFactory<S>,
{
    fn plan(
        &mut self,
        space: &S,
        start: S::Node,
        goal: S::Node,
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        check_plan(space, start, goal)?;
        self.goal = Some(goal);
        self.path.clear();
        self.search_from(space, start, goal, 0)
    }

    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        _changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let goal = check_update(self.goal, space, robot)?;
        let keep = self.valid_prefix(space, robot);

        self.search_from(space, robot, goal, keep)
    }

    fn path(&self) -> &[S::Node] {
        &self.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.goal
    }
}
