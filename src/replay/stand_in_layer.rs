//! STAND-IN for the FA* obstacle-level layer (being written in `grid-maps/src/layers/`):
//! every free cell with an obstacle among its 8 neighbours costs +0.5 to enter. It exists
//! only so DFA* can be replayed before the real layer lands; swap it out by passing the real
//! layer to [`run_with_layer`](super::run_with_layer).

use super::layer::CostLayer;
use adfa_grid_maps::{Cell, GridMap};

/// Extra cost of entering a cell next to an obstacle.
pub const NEAR_OBSTACLE_COST: f64 = 0.5;

/// The stand-in layer: `+0.5` for cells within one (Chebyshev) cell of an obstacle inside
/// the map; the map's outer edge does not count as an obstacle.
#[derive(Clone, Debug, Default)]
pub struct NearObstacleStandIn {
    extra: Vec<f64>,
}

impl NearObstacleStandIn {
    /// The layer computed for `grid`.
    pub fn new(grid: &GridMap) -> Self {
        let mut l = NearObstacleStandIn::default();
        l.rebuild(grid);
        l
    }

    fn value(grid: &GridMap, cell: Cell) -> f64 {
        let (x, y) = grid.xy(cell);
        let (x, y) = (i64::from(x), i64::from(y));
        for dy in -1..=1 {
            for dx in -1..=1 {
                let inside = grid.cell(x + dx, y + dy).is_some();
                if (dx, dy) != (0, 0) && inside && !grid.is_free_xy(x + dx, y + dy) {
                    return NEAR_OBSTACLE_COST;
                }
            }
        }
        0.0
    }
}

impl CostLayer for NearObstacleStandIn {
    fn rebuild(&mut self, grid: &GridMap) {
        self.extra.clear();
        self.extra.resize(grid.padded_len(), 0.0);
        for c in grid.cells() {
            self.extra[c.index()] = Self::value(grid, c);
        }
    }

    fn refresh(&mut self, grid: &GridMap, changed: &[Cell], out: &mut Vec<Cell>) {
        if self.extra.len() != grid.padded_len() {
            self.rebuild(grid);
            out.extend(grid.cells());
            return;
        }
        for &c in changed {
            let (x, y) = grid.xy(c);
            for dy in -1..=1 {
                for dx in -1..=1 {
                    let Some(n) = grid.cell(i64::from(x) + dx, i64::from(y) + dy) else {
                        continue;
                    };
                    let v = Self::value(grid, n);
                    if v != self.extra[n.index()] {
                        self.extra[n.index()] = v;
                        out.push(n);
                    }
                }
            }
        }
    }

    #[inline]
    fn entry_cost(&self, cell: Cell) -> Option<f64> {
        Some(self.extra.get(cell.index()).copied().unwrap_or(0.0))
    }
}
