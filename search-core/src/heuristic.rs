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
}
