//! Search spaces: the graph abstraction every algorithm runs on.

use crate::Cost;
use core::fmt::Debug;
use core::hash::Hash;

/// A graph to search: nodes, and the weighted edges leaving each node.
///
/// `successors` appends to a caller-owned buffer (cleared by the caller), so an engine can
/// reuse one buffer for every expansion and never allocate per expansion. The trait is object
/// safe: `&dyn SearchSpace<Node = N, Cost = C>` works everywhere a space is expected.
///
/// ```
/// use adfa_search_core::SearchSpace;
/// /// The integers, with an edge n → n+1 of cost 1 and n → 2n of cost 3.
/// struct Line;
/// impl SearchSpace for Line {
///     type Node = u32;
///     type Cost = u32;
///     fn successors(&self, n: u32, out: &mut Vec<(u32, u32)>) {
///         out.push((n + 1, 1));
///         out.push((n * 2, 3));
///     }
/// }
/// let mut buf = Vec::new();
/// Line.successors(4, &mut buf);
/// assert_eq!(buf, vec![(5, 1), (8, 3)]);
/// ```
pub trait SearchSpace {
    /// A node of the graph.
    type Node: Copy + Eq + Hash + Debug;
    /// The edge and path cost type.
    type Cost: Cost;

    /// Appends every `(successor, edge cost)` of `node` to `out`.
    fn successors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>);

    /// What the search engine reads: the [`successors`](SearchSpace::successors) of `node`,
    /// in any order, plus any number of self-loops `(node, cost)`.
    ///
    /// A best-first search never takes a self-loop (the node is closed when its successors
    /// are read, and a loop cannot lower its cost), so a space whose out-degree is bounded
    /// may pad the list to a fixed length, writing blocked moves as self-loops instead of
    /// leaving them out. The engine's loop over the list then has the same trip count at
    /// every node, and the processor predicts its exit (measured faster on grids,
    /// which do this). The default is `successors`; spaces that wrap another should forward
    /// it.
    #[inline]
    fn successors_padded(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        self.successors(node, out)
    }

    /// The cost of the cheapest edge `from → to`, or `None` when there is no such edge.
    ///
    /// The default scans [`SearchSpace::successors`]; spaces with direct edge lookup override it.
    /// Used to validate and cost paths, never inside the search loop.
    fn edge_cost(&self, from: Self::Node, to: Self::Node) -> Option<Self::Cost> {
        let mut buf = Vec::new();
        self.successors(from, &mut buf);
        buf.into_iter()
            .filter(|&(n, _)| n == to)
            .map(|(_, c)| c)
            .fold(None, |best: Option<Self::Cost>, c| match best {
                Some(b) if b <= c => Some(b),
                _ => Some(c),
            })
    }

    /// Whether `node` may be occupied at all (a start or goal must be). Default: always.
    fn is_valid_node(&self, _node: Self::Node) -> bool {
        true
    }
}

/// A space whose nodes map one-to-one onto `0..node_bound()`.
///
/// Like petgraph's `NodeIndexable`: with it, search state lives in flat arrays indexed by
/// node (with generation stamps, so nothing is cleared between queries) instead of a hash map.
/// This is where most of the engine's speed comes from.
pub trait DenseSpace: SearchSpace {
    /// Every [`DenseSpace::index`] is below this bound.
    fn node_bound(&self) -> usize;
    /// The dense index of a node.
    fn index(&self, node: Self::Node) -> usize;
    /// The node with this dense index (the inverse of [`DenseSpace::index`]).
    fn node(&self, index: usize) -> Self::Node;

    /// Gets ready to expand the node at `index` soon: a space may [`prefetch`](fn@crate::prefetch)
    /// what it will read to list the node's successors, and calls `slot` with dense indices
    /// of (or next to) those successors, for the engine to prefetch their search state.
    ///
    /// The engine calls it with the node it expects to pop next, one expansion ahead, so the
    /// memory reads of two expansions overlap. Only a hint: indices out of range are harmless,
    /// and the default does nothing. A grid names the cells around the node.
    #[inline(always)]
    fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
        let _ = (index, slot);
    }
}

/// A space that can also enumerate the edges *entering* a node, for backward searches
/// (D* Lite) and reverse Dijkstra.
pub trait Predecessors: SearchSpace {
    /// Appends every `(predecessor, edge cost)` of `node` to `out`.
    fn predecessors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>);
}

impl<S: SearchSpace + ?Sized> SearchSpace for &S {
    type Node = S::Node;
    type Cost = S::Cost;
    #[inline]
    fn successors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        (**self).successors(node, out)
    }
    #[inline]
    fn successors_padded(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        (**self).successors_padded(node, out)
    }
    fn edge_cost(&self, from: Self::Node, to: Self::Node) -> Option<Self::Cost> {
        (**self).edge_cost(from, to)
    }
    fn is_valid_node(&self, node: Self::Node) -> bool {
        (**self).is_valid_node(node)
    }
}

impl<S: DenseSpace + ?Sized> DenseSpace for &S {
    #[inline]
    fn node_bound(&self) -> usize {
        (**self).node_bound()
    }
    #[inline]
    fn index(&self, node: Self::Node) -> usize {
        (**self).index(node)
    }
    #[inline]
    fn node(&self, index: usize) -> Self::Node {
        (**self).node(index)
    }
    #[inline(always)]
    fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
        (**self).prefetch_successors(index, slot)
    }
}

impl<S: Predecessors + ?Sized> Predecessors for &S {
    #[inline]
    fn predecessors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        (**self).predecessors(node, out)
    }
}

/// The [`DenseSpace`] methods of a wrapper space, forwarded to its `inner` space (the
/// wrappers change costs or add edges, never the node numbering).
macro_rules! forward_dense_space {
    () => {
        #[inline(always)]
        fn node_bound(&self) -> usize {
            self.inner.node_bound()
        }
        #[inline(always)]
        fn index(&self, node: Self::Node) -> usize {
            self.inner.index(node)
        }
        #[inline(always)]
        fn node(&self, index: usize) -> Self::Node {
            self.inner.node(index)
        }
        #[inline(always)]
        fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
            self.inner.prefetch_successors(index, slot)
        }
    };
}
pub(crate) use forward_dense_space;
