//! What a search returns: status, path, bound and statistics.

use crate::BudgetLimit;
use std::time::Duration;

/// How a search ended.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum SearchStatus {
    /// A goal was reached; the path leads to it.
    Found,
    /// The reachable part of the space holds no goal.
    NoPath,
    /// The budget ran out first; the path (if any) leads to the most promising node so far
    /// (lowest heuristic among expanded nodes), not to a goal.
    BudgetExhausted(BudgetLimit),
}

impl SearchStatus {
    /// Whether a goal was reached.
    pub fn is_found(self) -> bool {
        matches!(self, SearchStatus::Found)
    }
}

/// Counters of one search (or one anytime run).
#[derive(Copy, Clone, PartialEq, Eq, Debug, Default)]
pub struct SearchStats {
    /// Nodes taken off the open list and expanded.
    pub expanded: u64,
    /// Nodes put on the open list (first time or with a better cost).
    pub generated: u64,
    /// Closed nodes reopened (or, for anytime drivers, moved to the inconsistent list).
    pub reopened: u64,
    /// Wall-clock time of the search.
    pub elapsed: Duration,
}

impl SearchStats {
    /// Adds another run's counters to these.
    pub fn accumulate(&mut self, other: &SearchStats) {
        self.expanded += other.expanded;
        self.generated += other.generated;
        self.reopened += other.reopened;
        self.elapsed += other.elapsed;
    }
}

/// The outcome of a search whose path was written to a caller-owned buffer.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct SearchOutcome<N, C> {
    /// How it ended.
    pub status: SearchStatus,
    /// Cost of the path written (to the goal when found, to `reached` otherwise: use
    /// [`SearchOutcome::solution`] for "the cost of a path to the goal").
    pub cost: Option<C>,
    /// The last node of the written path (the goal reached, or the best node so far).
    pub reached: Option<N>,
    /// The suboptimality bound that holds for the path when found: `cost ≤ bound × optimal`.
    /// `1.0` for A* with an admissible heuristic, ε for weighted A*, `f64::INFINITY` when
    /// nothing is proven.
    pub bound: f64,
    /// Counters.
    pub stats: SearchStats,
}

impl<N, C: Copy> SearchOutcome<N, C> {
    /// The cost of the path to the goal: `None` unless a goal was reached (a search that
    /// ran out of budget may still have written a partial path, with its cost in
    /// [`SearchOutcome::cost`]).
    pub fn solution(&self) -> Option<C> {
        if self.status.is_found() {
            self.cost
        } else {
            None
        }
    }
}

/// A path with its cost.
#[derive(Clone, PartialEq, Debug)]
pub struct Path<N, C> {
    /// Nodes from the start to the end, both included.
    pub nodes: Vec<N>,
    /// Sum of the edge costs along `nodes`.
    pub cost: C,
}

/// The outcome of a search with an owned path.
#[derive(Clone, PartialEq, Debug)]
pub struct SearchResult<N, C> {
    /// How it ended.
    pub status: SearchStatus,
    /// The path to the goal (when found) or to the best node so far (budget exhausted).
    pub path: Option<Path<N, C>>,
    /// The suboptimality bound that holds for a found path (see [`SearchOutcome::bound`]).
    pub bound: f64,
    /// Counters.
    pub stats: SearchStats,
}

impl<N, C> SearchResult<N, C> {
    /// The path to the goal, when one was found.
    pub fn solution(&self) -> Option<&Path<N, C>> {
        if self.status.is_found() {
            self.path.as_ref()
        } else {
            None
        }
    }
}
