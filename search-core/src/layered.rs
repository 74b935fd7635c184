//! Cost layers as decorators: add a per-node traversal cost to any space, or remove nodes.
//!
//! This is where the paper's obstacle level F lives in the core: F is a cost paid when
//! *entering* a node, so it accumulates into `g` and path costs stay well defined
//! (`f = F + g + ε·h`, eq. 10). Grid layers (distance transform, dilation, obstacle level,
//! inflation) implement [`NodeCost`] in `adfa-grid-maps`.

use crate::{Cost, DenseSpace, Predecessors, SearchSpace};

/// The extra cost of entering a node: `Some(c)` adds `c ≥ 0`, `None` makes the node
/// impassable. One method, like rstar's small traits; closures implement it too.
///
/// ```
/// use adfa_search_core::NodeCost;
/// let wall_tax = |n: u32| if n == 3 { None } else { Some(n % 2) };
/// assert_eq!(NodeCost::<u32, u32>::entry_cost(&wall_tax, 5), Some(1));
/// assert_eq!(NodeCost::<u32, u32>::entry_cost(&wall_tax, 3), None);
/// ```
pub trait NodeCost<N, C> {
    /// Extra cost of entering `node`, or `None` when it may not be entered.
    fn entry_cost(&self, node: N) -> Option<C>;

    /// Whether every node costs nothing extra and none is impassable, so that a
    /// [`Layered`] space may pass its inner space's edges through unchanged (checked once
    /// per call, not per edge). `false` by default; a layer that can be empty says so here.
    #[inline(always)]
    fn costs_nothing(&self) -> bool {
        false
    }
}

impl<N, C, F: Fn(N) -> Option<C>> NodeCost<N, C> for F {
    #[inline(always)]
    fn entry_cost(&self, node: N) -> Option<C> {
        self(node)
    }
}

/// A space whose edges into node `m` cost `edge + layer.entry_cost(m)`, and whose nodes
/// with no entry cost are removed. Layers stack: `Layered<Layered<S, A>, B>`.
///
/// Heuristics of the inner space stay admissible (entry costs are non-negative).
#[derive(Copy, Clone, Debug)]
pub struct Layered<S, L> {
    /// The inner space.
    pub inner: S,
    /// The cost layer.
    pub layer: L,
}

impl<S, L> Layered<S, L> {
    /// Decorates `inner` with `layer`.
    pub fn new(inner: S, layer: L) -> Self {
        Layered { inner, layer }
    }
}

impl<S: SearchSpace, L: NodeCost<S::Node, S::Cost>> SearchSpace for Layered<S, L> {
    type Node = S::Node;
    type Cost = S::Cost;

    #[inline]
    fn successors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        let first = out.len();
        self.inner.successors(node, out);
        if self.layer.costs_nothing() {
            return;
        }
        let mut keep = first;
        for i in first..out.len() {
            let (m, c) = out[i];
            if let Some(extra) = self.layer.entry_cost(m) {
                out[keep] = (m, c.add_saturating(extra));
                keep += 1;
            }
        }
        out.truncate(keep);
    }

    /// The inner space's padded list with the layer's costs; moves into nodes the layer
    /// makes impassable become self-loops too (the list keeps its length).
    #[inline]
    fn successors_padded(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        let first = out.len();
        self.inner.successors_padded(node, out);
        if self.layer.costs_nothing() {
            return;
        }
        for e in &mut out[first..] {
            let (m, c) = *e;
            *e = match self.layer.entry_cost(m) {
                Some(extra) => (m, c.add_saturating(extra)),
                None => (node, c),
            };
        }
    }

    fn edge_cost(&self, from: Self::Node, to: Self::Node) -> Option<Self::Cost> {
        if self.layer.costs_nothing() {
            return self.inner.edge_cost(from, to);
        }
        let extra = self.layer.entry_cost(to)?;
        Some(self.inner.edge_cost(from, to)?.add_saturating(extra))
    }

    /// The inner space's validity: the layer governs *entering* nodes, so a robot standing on
    /// a cell its layer makes impassable (an obstacle appeared around it) may still leave.
    fn is_valid_node(&self, node: Self::Node) -> bool {
        self.inner.is_valid_node(node)
    }
}

impl<S: DenseSpace, L: NodeCost<S::Node, S::Cost>> DenseSpace for Layered<S, L> {
    crate::space::forward_dense_space!();
}

impl<S: Predecessors, L: NodeCost<S::Node, S::Cost>> Predecessors for Layered<S, L> {
    /// Edges entering `node` all pay `node`'s entry cost; none enter an impassable node.
    fn predecessors(&self, node: Self::Node, out: &mut Vec<(Self::Node, Self::Cost)>) {
        if self.layer.costs_nothing() {
            return self.inner.predecessors(node, out);
        }
        let Some(extra) = self.layer.entry_cost(node) else {
            return;
        };
        let first = out.len();
        self.inner.predecessors(node, out);
        let mut keep = first;
        for i in first..out.len() {
            let (p, c) = out[i];
            if self.layer.entry_cost(p).is_some() {
                out[keep] = (p, c.add_saturating(extra));
                keep += 1;
            }
        }
        out.truncate(keep);
    }
}
