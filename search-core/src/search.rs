//! [`PathSearch`]: one start-to-goal search as a composable unit.
//!
//! Replanners (splicing, DA*/DFA*) are generic over the search they run from the relay point,
//! so A*, weighted A* and the anytime drivers plug in alike (ADFA* = splicing ∘ anytime).

use crate::{
    Budget, ClosedPolicy, DenseSpace, Engine, Goal, Heuristic, SearchError, SearchOutcome,
    SearchParams,
};

/// No limits, for queries built without a budget.
static UNLIMITED: Budget = Budget {
    time_limit: None,
    deadline_at: None,
    max_expansions: None,
    cancel: None,
};

/// One search query: where it starts, which nodes end it, the heuristic guiding it and the
/// budget it runs under. Every [`PathSearch`] and [`AnytimeSearch`](crate::AnytimeSearch)
/// takes one; it only borrows, so it is `Copy` and can be handed to several searches.
///
/// ```
/// use adfa_search_core::{Budget, SearchQuery, Target};
/// let h = |n: i64| (3 - n) as u32;
/// let budget = Budget::unlimited().with_max_expansions(100);
/// let q = SearchQuery::new(0, &Target(3), &h).within(&budget);
/// assert_eq!((q.start, q.budget.max_expansions), (0, Some(100)));
/// assert_eq!(SearchQuery::new(0, &Target(3), &h).budget.max_expansions, None);
/// ```
#[derive(Debug)]
pub struct SearchQuery<'q, N, G: ?Sized, H> {
    /// The start node.
    pub start: N,
    /// Which nodes end the search (a [`Target`](crate::Target) or any predicate).
    pub goal: &'q G,
    /// The heuristic (admissible for optimal searches).
    pub heuristic: &'q H,
    /// When to give up ([`Budget::unlimited`] unless [`SearchQuery::within`] says otherwise).
    pub budget: &'q Budget,
}

impl<N: Copy, G: ?Sized, H> Clone for SearchQuery<'_, N, G, H> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<N: Copy, G: ?Sized, H> Copy for SearchQuery<'_, N, G, H> {}

impl<'q, N, G: ?Sized, H> SearchQuery<'q, N, G, H> {
    /// A query from `start` to `goal` guided by `heuristic`, without limits.
    pub fn new(start: N, goal: &'q G, heuristic: &'q H) -> Self {
        SearchQuery {
            start,
            goal,
            heuristic,
            budget: &UNLIMITED,
        }
    }

    /// The same query under `budget`.
    pub fn within(self, budget: &'q Budget) -> Self {
        SearchQuery { budget, ..self }
    }

    /// The same query from another start node.
    pub fn starting_at(self, start: N) -> Self {
        SearchQuery { start, ..self }
    }
}

/// A reusable single-query search: from `query.start` to any node satisfying `query.goal`,
/// writing the path into `path`, within `query.budget`.
pub trait PathSearch<S: DenseSpace> {
    /// Runs one search.
    ///
    /// # Errors
    /// Whatever the underlying search reports (invalid start, invalid edge cost, ...).
    fn search_path<G, H>(
        &mut self,
        space: &S,
        query: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>;
}

/// A* or weighted A* on a kept [`Engine`], as a [`PathSearch`].
///
/// ```
/// use adfa_search_core::{BestFirst, PathSearch, HashIndexed, SearchQuery, SearchSpace, Target};
/// struct Line;
/// impl SearchSpace for Line {
///     type Node = i64;
///     type Cost = u32;
///     fn successors(&self, n: i64, out: &mut Vec<(i64, u32)>) { out.push((n + 1, 1)); }
/// }
/// let space = HashIndexed::new(Line);
/// let mut search = BestFirst::astar();
/// let mut path = Vec::new();
/// let h = |n: i64| (3 - n) as u32;
/// let o = search.search_path(&space, SearchQuery::new(0, &Target(3), &h), &mut path).unwrap();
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
        q: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        let params = SearchParams {
            weight: self.weight,
            budget: q.budget.clone(),
            closed: self.closed,
        };
        self.engine
            .search_into(space, q.start, q.goal, q.heuristic, &params, path, &mut ())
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
/// use adfa_search_core::{BestFirst, HashIndexed, PathSearch, SearchQuery, SearchSpace, Target, TimeLimited};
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
/// let o = search.search_path(&space, SearchQuery::new(0, &Target(5), &|_: i64| 0u32), &mut path).unwrap();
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
        q: SearchQuery<'_, S::Node, G, H>,
        path: &mut Vec<S::Node>,
    ) -> Result<SearchOutcome<S::Node, S::Cost>, SearchError>
    where
        G: Goal<S::Node> + ?Sized,
        H: Heuristic<S::Node, S::Cost>,
    {
        let limit = q
            .budget
            .time_limit
            .map_or(self.limit, |t| t.min(self.limit));
        let b = q.budget.clone().with_time_limit(limit);
        self.inner.search_path(space, q.within(&b), path)
    }
}
