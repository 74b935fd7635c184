//! [`FromScratch`]: a fresh search from the robot on every update, the honest reference.

use super::{HeuristicFactory, ReplanAction, ReplanError, ReplanOutcome, Replanner};
use crate::{BestFirst, Budget, Cost, DenseSpace, PathSearch, SearchStatus, Target, path_cost};

/// Replans from scratch: every [`update`](Replanner::update) runs the inner search from the
/// robot to the goal, ignoring the old path and the list of changes (the paper's A* baseline).
#[derive(Debug)]
pub struct FromScratch<N, P, F> {
    /// The inner search.
    pub search: P,
    /// Builds the heuristic toward the goal.
    pub heuristics: F,
    /// Budget of each search.
    pub budget: Budget,
    goal: Option<N>,
    path: Vec<N>,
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
        }
    }

    /// Replaces the search budget.
    pub fn with_budget(mut self, budget: Budget) -> Self {
        self.budget = budget;
        self
    }
}

impl<N: Copy + Eq + core::hash::Hash + core::fmt::Debug, P, F> FromScratch<N, P, F> {
    fn search_from<S>(
        &mut self,
        space: &S,
        from: N,
        goal: N,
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
        let o = self.search.search_path(
            space,
            from,
            &Target(goal),
            &h,
            &self.budget,
            &mut self.path,
        )?;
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
        if space.index(goal) >= space.node_bound() {
            return Err(ReplanError::InvalidGoal(format!("{goal:?}")));
        }
        if !space.is_valid_node(start) {
            return Err(ReplanError::InvalidRobot(format!("{start:?}")));
        }
        self.goal = Some(goal);
        self.search_from(space, start, goal)
    }

    fn update(
        &mut self,
        space: &S,
        robot: S::Node,
        _changed: &[S::Node],
    ) -> Result<ReplanOutcome<S::Node, S::Cost>, ReplanError> {
        let goal = self.goal.ok_or(ReplanError::NotPlanned)?;
        if !space.is_valid_node(robot) {
            return Err(ReplanError::InvalidRobot(format!("{robot:?}")));
        }
        self.search_from(space, robot, goal)
    }

    fn path(&self) -> &[S::Node] {
        &self.path
    }

    fn goal(&self) -> Option<S::Node> {
        self.goal
    }
}
