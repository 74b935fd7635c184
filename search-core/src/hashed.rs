//! [`HashIndexed`]: dense indices for any space, assigned on first sight through a hash map.

use crate::{DenseSpace, Predecessors, SearchSpace};
use std::cell::RefCell;
use std::collections::HashMap;

/// Makes any [`SearchSpace`] usable by the [`Engine`](crate::Engine) by numbering its nodes
/// the first time they are seen.
///
/// Numbers are stable for the adapter's lifetime, so incremental algorithms can keep state
/// across queries. Costs one hash lookup per generated node; spaces that can number their nodes
/// themselves (grids, petgraph graphs) should implement [`DenseSpace`] instead.
///
/// ```
/// use adfa_search_core::{astar, HashIndexed, SearchSpace};
/// struct Collatz;
/// impl SearchSpace for Collatz {
///     type Node = u64;
///     type Cost = u32;
///     fn successors(&self, n: u64, out: &mut Vec<(u64, u32)>) {
///         out.push((n * 2, 1));
///         if n % 3 == 1 && n > 1 { out.push(((n - 1) / 3, 1)); }
///     }
/// }
/// let space = HashIndexed::new(Collatz);
/// let r = astar(&space, 1u64, 5, |_: u64| 0u32).unwrap();
/// assert_eq!(r.solution().unwrap().nodes, vec![1, 2, 4, 8, 16, 5]);
/// ```
#[derive(Debug)]
pub struct HashIndexed<S: SearchSpace> {
    inner: S,
    ids: RefCell<HashMap<S::Node, u32>>,
    nodes: RefCell<Vec<S::Node>>,
    limit: usize,
}

impl<S: SearchSpace> HashIndexed<S> {
    /// Wraps `inner`; at most `u32::MAX - 1` distinct nodes can be numbered.
    pub fn new(inner: S) -> Self {
        Self::with_limit(inner, u32::MAX as usize - 2)
    }

    /// Wraps `inner`, numbering at most `limit` distinct nodes (a memory cap: searches that
    /// would see more fail with [`SearchError::IndexOutOfBounds`](crate::SearchError)).
    pub fn with_limit(inner: S, limit: usize) -> Self {
        HashIndexed {
            inner,
            ids: RefCell::new(HashMap::new()),
            nodes: RefCell::new(Vec::new()),
            limit: limit.min(u32::MAX as usize - 2),
        }
    }

    /// The wrapped space.
    pub fn inner(&self) -> &S {
        &self.inner
    }

    /// Number of nodes numbered so far.
    pub fn numbered(&self) -> usize {
        self.nodes.borrow().len()
    }
}

impl<S: SearchSpace> SearchSpace for HashIndexed<S> {
    type Node = S::Node;
    type Cost = S::Cost;
    #[inline]
    fn successors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        self.inner.successors(node, out)
    }
    #[inline]
    fn successors_padded(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        self.inner.successors_padded(node, out)
    }
    fn edge_cost(&self, from: Self::Node, to: Self::Node) -> Option<Self::Cost> {
        self.inner.edge_cost(from, to)
    }
    fn is_valid_node(&self, node: Self::Node) -> bool {
        self.inner.is_valid_node(node)
    }
}

impl<S: SearchSpace> DenseSpace for HashIndexed<S> {
    fn node_bound(&self) -> usize {
        // Room for one more than numbered so far, up to the limit: the engine grows on demand.
        (self.nodes.borrow().len() + 1)
            .min(self.limit)
            .max(self.nodes.borrow().len())
    }

    #[inline]
    fn index(&self, node: Self::Node) -> usize {
        let mut ids = self.ids.borrow_mut();
        let mut nodes = self.nodes.borrow_mut();
        let next = nodes.len();
        *ids.entry(node).or_insert_with(|| {
            nodes.push(node);
            next as u32
        }) as usize
    }

    #[inline]
    fn node(&self, index: usize) -> Self::Node {
        self.nodes.borrow()[index]
    }
}

impl<S: Predecessors> Predecessors for HashIndexed<S> {
    fn predecessors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        self.inner.predecessors(node, out)
    }
}
