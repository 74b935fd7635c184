//! Anytime search: a falling ε under a budget, each improved solution reported with its
//! proven bound.
//!
//! - [`EpsSchedule`]: the ε steps — [`PaperSchedule`] (2.5 → 1.5 → 1, the default),
//!   [`EpsDecrement`] (fixed decrement) and [`EpsList`] (user list, parses `"2.5,1.5,1"`).
//! - [`AnytimeConfig`]: the schedule and the at-least-one-solution policy; the
//!   [`Budget`](crate::Budget) (time limit or deadline, expansions, cancel flag) is passed per
//!   query in the [`SearchQuery`]. A relative time
//!   limit is resolved once when the run starts and shared by all its ε iterations, so one
//!   budget can be reused for every query.
//! - [`AraStar`]: ARA*, reusing the previous iteration (inconsistent nodes carried over).
//! - [`RestartingWeighted`]: weighted A* restarted at each ε, the reference.
//! - [`AnytimeDriver`]: the state both keep (engine, configuration, run buffers); the two are
//!   its [`Repairing`] and [`Restarting`] modes.
//! - [`QualityProfile`]: best-so-far cost and proven bound at given instants of one query
//!   ([`profile_anytime`]; AD*'s with [`AdStar::run_anytime`](crate::AdStar::run_anytime)).
//! - [`AnytimeSearch`]: the interface both implement, with a callback per [`Improvement`];
//!   both also implement [`PathSearch`](crate::PathSearch), so a replanner runs them like A*
//!   (ADFA* = splicing replanner ∘ [`AraStar`]).
//!
//! A zero time limit or a past deadline is valid: the search stops at its first budget check and reports
//! [`AnytimeEnd::Budget`] without a solution — unless
//! [`AnytimeConfig::at_least_one_solution`] asks for the first one regardless of the clock.
//! The clock and the cancel flag are read every
//! [`CHECK_INTERVAL`](crate::budget::CHECK_INTERVAL) expansions and between iterations; after
//! them the driver returns without further passes over the open list. An outcome's
//! [`solution`](AnytimeOutcome::solution) is `None` unless the goal was reached (after a
//! budget stop, `cost` may be that of a partial path).
//!
//! Where reuse pays: ARA* re-expands a node in a later iteration only when its `g` improved,
//! but on grids the `g` values of a weighted search are mostly suboptimal, and an improvement
//! propagates to everything reached through the node. With few, large ε steps (the paper's
//! 2.5 → 1.5 → 1) ARA* then does about the work of the restarts; with many small steps it is
//! several times cheaper (the `anytime_measure` tests print the figures).
//!
//! ```
//! use adfa_search_core::{AnytimeConfig, AnytimeSearch, AraStar, Budget, EpsList, HashIndexed, SearchQuery, SearchSpace, Target};
//! use std::time::Duration;
//! struct Line;
//! impl SearchSpace for Line {
//!     type Node = i64;
//!     type Cost = u32;
//!     fn successors(&self, n: i64, out: &mut Vec<(i64, u32)>) { out.push((n + 1, 1)); }
//! }
//! let mut ara = AraStar::new(AnytimeConfig::new("3,1".parse::<EpsList>().unwrap()));
//! let space = HashIndexed::new(Line);
//! let h = |n: i64| (9 - n).max(0) as u32;
//! let mut path = Vec::new();
//! let mut seen = Vec::new();
//! let budget = Budget::unlimited().with_time_limit(Duration::from_secs(5));
//! let o = ara
//!     .search_anytime(&space, SearchQuery::new(0, &Target(9), &h).within(&budget), &mut path, |imp, p| {
//!         seen.push((imp.cost, p.len()))
//!     })
//!     .unwrap();
//! assert_eq!(seen[0], (9, 10));
//! assert_eq!((o.cost, o.bound), (Some(9), 1.0));
//!
//! // A past deadline: no solution, no hang, no panic.
//! let late = Budget::unlimited().with_time_limit(Duration::ZERO);
//! let q = SearchQuery::new(0, &Target(9), &h).within(&late);
//! let o = ara.search_anytime(&space, q, &mut path, |_, _| {}).unwrap();
//! assert!(!o.status.is_found());
//! ```

mod ara;
mod config;
mod driver;
mod profile;
mod report;
mod restart;
mod reuse;
mod schedule;

pub use ara::AraStar;
pub use config::AnytimeConfig;
pub use driver::{AnytimeDriver, Repairing, Restarting};
pub use profile::{
    DEFAULT_PROFILE_MS, ProfilePoint, QualityProfile, default_instants, profile_anytime,
};
pub use report::{AnytimeEnd, AnytimeOutcome, AnytimeResult, Improvement};
pub use restart::RestartingWeighted;
pub use schedule::{EpsDecrement, EpsList, EpsSchedule, MAX_SCHEDULE_STEPS, PaperSchedule};

use crate::{Cost, DenseSpace, Goal, Heuristic, Path, SearchError, SearchQuery};

/// An anytime search: runs a schedule of ε under a budget, reporting every improvement.
pub trait AnytimeSearch<S: DenseSpace> {
    /// Runs the schedule from `start` to a node satisfying `goal` within `budget`. The best
    /// path so far is kept in `path` (cleared first); `on_improvement` sees each improvement
    /// with the path it describes.
    ///
    /// # Errors
    /// [`SearchError::InvalidSchedule`] for a bad schedule, and the engine's errors (invalid
    /// start, invalid edge cost, index out of bounds, too many nodes).
    fn search_anytime<G, H, F>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
        on_improvement: F,
    ) -> Result<AnytimeOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
        F: FnMut(&Improvement<S::Cost>, &[S::Node]);

    /// The improvements of the last search, in order.
    fn improvements(&self) -> &[Improvement<S::Cost>];

    /// Runs [`AnytimeSearch::search_anytime`] and returns an owned result.
    ///
    /// # Errors
    /// As [`AnytimeSearch::search_anytime`].
    fn run<G, H>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
    ) -> Result<AnytimeResult<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        let mut nodes = Vec::new();
        let o = self.search_anytime(space, query, &mut nodes, |_, _| {})?;
        Ok(AnytimeResult {
            status: o.status,
            end: o.end,
            path: o.cost.map(|cost| Path { nodes, cost }),
            bound: o.bound,
            eps: o.eps,
            improvements: self.improvements().to_vec(),
            stats: o.stats,
        })
    }
}

/// `cost / lb`, the bound a lower bound `lb` on the optimal cost proves (1 when nothing is
/// open: the solution is optimal).
pub(crate) fn lower_bound_ratio<C: Cost>(cost: C, lb: Option<C>) -> f64 {
    let Some(lb) = lb else { return 1.0 };
    let (c, l) = (cost.to_f64(), lb.to_f64());
    if c <= 0.0 {
        1.0
    } else if l > 0.0 {
        c / l
    } else {
        f64::INFINITY
    }
}
