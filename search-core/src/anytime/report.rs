//! What anytime searches report: one [`Improvement`] per better solution, and the outcome.

use crate::{BudgetLimit, Path, SearchOutcome, SearchStats, SearchStatus};

/// One improved solution of an anytime search (better cost, or the same path with a
/// tighter proven bound).
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct Improvement<C> {
    /// ε of the iteration that produced it: `cost ≤ eps × optimal`.
    pub eps: f64,
    /// Cost of the solution path.
    pub cost: C,
    /// The proven suboptimality bound, `1 ≤ bound ≤ eps`: `cost ≤ bound × optimal`.
    pub bound: f64,
    /// Seconds since the query started.
    pub seconds: f64,
    /// Expansions since the query started (all iterations).
    pub expansions: u64,
}

/// Why an anytime search stopped.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub enum AnytimeEnd {
    /// Every step of the schedule ran, or the solution was proven optimal (bound 1).
    Finished,
    /// The budget ended it (the best solution so far, if any, is returned).
    Budget(BudgetLimit),
    /// No goal is reachable.
    NoPath,
}

/// The outcome of an anytime search whose best path was written to a caller-owned buffer.
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct AnytimeOutcome<N, C> {
    /// `Found` when a solution exists (even if the budget stopped later iterations);
    /// otherwise `NoPath` or `BudgetExhausted` (the path then leads to the most promising
    /// node, as for [`SearchOutcome`]).
    pub status: SearchStatus,
    /// Why the search stopped.
    pub end: AnytimeEnd,
    /// Cost of the path written: the best solution, or with `BudgetExhausted` the partial
    /// path to the most promising node (use [`AnytimeOutcome::solution`] for "the cost of a
    /// path to the goal").
    pub cost: Option<C>,
    /// Last node of the path written.
    pub reached: Option<N>,
    /// The proven bound of the best solution, `min(ε, cost / lower bound)`; `f64::INFINITY`
    /// without a solution.
    pub bound: f64,
    /// ε of the last completed iteration (`f64::INFINITY` when none completed).
    pub eps: f64,
    /// Counters over all iterations.
    pub stats: SearchStats,
}

impl<N, C: Copy> AnytimeOutcome<N, C> {
    /// The cost of the best path to the goal: `None` unless a goal was reached.
    pub fn solution(&self) -> Option<C> {
        if self.status.is_found() {
            self.cost
        } else {
            None
        }
    }
}

impl<N, C> From<AnytimeOutcome<N, C>> for SearchOutcome<N, C> {
    fn from(o: AnytimeOutcome<N, C>) -> Self {
        SearchOutcome {
            status: o.status,
            cost: o.cost,
            reached: o.reached,
            bound: o.bound,
            stats: o.stats,
        }
    }
}

/// An anytime search's outcome with an owned path and the list of improvements.
#[derive(Clone, PartialEq, Debug)]
pub struct AnytimeResult<N, C> {
    /// As [`AnytimeOutcome::status`].
    pub status: SearchStatus,
    /// Why the search stopped.
    pub end: AnytimeEnd,
    /// The best path (to the goal when found, to the most promising node otherwise).
    pub path: Option<Path<N, C>>,
    /// The proven bound of the best solution.
    pub bound: f64,
    /// ε of the last completed iteration.
    pub eps: f64,
    /// Every improvement, in order.
    pub improvements: Vec<Improvement<C>>,
    /// Counters over all iterations.
    pub stats: SearchStats,
}

impl<N, C> AnytimeResult<N, C> {
    /// The best solution, when one was found.
    pub fn solution(&self) -> Option<&Path<N, C>> {
        if self.status.is_found() {
            self.path.as_ref()
        } else {
            None
        }
    }
}
