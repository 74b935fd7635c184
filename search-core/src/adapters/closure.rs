//! Search spaces from successor closures (the ergonomics of the `pathfinding` crate), for quick
//! research variants.
//!
//! - [`FnSpace`]: a closure `n -> impl IntoIterator<Item = (n, cost)>`; the engine's buffer is
//!   extended from the iterator, so a closure returning an array, an `Option` or an iterator
//!   chain allocates nothing per expansion.
//! - [`FillSpace`]: a closure `(n, &mut Vec<(n, cost)>)` that pushes into the engine's buffer
//!   directly (zero allocation whatever it does).
//! - [`astar_fn`], [`dijkstra_fn`]: one-call searches like `pathfinding::prelude::astar`,
//!   returning `Ok(Some((path, cost)))`.
//!
//! Both spaces number their nodes on first sight: wrap them in
//! [`HashIndexed`] to run the [`Engine`] on them, or use
//! the one-call functions, which do it for you.

use crate::{
    Cost, Engine, Goal, HashIndexed, Heuristic, SearchError, SearchParams, SearchSpace,
    ZeroHeuristic,
};
use core::fmt::Debug;
use core::hash::Hash;
use core::marker::PhantomData;

/// A [`SearchSpace`] whose successors come from a closure returning an iterator.
///
/// ```
/// use adfa_search_core::{astar, FnSpace, HashIndexed};
/// // Knight moves on an 8×8 board, unit cost; an array needs no allocation.
/// let knight = FnSpace::new(|(x, y): (i8, i8)| {
///     [(1, 2), (2, 1), (2, -1), (1, -2), (-1, -2), (-2, -1), (-2, 1), (-1, 2)]
///         .into_iter()
///         .map(move |(dx, dy)| (x + dx, y + dy))
///         .filter(|&(a, b)| (0..8).contains(&a) && (0..8).contains(&b))
///         .map(|n| (n, 1u32))
/// });
/// let space = HashIndexed::new(knight);
/// let r = astar(&space, (0, 0), (7, 7), |_: (i8, i8)| 0u32).unwrap();
/// assert_eq!(r.solution().unwrap().cost, 6);
/// ```
pub struct FnSpace<N, C, F> {
    successors: F,
    _types: PhantomData<fn(N) -> C>,
}

impl<N, C, F, I> FnSpace<N, C, F>
where
    F: Fn(N) -> I,
    I: IntoIterator<Item = (N, C)>,
{
    /// A space with the successors `successors(n)` of each node `n`.
    pub fn new(successors: F) -> Self {
        FnSpace {
            successors,
            _types: PhantomData,
        }
    }
}

impl<N, C, F> Debug for FnSpace<N, C, F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("FnSpace")
    }
}

impl<N, C, F, I> SearchSpace for FnSpace<N, C, F>
where
    N: Copy + Eq + Hash + Debug,
    C: Cost,
    F: Fn(N) -> I,
    I: IntoIterator<Item = (N, C)>,
{
    type Node = N;
    type Cost = C;

    #[inline]
    fn successors(&self, node: N, out: &mut Vec<(N, C)>) {
        out.extend((self.successors)(node));
    }

    fn edge_cost(&self, from: N, to: N) -> Option<C> {
        min_cost_to((self.successors)(from), to)
    }
}

/// A [`SearchSpace`] whose successors are pushed by a closure into the engine's buffer.
///
/// ```
/// use adfa_search_core::{dijkstra, FillSpace, HashIndexed};
/// let line = FillSpace::new(|n: i64, out: &mut Vec<(i64, f64)>| {
///     out.push((n + 1, 1.0));
///     if n % 5 == 0 { out.push((n + 5, 2.5)); }
/// });
/// let r = dijkstra(&HashIndexed::new(line), 0, 10).unwrap();
/// assert_eq!(r.solution().unwrap().cost, 5.0);
/// ```
pub struct FillSpace<N, C, F> {
    fill: F,
    _types: PhantomData<fn(N) -> C>,
}

