//! [`LatticePlannerSpace`]: the lattice the exact body models search, carrying the planner's
//! lazy cost-to-go so that the replanners' heuristic factory can hand it out.

use super::layer::LayerCosts;
use adfa_footprint::{
    LatticeCostToGo, LatticeEuclidean, LatticeHeuristic, LatticePose, LatticeSpace, OnCell,
};
use adfa_grid_maps::Cell;
use adfa_search_core::{
    DenseSpace, Heuristic, HeuristicFactory, Layered, Predecessors, SearchSpace,
};

/// The lattice of an exact [`BodyModel`](super::BodyModel) under the planner's cost layer.
pub type LayeredLattice<'a> = Layered<LatticeSpace<'a, f64>, OnCell<LayerCosts<'a>>>;

/// The space the exact body models search: [`LayeredLattice`] (every search method forwards
/// to it, or straight to the lattice when the layer adds nothing), with the planner's lazy
/// 2D cost-to-go ([`LatticeCostToGo`]) when it uses one.
#[derive(Copy, Clone)]
pub struct LatticePlannerSpace<'a> {
    layered: LayeredLattice<'a>,
    /// Whether the layer has costs (else the lattice is searched without it: the same
    /// edges and costs, without an entry lookup per successor).
    costs: bool,
    ctg: Option<&'a LatticeCostToGo<f64>>,
    goal: Cell,
    start: Cell,
}

impl core::fmt::Debug for LatticePlannerSpace<'_> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("LatticePlannerSpace")
            .field("cost_to_go", &self.ctg.is_some())
            .finish_non_exhaustive()
    }
}

impl<'a> LatticePlannerSpace<'a> {
    /// The space; `costs`: whether the layer adds costs (it then blocks nothing either);
    /// `ctg` (for the searches toward `goal`, started at `start`) or none.
    pub(crate) fn new(
        layered: LayeredLattice<'a>,
        costs: bool,
        ctg: Option<&'a LatticeCostToGo<f64>>,
        goal: Cell,
        start: Cell,
    ) -> Self {
        LatticePlannerSpace {
            layered,
            costs,
            ctg,
            goal,
            start,
        }
    }

    /// The layered lattice (for fresh searches and checks; the space itself searches the
    /// same edges at the same costs, faster when the layer adds nothing).
    pub fn layered(&self) -> &LayeredLattice<'a> {
        &self.layered
    }

    /// Whether the layer adds costs (the "F" algorithms).
    pub fn has_costs(&self) -> bool {
        self.costs
    }

    /// The lattice under the layer.
    pub fn lattice(&self) -> &LatticeSpace<'a, f64> {
        &self.layered.inner
    }
}

/// Forwards `$call` to the layered lattice, or to the lattice alone when the layer adds
/// nothing.
macro_rules! forward {
    ($self:ident.$f:ident($($a:expr),*)) => {
        if $self.costs {
            $self.layered.$f($($a),*)
        } else {
            $self.layered.inner.$f($($a),*)
        }
    };
}

impl SearchSpace for LatticePlannerSpace<'_> {
    type Node = LatticePose;
    type Cost = f64;
    #[inline(always)]
    fn successors(&self, node: LatticePose, out: &mut Vec<(LatticePose, f64)>) {
        forward!(self.successors(node, out))
    }
    #[inline(always)]
    fn successors_padded(&self, node: LatticePose, out: &mut Vec<(LatticePose, f64)>) {
        forward!(self.successors_padded(node, out))
    }
    #[inline]
    fn edge_cost(&self, from: LatticePose, to: LatticePose) -> Option<f64> {
        forward!(self.edge_cost(from, to))
    }
    #[inline(always)]
    fn is_valid_node(&self, node: LatticePose) -> bool {
        forward!(self.is_valid_node(node))
    }
}

impl DenseSpace for LatticePlannerSpace<'_> {
    #[inline(always)]
    fn node_bound(&self) -> usize {
        self.layered.inner.node_bound()
    }
    #[inline(always)]
    fn index(&self, node: LatticePose) -> usize {
        self.layered.inner.index(node)
    }
    #[inline(always)]
    fn node(&self, index: usize) -> LatticePose {
        self.layered.inner.node(index)
    }
    #[inline(always)]
    fn prefetch_successors(&self, index: usize, slot: &mut dyn FnMut(usize)) {
        forward!(self.prefetch_successors(index, slot))
    }
}

impl Predecessors for LatticePlannerSpace<'_> {
    #[inline(always)]
    fn predecessors(&self, node: LatticePose, out: &mut Vec<(LatticePose, f64)>) {
        forward!(self.predecessors(node, out))
    }
}

/// The heuristic of one search: the cost-to-go toward the goal, or the Euclidean. One per
/// search, on the stack: boxing the large variant would allocate per search instead.
#[allow(clippy::large_enum_variant)]
pub(crate) enum PoseHeuristic<'s, 'a> {
    CostToGo(LatticeHeuristic<'s, 'a, f64, LayerCosts<'a>>),
    Euclidean(LatticeEuclidean<f64>),
}

impl Heuristic<LatticePose, f64> for PoseHeuristic<'_, '_> {
    #[inline(always)]
    fn estimate(&self, node: LatticePose) -> f64 {
        match self {
            PoseHeuristic::CostToGo(h) => h.estimate(node),
            PoseHeuristic::Euclidean(h) => h.estimate(node),
        }
    }
    #[inline(always)]
    fn prefetch_around(&self, node: LatticePose) {
        if let PoseHeuristic::CostToGo(h) = self {
            h.prefetch_around(node);
        }
    }
}

/// The exact models' heuristic factory: toward the goal, the space's cost-to-go when it has
/// one (the maximum of the Euclidean and the 2D cost-to-go: admissible and consistent, see
/// [`LatticeCostToGo`]); otherwise, and toward any other node (D* Lite and AD* search
/// backward, toward the robot), the lattice's Euclidean distance (symmetric).
#[derive(Copy, Clone, Debug, Default)]
pub(crate) struct PoseHeuristics;

impl<'a> HeuristicFactory<LatticePlannerSpace<'a>> for PoseHeuristics {
    type Heuristic<'s>
        = PoseHeuristic<'s, 'a>
    where
        LatticePlannerSpace<'a>: 's;
    #[inline]
    fn toward<'s>(
        &self,
        space: &'s LatticePlannerSpace<'a>,
        target: LatticePose,
    ) -> PoseHeuristic<'s, 'a> {
        let lattice = &space.layered.inner;
        match space.ctg {
            Some(ctg) if target.cell == space.goal => PoseHeuristic::CostToGo(ctg.heuristic(
                lattice,
                space.layered.layer.0,
                target.cell,
                space.start,
            )),
            _ => PoseHeuristic::Euclidean(lattice.euclidean(target.cell)),
        }
    }
}
