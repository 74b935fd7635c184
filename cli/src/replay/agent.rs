//! The replanners as replay agents: each runs on its own space over the world (plain grid,
//! or grid plus cost layer for DFA*) and can be checked against a fresh search there.

use super::layer::{CostLayer, LayerRef};
use super::world::World;
use adfa_grid_maps::{Cell, Connectivity, GridSpace, MoveCosts, Octile};
use adfa_search_core::{
    Engine, HeuristicFactory, Layered, NodeCost, ReplanError, ReplanOutcome, Replanner,
    SearchError, SearchParams, Target, path_cost,
};

/// The octile heuristic toward a cell, for grid spaces with or without a cost layer (entry
/// costs are non-negative, so it stays admissible and consistent).
#[derive(Copy, Clone, Debug, Default)]
pub struct OctileTo;

impl<'g> HeuristicFactory<GridSpace<'g, f64>> for OctileTo {
    type Heuristic<'s>
        = Octile<f64>
    where
        'g: 's;
    fn toward<'s>(&self, space: &'s GridSpace<'g, f64>, target: Cell) -> Octile<f64> {
        Octile::new(space, target)
    }
}

impl<'g, L: NodeCost<Cell, f64>> HeuristicFactory<Layered<GridSpace<'g, f64>, L>> for OctileTo {
    type Heuristic<'s>
        = Octile<f64>
    where
        Layered<GridSpace<'g, f64>, L>: 's;
    fn toward<'s>(&self, space: &'s Layered<GridSpace<'g, f64>, L>, target: Cell) -> Octile<f64> {
        Octile::new(&space.inner, target)
    }
}

/// A replanner placed in the world.
pub(crate) trait Agent<L> {
    fn plan(
        &mut self,
        w: &World<L>,
        start: Cell,
        goal: Cell,
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError>;
    fn update(
        &mut self,
        w: &World<L>,
        robot: Cell,
        changed: &[Cell],
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError>;
    fn path(&self) -> &[Cell];
    /// The current path's cost on the agent's space, `None` if it is broken there.
    fn path_cost(&self, w: &World<L>) -> Option<f64>;
    /// A fresh A* from `from` to `goal` on the agent's space: optimal cost and expansions.
    fn fresh(
        &mut self,
        w: &World<L>,
        from: Cell,
        goal: Cell,
    ) -> Result<(Option<f64>, u64), SearchError>;
}

/// An agent on the plain grid.
pub(crate) struct OnGrid<R> {
    pub replanner: R,
    pub connectivity: Connectivity,
    pub oracle: Engine<Cell, f64>,
    pub scratch: Vec<Cell>,
}

impl<R> OnGrid<R> {
    pub fn new(replanner: R, connectivity: Connectivity) -> Self {
        OnGrid {
            replanner,
            connectivity,
            oracle: Engine::new(),
            scratch: Vec::new(),
        }
    }

    fn space<'a, L>(&self, w: &'a World<L>) -> GridSpace<'a, f64> {
        GridSpace::new(&w.grid, self.connectivity, MoveCosts::unit())
    }
}

impl<L, R> Agent<L> for OnGrid<R>
where
    L: CostLayer,
    R: for<'a> Replanner<GridSpace<'a, f64>>,
{
    fn plan(
        &mut self,
        w: &World<L>,
        start: Cell,
        goal: Cell,
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError> {
        let space = self.space(w);
        self.replanner.plan(&space, start, goal)
    }

    fn update(
        &mut self,
        w: &World<L>,
        robot: Cell,
        changed: &[Cell],
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError> {
        let space = self.space(w);
        self.replanner.update(&space, robot, changed)
    }

    fn path(&self) -> &[Cell] {
        self.replanner.path()
    }

    fn path_cost(&self, w: &World<L>) -> Option<f64> {
        path_cost(&self.space(w), self.replanner.path())
    }

    fn fresh(
        &mut self,
        w: &World<L>,
        from: Cell,
        goal: Cell,
    ) -> Result<(Option<f64>, u64), SearchError> {
        let space = GridSpace::new(&w.grid, self.connectivity, MoveCosts::unit());
        let h = Octile::new(&space, goal);
        let o = self.oracle.search_into(
            &space,
            from,
            &Target(goal),
            &h,
            &SearchParams::astar(),
            &mut self.scratch,
            &mut (),
        )?;
        Ok((
            o.status.is_found().then_some(o.cost).flatten(),
            o.stats.expanded,
        ))
    }
}

/// An agent on the grid decorated with the world's cost layer (DFA*).
pub(crate) struct OnLayer<R> {
    pub inner: OnGrid<R>,
}

fn layered<'a, L: CostLayer>(
    w: &'a World<L>,
    connectivity: Connectivity,
) -> Layered<GridSpace<'a, f64>, LayerRef<'a, L>> {
    Layered::new(
        GridSpace::new(&w.grid, connectivity, MoveCosts::unit()),
        LayerRef(&w.layer),
    )
}

impl<L, R> Agent<L> for OnLayer<R>
where
    L: CostLayer + 'static,
    R: for<'a> Replanner<Layered<GridSpace<'a, f64>, LayerRef<'a, L>>>,
{
    fn plan(
        &mut self,
        w: &World<L>,
        start: Cell,
        goal: Cell,
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError> {
        let space = layered(w, self.inner.connectivity);
        self.inner.replanner.plan(&space, start, goal)
    }

    fn update(
        &mut self,
        w: &World<L>,
        robot: Cell,
        changed: &[Cell],
    ) -> Result<ReplanOutcome<Cell, f64>, ReplanError> {
        let space = layered(w, self.inner.connectivity);
        self.inner.replanner.update(&space, robot, changed)
    }

    fn path(&self) -> &[Cell] {
        self.inner.replanner.path()
    }

    fn path_cost(&self, w: &World<L>) -> Option<f64> {
        path_cost(
            &layered(w, self.inner.connectivity),
            self.inner.replanner.path(),
        )
    }

    fn fresh(
        &mut self,
        w: &World<L>,
        from: Cell,
        goal: Cell,
    ) -> Result<(Option<f64>, u64), SearchError> {
        let space = layered(w, self.inner.connectivity);
        let h = Octile::new(&space.inner, goal);
        let o = self.inner.oracle.search_into(
            &space,
            from,
            &Target(goal),
            &h,
            &SearchParams::astar(),
            &mut self.inner.scratch,
            &mut (),
        )?;
        Ok((
            o.status.is_found().then_some(o.cost).flatten(),
            o.stats.expanded,
        ))
    }
}
