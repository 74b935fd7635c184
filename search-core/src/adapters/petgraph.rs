//! [`PetgraphSpace`]: any petgraph graph as a dense search space (feature `petgraph`).
//!
//! Works over petgraph's `visit` traits, so `&Graph`, `&StableGraph`, `&Csr`, `&GraphMap`,
//! `&MatrixGraph` and filtered or reversed views all fit: successors come from
//! [`IntoEdges`], dense indices from [`NodeIndexable`] (`to_index` / `from_index` /
//! `node_bound`), so the [`Engine`](crate::Engine) keeps its state in flat arrays with no
//! hashing. Edge costs come from the edge weight ([`PetgraphSpace::weights`]), a function of
//! the weight ([`PetgraphSpace::map_weights`]) or of the whole edge reference
//! ([`PetgraphSpace::new`]). NaN or negative costs are reported by the engine as
//! [`SearchError::InvalidEdgeCost`](crate::SearchError::InvalidEdgeCost).
//!
//! Undirected graphs: every edge is usable both ways (petgraph yields it from both ends).

use crate::{Cost, DenseSpace, Predecessors, SearchSpace};
use ::petgraph::Direction;
use ::petgraph::visit::{EdgeRef, IntoEdges, IntoEdgesDirected, NodeIndexable};
use core::fmt::Debug;
use core::hash::Hash;
use core::marker::PhantomData;

/// The cost of a petgraph edge, from its edge reference `R`.
///
/// Implemented for closures `Fn(R) -> C`, for [`Weight`] (the weight itself) and for
/// [`MapWeight`] (a function of the weight).
pub trait EdgeCost<R, C> {
    /// The cost of `edge`.
    fn cost_of(&self, edge: R) -> C;
}

impl<R, C, F: Fn(R) -> C> EdgeCost<R, C> for F {
    #[inline(always)]
    fn cost_of(&self, edge: R) -> C {
        self(edge)
    }
}

/// Edge cost = the edge weight (which must be a [`Cost`]).
#[derive(Copy, Clone, Debug, Default)]
pub struct Weight;

impl<R: EdgeRef> EdgeCost<R, R::Weight> for Weight
where
    R::Weight: Copy,
{
    #[inline(always)]
    fn cost_of(&self, edge: R) -> R::Weight {
        *edge.weight()
    }
}

/// Edge cost = a function of the edge weight.
#[derive(Copy, Clone, Debug)]
pub struct MapWeight<F>(pub F);

impl<R: EdgeRef, C, F: Fn(&R::Weight) -> C> EdgeCost<R, C> for MapWeight<F> {
    #[inline(always)]
    fn cost_of(&self, edge: R) -> C {
        (self.0)(edge.weight())
    }
}

/// A petgraph graph (a `visit` reference such as `&Graph`) as a [`DenseSpace`].
///
/// ```
/// use adfa_search_core::{astar, PetgraphSpace};
/// use petgraph::graph::UnGraph;
/// let g = UnGraph::<(), f64>::from_edges([(0, 1, 1.0), (1, 2, 1.5), (0, 2, 3.0)]);
/// let space = PetgraphSpace::weights(&g);
/// let (s, t) = (0.into(), 2.into());
/// let r = astar(&space, s, t, |_| 0.0).unwrap();
/// let path = r.solution().unwrap();
/// assert_eq!(path.cost, 2.5);
/// assert_eq!(path.nodes, vec![0.into(), 1.into(), 2.into()]);
/// ```
pub struct PetgraphSpace<G, F, C> {
    graph: G,
    cost: F,
    _cost: PhantomData<fn() -> C>,
}

impl<G: Copy, F: Clone, C> Clone for PetgraphSpace<G, F, C> {
    fn clone(&self) -> Self {
        PetgraphSpace {
            graph: self.graph,
            cost: self.cost.clone(),
            _cost: PhantomData,
        }
    }
}

impl<G: Debug, F, C> Debug for PetgraphSpace<G, F, C> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("PetgraphSpace")
            .field("graph", &self.graph)
            .finish_non_exhaustive()
    }
}

impl<G, F, C> PetgraphSpace<G, F, C>
where
    G: IntoEdges,
    F: Fn(G::EdgeRef) -> C,
{
    /// A space whose edge costs are `cost(edge_reference)`.
    ///
    /// ```
    /// use adfa_search_core::{dijkstra, PetgraphSpace};
    /// use petgraph::graph::DiGraph;
    /// use petgraph::visit::EdgeRef;
    /// // Weights are lengths in cm; plan in metres, with a toll on edges leaving node 0.
    /// let g = DiGraph::<(), u32>::from_edges([(0, 1, 250), (1, 2, 100), (0, 2, 400)]);
    /// let space = PetgraphSpace::new(&g, |e: petgraph::graph::EdgeReference<u32>| {
    ///     *e.weight() as f64 / 100.0 + if e.source().index() == 0 { 1.0 } else { 0.0 }
    /// });
    /// let r = dijkstra(&space, 0.into(), 2.into()).unwrap();
    /// assert_eq!(r.solution().unwrap().cost, 4.5); // 2.5 + 1 toll + 1, not 4 + 1
    /// ```
    pub fn new(graph: G, cost: F) -> Self {
        PetgraphSpace {
            graph,
            cost,
            _cost: PhantomData,
        }
    }
}

