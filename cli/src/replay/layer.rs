//! Pluggable cost layers for DFA* in the replay: the world keeps one up to date while
//! obstacles come and go, and the DFA* agent searches `Layered<GridSpace, LayerRef<L>>`.

use adfa_grid_maps::{Cell, GridMap};
use adfa_search_core::NodeCost;

/// A per-cell entry cost derived from the grid (the paper's FA* obstacle level, or a
/// stand-in), kept up to date incrementally.
pub trait CostLayer {
    /// Recomputes the whole layer for `grid`.
    fn rebuild(&mut self, grid: &GridMap);

    /// Brings the layer up to date after the cells in `changed` flipped between free and
    /// blocked on `grid`, appending every cell whose entry cost changed to `out`.
    fn refresh(&mut self, grid: &GridMap, changed: &[Cell], out: &mut Vec<Cell>);

    /// The extra cost of entering `cell` (`None`: impassable).
    fn entry_cost(&self, cell: Cell) -> Option<f64>;
}

/// A borrowed [`CostLayer`] as a search-core [`NodeCost`], for
/// [`Layered`](adfa_search_core::Layered).
#[derive(Debug)]
pub struct LayerRef<'a, L>(pub &'a L);

impl<L> Clone for LayerRef<'_, L> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<L> Copy for LayerRef<'_, L> {}

impl<L: CostLayer> NodeCost<Cell, f64> for LayerRef<'_, L> {
    #[inline]
    fn entry_cost(&self, node: Cell) -> Option<f64> {
        self.0.entry_cost(node)
    }
}

/// The empty layer: worlds of agents that search the plain grid keep none.
#[derive(Copy, Clone, Debug, Default)]
pub(crate) struct NoLayer;

impl CostLayer for NoLayer {
    fn rebuild(&mut self, _grid: &GridMap) {}
    fn refresh(&mut self, _grid: &GridMap, _changed: &[Cell], _out: &mut Vec<Cell>) {}
    fn entry_cost(&self, _cell: Cell) -> Option<f64> {
        Some(0.0)
    }
}
