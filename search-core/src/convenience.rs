//! One-call entry points for quick use; keep an [`Engine`] for repeated queries.

use crate::{
    DenseSpace, Engine, Heuristic, SearchError, SearchParams, SearchResult, Target, ZeroHeuristic,
};

/// A* from `start` to `goal` with a fresh engine.
///
/// # Errors
/// As [`Engine::search_into`].
pub fn astar<S, H>(
    space: &S,
    start: S::Node,
    goal: S::Node,
    heuristic: H,
) -> Result<SearchResult<S::Node, S::Cost>, SearchError>
where
    S: DenseSpace,
    H: Heuristic<S::Node, S::Cost>,
{
    Engine::new().search(
        space,
        start,
        &Target(goal),
        &heuristic,
        &SearchParams::astar(),
    )
}

/// Weighted A* (`f = g + ε·h`) from `start` to `goal` with a fresh engine.
///
/// # Errors
/// As [`Engine::search_into`].
pub fn weighted_astar<S, H>(
    space: &S,
    start: S::Node,
    goal: S::Node,
    heuristic: H,
    weight: f64,
) -> Result<SearchResult<S::Node, S::Cost>, SearchError>
where
    S: DenseSpace,
    H: Heuristic<S::Node, S::Cost>,
{
    Engine::new().search(
        space,
        start,
        &Target(goal),
        &heuristic,
        &SearchParams::weighted(weight),
    )
}

/// Dijkstra's algorithm from `start` to `goal` with a fresh engine.
///
/// # Errors
/// As [`Engine::search_into`].
pub fn dijkstra<S>(
    space: &S,
    start: S::Node,
    goal: S::Node,
) -> Result<SearchResult<S::Node, S::Cost>, SearchError>
where
    S: DenseSpace,
{
    Engine::new().search(
        space,
        start,
        &Target(goal),
        &ZeroHeuristic,
        &SearchParams::astar(),
    )
}