impl<G> PetgraphSpace<G, Weight, G::EdgeWeight>
where
    G: IntoEdges,
    G::EdgeWeight: Cost,
{
    /// A space whose edge costs are the edge weights.
    pub fn weights(graph: G) -> Self {
        PetgraphSpace {
            graph,
            cost: Weight,
            _cost: PhantomData,
        }
    }
}

impl<G, F, C> PetgraphSpace<G, MapWeight<F>, C>
where
    G: IntoEdges,
    F: Fn(&G::EdgeWeight) -> C,
{
    /// A space whose edge costs are `cost(&weight)`.
    ///
    /// ```
    /// use adfa_search_core::{dijkstra, PetgraphSpace};
    /// use petgraph::graph::UnGraph;
    /// struct Road { km: f64, toll: f64 }
    /// let g = UnGraph::<(), Road>::from_edges([(0, 1, Road { km: 2.0, toll: 5.0 }), (1, 2, Road { km: 1.0, toll: 0.0 })]);
    /// let space = PetgraphSpace::map_weights(&g, |r: &Road| r.km + r.toll);
    /// assert_eq!(dijkstra(&space, 0.into(), 2.into()).unwrap().solution().unwrap().cost, 8.0);
    /// ```
    pub fn map_weights(graph: G, cost: F) -> Self {
        PetgraphSpace {
            graph,
            cost: MapWeight(cost),
            _cost: PhantomData,
        }
    }
}

impl<G: Copy, F, C> PetgraphSpace<G, F, C> {
    /// The wrapped graph reference.
    pub fn graph(&self) -> G {
        self.graph
    }
}

/// The endpoint of `e` that is not `n` (the target for edges leaving `n`, robust to graph
/// types that report undirected edges either way round).
#[inline(always)]
fn other_end<R: EdgeRef>(e: &R, n: R::NodeId) -> R::NodeId
where
    R::NodeId: PartialEq,
{
    let t = e.target();
    if t == n { e.source() } else { t }
}

impl<G, F, C> SearchSpace for PetgraphSpace<G, F, C>
where
    G: IntoEdges + NodeIndexable,
    G::NodeId: Eq + Hash + Debug,
    F: EdgeCost<G::EdgeRef, C>,
    C: Cost,
{
    type Node = G::NodeId;
    type Cost = C;

    #[inline]
    fn successors(&self, node: Self::Node, out: &mut Vec<(Self::Node, C)>) {
        for e in self.graph.edges(node) {
            // Edges leaving `node` have it as source (petgraph's contract for `edges`); a
            // self-loop stays a self-loop.
            let m = if e.source() == node {
                e.target()
            } else {
                e.source()
            };
            out.push((m, self.cost.cost_of(e)));
        }
    }

    fn edge_cost(&self, from: Self::Node, to: Self::Node) -> Option<C> {
        let mut best: Option<C> = None;
        for e in self.graph.edges(from) {
            let m = if e.source() == from {
                e.target()
            } else {
                e.source()
            };
            if m == to {
                let c = self.cost.cost_of(e);
                if best.is_none_or(|b| c < b) {
                    best = Some(c);
                }
            }
        }
        best
    }

    fn is_valid_node(&self, node: Self::Node) -> bool {
        self.graph.to_index(node) < self.graph.node_bound()
    }
}

impl<G, F, C> DenseSpace for PetgraphSpace<G, F, C>
where
    G: IntoEdges + NodeIndexable,
    G::NodeId: Eq + Hash + Debug,
    F: EdgeCost<G::EdgeRef, C>,
    C: Cost,
{
    #[inline]
    fn node_bound(&self) -> usize {
        self.graph.node_bound()
    }
    #[inline(always)]
    fn index(&self, node: Self::Node) -> usize {
        self.graph.to_index(node)
    }
    #[inline(always)]
    fn node(&self, index: usize) -> Self::Node {
        self.graph.from_index(index)
    }
}

impl<G, F, C> Predecessors for PetgraphSpace<G, F, C>
where
    G: IntoEdgesDirected + NodeIndexable,
    G::NodeId: Eq + Hash + Debug,
    F: EdgeCost<G::EdgeRef, C>,
    C: Cost,
{
    /// Edges entering `node` (for undirected graphs: all edges at `node`).
    fn predecessors(&self, node: Self::Node, out: &mut Vec<(Self::Node, C)>) {
        for e in self.graph.edges_directed(node, Direction::Incoming) {
            out.push((other_end(&e, node), self.cost.cost_of(e)));
        }
    }
}
