//! The planner's cost layer: the layer it was asked for, kept in step with the map.

use adfa_grid_maps::{
    Cell, CellChange, CellLayer, Dilation, GridMap, Inflation, InflationParams, LayerError,
    LayerUpdate, LevelParams, ObstacleLevel,
};
use adfa_search_core::NodeCost;

/// Which cost layer the planner keeps around obstacles. Distances are in cells; the dilation
/// radius of every layer is the planner's body radius (the value given here is replaced).
#[derive(Copy, Clone, PartialEq, Debug)]
pub enum LayerChoice {
    /// No extra cost (obstacles are still dilated by the body radius).
    None,
    /// The paper's obstacle level F (edge cells F0, corner cells F1, over rings beyond the
    /// dilation): [`ObstacleLevel`].
    Level(LevelParams),
    /// Nav2-style inflation, cost falling exponentially beyond the inscribed radius:
    /// [`Inflation`].
    Inflation(InflationParams),
}

impl Default for LayerChoice {
    /// The paper's obstacle level in unit costs (F0 = 1.5, F1 = 0.5, two rings).
    fn default() -> Self {
        LayerChoice::Level(LevelParams::unit(0.0))
    }
}

/// A built layer: one of the grid-maps layers, or none.
#[derive(Clone, Debug)]
pub(crate) enum Layer {
    /// No layer: a point robot on the plain map.
    Nothing,
    /// Obstacles dilated by the body radius, no extra cost.
    Dilation(Dilation),
    /// The paper's obstacle level.
    Level(ObstacleLevel<f64>),
    /// Inflation.
    Inflation(Inflation<f64>),
}

impl Layer {
    /// Builds the layer for `grid` with dilation radius `radius` (cells). `costs` says
    /// whether the layer's costs are searched over; without them only the dilation is kept.
    pub(crate) fn build(
        grid: &GridMap,
        choice: LayerChoice,
        radius: f64,
        costs: bool,
    ) -> Result<Layer, LayerError> {
        Ok(match (choice, costs) {
            (LayerChoice::Level(p), true) => {
                Layer::Level(ObstacleLevel::new(grid, LevelParams { radius, ..p })?)
            }
            (LayerChoice::Inflation(p), true) => Layer::Inflation(Inflation::new(
                grid,
                InflationParams {
                    inscribed: radius,
                    radius: p.radius.max(radius),
                    ..p
                },
            )?),
            _ if radius > 0.0 => Layer::Dilation(Dilation::new(grid, radius)?),
            _ => Layer::Nothing,
        })
    }

    /// Brings the layer up to date after `changes` were applied to `grid`.
    pub(crate) fn update(
        &mut self,
        grid: &GridMap,
        changes: &[CellChange],
    ) -> Result<LayerUpdate, LayerError> {
        match self {
            Layer::Nothing => Ok(LayerUpdate::default()),
            Layer::Dilation(d) => d.update(grid, changes),
            Layer::Level(l) => l.update(grid, changes),
            Layer::Inflation(i) => i.update(grid, changes),
        }
    }

    /// Entry cost of `cell` (`None`: impassable for the body).
    #[inline(always)]
    pub(crate) fn entry(&self, cell: Cell) -> Option<f64> {
        match self {
            Layer::Nothing => Some(0.0),
            Layer::Dilation(d) => d.entry_cost(cell),
            Layer::Level(l) => l.entry_cost(cell),
            Layer::Inflation(i) => i.entry_cost(cell),
        }
    }
}

/// The planner's layer as the searched space sees it: cells within the body's inscribed
/// radius of an obstacle cannot be entered, and (for the "F" algorithms) the others cost
/// the layer's level to enter.
#[derive(Copy, Clone, Debug)]
pub struct LayerCosts<'a> {
    layer: &'a Layer,
}

impl<'a> LayerCosts<'a> {
    pub(crate) fn new(layer: &'a Layer) -> Self {
        LayerCosts { layer }
    }
}

impl NodeCost<Cell, f64> for LayerCosts<'_> {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<f64> {
        self.layer.entry(node)
    }

    #[inline(always)]
    fn costs_nothing(&self) -> bool {
        matches!(self.layer, Layer::Nothing)
    }
}
