//! Goals as predicates.

/// When a search may stop: a single node, any of a set, or any predicate.
///
/// Implemented for closures `Fn(N) -> bool` and for [`Target`].
///
/// ```
/// use adfa_search_core::{Goal, Target};
/// assert!(Target(3).is_goal(3));
/// let even = |n: u32| n % 2 == 0;
/// assert!(even.is_goal(4));
/// ```
pub trait Goal<N> {
    /// Whether `node` satisfies the goal.
    fn is_goal(&self, node: N) -> bool;
}

impl<N, F: Fn(N) -> bool> Goal<N> for F {
    #[inline(always)]
    fn is_goal(&self, node: N) -> bool {
        self(node)
    }
}

/// The goal "reach this node".
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub struct Target<N>(pub N);

impl<N: PartialEq> Goal<N> for Target<N> {
    #[inline(always)]
    fn is_goal(&self, node: N) -> bool {
        self.0 == node
    }
}