impl<N, C, F> FillSpace<N, C, F>
where
    F: Fn(N, &mut Vec<(N, C)>),
{
    /// A space whose successors of `n` are what `fill(n, out)` appends to `out`.
    pub fn new(fill: F) -> Self {
        FillSpace {
            fill,
            _types: PhantomData,
        }
    }
}

impl<N, C, F> Debug for FillSpace<N, C, F> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str("FillSpace")
    }
}

impl<N, C, F> SearchSpace for FillSpace<N, C, F>
where
    N: Copy + Eq + Hash + Debug,
    C: Cost,
    F: Fn(N, &mut Vec<(N, C)>),
{
    type Node = N;
    type Cost = C;

    #[inline]
    fn successors(&self, node: N, out: &mut Vec<(N, C)>) {
        (self.fill)(node, out);
    }
}

fn min_cost_to<N: PartialEq, C: Cost>(edges: impl IntoIterator<Item = (N, C)>, to: N) -> Option<C> {
    edges
        .into_iter()
        .filter(|(n, _)| *n == to)
        .map(|(_, c)| c)
        .fold(None, |best: Option<C>, c| match best {
            Some(b) if b <= c => Some(b),
            _ => Some(c),
        })
}

/// A* from `start` until `is_goal`, over the successors given by a closure, like
/// `pathfinding::prelude::astar`: `Ok(Some((path, cost)))`, or `Ok(None)` when no goal is
/// reachable.
///
/// Nodes are numbered through a hash map on first sight ([`HashIndexed`]); keep an
/// [`Engine`] and a `HashIndexed<FnSpace>` yourself to amortise that over many queries.
///
/// ```
/// use adfa_search_core::astar_fn;
/// // Reach 100 from 1 with "+1" (cost 1) and "×2" (cost 1).
/// let (path, cost) = astar_fn(
///     1u32,
///     |n| [(n + 1, 1u32), (n * 2, 1)].into_iter().filter(|&(m, _)| m <= 100),
///     |_| 0,
///     |n| n == 100,
/// )
/// .unwrap()
/// .unwrap();
/// assert_eq!((path.first(), path.last(), cost), (Some(&1), Some(&100), 8));
/// ```
///
/// # Errors
/// [`SearchError::InvalidEdgeCost`] when the closure yields a NaN or negative cost.
pub fn astar_fn<N, C, F, I, H, G>(
    start: N,
    successors: F,
    heuristic: H,
    is_goal: G,
) -> Result<Option<(Vec<N>, C)>, SearchError>
where
    N: Copy + Eq + Hash + Debug,
    C: Cost,
    F: Fn(N) -> I,
    I: IntoIterator<Item = (N, C)>,
    H: Heuristic<N, C>,
    G: Goal<N>,
{
    let space = HashIndexed::new(FnSpace::new(successors));
    let r = Engine::new().search(&space, start, &is_goal, &heuristic, &SearchParams::astar())?;
    Ok(r.solution().map(|p| (p.nodes.clone(), p.cost)))
}

/// Dijkstra's algorithm from `start` until `is_goal` over closure successors, like
/// `pathfinding::prelude::dijkstra`.
///
/// ```
/// use adfa_search_core::dijkstra_fn;
/// let r = dijkstra_fn(0i32, |n| [(n + 1, 2.0), (n + 3, 5.0)], |n| n == 6).unwrap();
/// assert_eq!(r.map(|(_, c)| c), Some(10.0));
/// ```
///
/// # Errors
/// [`SearchError::InvalidEdgeCost`] when the closure yields a NaN or negative cost.
pub fn dijkstra_fn<N, C, F, I, G>(
    start: N,
    successors: F,
    is_goal: G,
) -> Result<Option<(Vec<N>, C)>, SearchError>
where
    N: Copy + Eq + Hash + Debug,
    C: Cost,
    F: Fn(N) -> I,
    I: IntoIterator<Item = (N, C)>,
    G: Goal<N>,
{
    astar_fn(start, successors, ZeroHeuristic, is_goal)
}
