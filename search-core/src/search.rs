//! [`PathSearch`]: one start-to-goal search as a composable unit.
//!
//! Replanners (splicing, DA*/DFA*) are generic over the search they run from the relay point,
//! so A*, weighted A* and the anytime drivers plug in alike (ADFA* = splicing ∘ anytime).

use crate::{
    Budget, ClosedPolicy, DenseSpace, Engine, Goal, Heuristic, SearchError, SearchOutcome,
    SearchParams,
};

/// A reusable single-query search: from `start` to any node satisfying `goal`, writing the
/// path into `path`, within `budget`.
pub trait PathSearch<S: DenseSpace> {
    /// Runs one search.
    ///
    /// # Errors
    /// Whatever the underlying search reports (invalid start, invalid edge cost, ...).
    fn search_path<G, H>(
        &mut self,
        space: &S,
        start: S::Node,
        goal: &G,
        heuristic: &H,
        budget: &Budget,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>;
}

/// A* or weighted A* on a kept [`Engine`], as a [`PathSearch`].
///
/// ```
/// use adfa_search_core::{BestFirst, Budget, PathSearch, HashIndexed, SearchSpace, Target};
/// struct Line;
/// impl SearchSpace for Line {
///     type Node = i64;
///     type Cost = u32;
///     fn successors(&self, n: i64, out: &mut Vec<(i64, u32)>) { out.push((n + 1, 1)); }
/// }
/// let space = HashIndexed::new(Line);
/// let mut search = BestFirst::astar();
/// let mut path = Vec::new();
/// let o = search.search_path(&space, 0, &Target(3), &|n: i64| (3 - n) as u32, &Budget::unlimited(), &mut path).unwrap();
/// assert_eq!((o.cost, path.len()), (Some(3), 4));
/// ```
#[derive(Debug)]
pub struct BestFirst<N, C: crate::Cost> {
    /// The kept engine.
    pub engine: Engine<N, C>,
    /// Heuristic weight ε (1 = A*).
    pub weight: f64,
    /// Closed-node policy.
    pub closed: ClosedPolicy,
}

impl<N: Copy + core::fmt::Debug, C: crate::Cost> BestFirst<N, C> {
    /// A* (ε = 1).
    pub fn astar() -> Self {
        Self::weighted(1.0)
    }

    /// Weighted A* with weight `weight` (checked when searching).
    pub fn weighted(weight: f64) -> Self {
        BestFirst {
            engine: Engine::new(),
            weight,
            closed: ClosedPolicy::Ignore,
        }
    }
}

impl<S: DenseSpace> PathSearch<S> for BestFirst<S::Node, S::Cost> {
    fn search_path<G, H>(
        &mut self,
        space: &S,
        start: S::Node,
        goal: &G,
        heuristic: &H,
        budget: &Budget,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        let params = SearchParams {
            weight: self.weight,
            budget: budget.clone(),
            closed: self.closed,
        };
        self.engine
            .search_into(space, start, goal, heuristic, &params, path, &mut ())
    }
}

/// A [`PathSearch`] whose every search gets its own relative time limit (on top of the
/// budget it is given, the tighter one wins).
///
/// A relative [`Budget::with_time_limit`] on the replanner does the same per `plan`/`update`
/// call and is usually what a robot wants (one deadline shared by every inner search of the
/// call); this wrapper limits each inner search separately.
///
/// ```
/// use adfa_search_core::{BestFirst, Budget, HashIndexed, PathSearch, SearchSpace, Target, TimeLimited};
/// use std::time::Duration;
/// struct Line;
/// impl SearchSpace for Line {
///     type Node = i64;
///     type Cost = u32;
///     fn successors(&self, n: i64, out: &mut Vec<(i64, u32)>) { out.push((n + 1, 1)); }
/// }
/// let mut search = TimeLimited::new(BestFirst::astar(), Duration::from_secs(1));
/// let mut path = Vec::new();
/// let space = HashIndexed::new(Line);
/// let o = search.search_path(&space, 0, &Target(5), &|_: i64| 0u32, &Budget::unlimited(), &mut path).unwrap();
/// assert_eq!(o.cost, Some(5));
/// ```
#[derive(Debug)]
pub struct TimeLimited<P> {
    /// The wrapped search.
    pub inner: P,
    /// Wall-clock limit of each search.
    pub limit: std::time::Duration,
}

impl<P> TimeLimited<P> {
    /// Wraps `inner`, limiting each of its searches to `limit`.
    pub fn new(inner: P, limit: std::time::Duration) -> Self {
        TimeLimited { inner, limit }
    }
}

impl<S: DenseSpace, P: PathSearch<S>> PathSearch<S> for TimeLimited<P> {
    fn search_path<G, H>(
        &mut self,
        space: &S,
        start: S::Node,
        goal: &G,
        heuristic: &H,
        budget: &Budget,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        let limit = budget.time_limit.map_or(self.limit, |t| t.min(self.limit));
        let b = budget.clone().with_time_limit(limit);
        self.inner
            .search_path(space, start, goal, heuristic, &b, path)
    }
}
