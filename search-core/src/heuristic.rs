//! Heuristics: estimates of the remaining cost to the goal.

use crate::Cost;
use core::marker::PhantomData;

/// An estimate `h(n)` of the cost from `n` to the goal.
///
/// Admissible (never above the true cost) and consistent heuristics make A* optimal; weighted
/// searches multiply it by ε. Implemented for every `Fn(N) -> C` closure.
///
/// ```
/// use adfa_search_core::Heuristic;
/// let h = |n: i32| (10 - n).unsigned_abs();
/// assert_eq!(h.estimate(7), 3);
/// ```
pub trait Heuristic<N, C> {
    /// The estimate for `node`.
    fn estimate(&self, node: N) -> C;

    /// A cache hint: the engine expands `node` next, so the estimates of its successors are
    /// asked for soon. A heuristic that reads large tables may
    /// [`prefetch`](fn@crate::prefetch) what those estimates will read. The engine calls it
    /// one expansion ahead (with the node its open list will most likely return next),
    /// beside [`DenseSpace::prefetch_successors`](crate::DenseSpace::prefetch_successors).
    /// Only a hint; the default does nothing, and wrappers should forward it.
    #[inline(always)]
    fn prefetch_around(&self, node: N) {
        let _ = node;
    }
}

impl<N, C, F: Fn(N) -> C> Heuristic<N, C> for F {
    #[inline(always)]
    fn estimate(&self, node: N) -> C {
        self(node)
    }
}

/// The zero heuristic: turns A* into Dijkstra's algorithm.
#[derive(Copy, Clone, Debug, Default)]
pub struct ZeroHeuristic;

impl<N, C: Cost> Heuristic<N, C> for ZeroHeuristic {
    #[inline(always)]
    fn estimate(&self, _node: N) -> C {
        C::zero()
    }
}

/// Adapts a heuristic written for one cost type to a scaled one (e.g. metres to 10/14 units).
#[derive(Copy, Clone, Debug)]
pub struct Scaled<H, C> {
    /// The inner heuristic.
    pub inner: H,
    /// Factor applied to its estimates (must keep it admissible).
    pub factor: f64,
    _c: PhantomData<C>,
}

impl<H, C> Scaled<H, C> {
    /// Scales `inner` by `factor`.
    pub fn new(inner: H, factor: f64) -> Self {
        Scaled {
            inner,
            factor,
            _c: PhantomData,
        }
    }
}

impl<N, C: Cost, H: Heuristic<N, C>> Heuristic<N, C> for Scaled<H, C> {
    #[inline]
    fn estimate(&self, node: N) -> C {
        self.inner.estimate(node).weighted(self.factor)
    }
    #[inline(always)]
    fn prefetch_around(&self, node: N) {
        self.inner.prefetch_around(node);
    }
}
