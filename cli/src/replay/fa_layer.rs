//! The paper's FA* obstacle level as DFA*'s replay layer: [`ObstacleLevel`] kept up to date
//! by its own incremental update (only the region within the layer's reach of a changed cell
//! is recomputed).

use super::layer::CostLayer;
use adfa_grid_maps::{Cell, CellChange, CellLayer, GridMap, LevelParams, ObstacleLevel};
use adfa_search_core::NodeCost;

/// DFA*'s layer in the replay: [`ObstacleLevel`] in unit costs.
#[derive(Clone, Debug)]
pub struct FaLayer {
    params: LevelParams,
    level: ObstacleLevel<f64>,
    changes: Vec<CellChange>,
}

impl FaLayer {
    /// The layer for `grid` with `params` (e.g. [`LevelParams::unit`] with the dilation radius
    /// in cells; on point-robot benchmark maps a radius of 0 keeps every start and goal free).
    ///
    /// # Panics
    /// Never for parameters that passed [`FaLayer::check`].
    pub fn new(grid: &GridMap, params: LevelParams) -> Self {
        let level = ObstacleLevel::new(grid, params).expect("parameters checked by FaLayer::check");
        FaLayer {
            params,
            level,
            changes: Vec::new(),
        }
    }

    /// Checks that `params` build a layer (so [`FaLayer::new`] cannot fail).
    ///
    /// # Errors
    /// The layer's own parameter error, as text.
    pub fn check(grid: &GridMap, params: LevelParams) -> Result<(), String> {
        ObstacleLevel::<f64>::new(grid, params)
            .map(|_| ())
            .map_err(|e| e.to_string())
    }

    /// The paper's default parameters in unit costs around a point robot (no dilation).
    pub fn paper_point(grid: &GridMap) -> Self {
        FaLayer::new(grid, LevelParams::unit(0.0))
    }

    /// The wrapped layer.
    pub fn level(&self) -> &ObstacleLevel<f64> {
        &self.level
    }
}

impl CostLayer for FaLayer {
    fn rebuild(&mut self, grid: &GridMap) {
        *self = FaLayer::new(grid, self.params);
    }

    fn refresh(&mut self, grid: &GridMap, changed: &[Cell], out: &mut Vec<Cell>) {
        self.changes.clear();
        self.changes.extend(changed.iter().map(|&c| {
            let (x, y) = grid.xy(c);
            CellChange {
                x,
                y,
                free: grid.is_free(c),
            }
        }));
        match self.level.update(grid, &self.changes) {
            Ok(update) => out.extend(update.changed),
            Err(_) => {
                // A size mismatch cannot happen (same grid); rebuild to stay correct anyway.
                self.rebuild(grid);
                out.extend(grid.cells());
            }
        }
    }

    fn entry_cost(&self, cell: Cell) -> Option<f64> {
        self.level.entry_cost(cell)
    }
}
