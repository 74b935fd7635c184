//! [`Dilation`]: obstacles grown by a radius (the robot's inscribed radius).

use super::{Boundary, CellRect, DistanceField, FieldLayer, LayerError, check_param};

use crate::{Cell, GridMap};
use adfa_search_core::{Cost, NodeCost};

/// Cells whose centre is closer than `radius` (in cells) to an obstacle cell are impassable;
/// every other free cell costs nothing extra.
///
/// Distances are measured to the nearest point of an obstacle cell (see [`DistanceField`]),
/// so a disc of the given radius around the centre of a passable cell touches no obstacle's
/// interior. Radius 1 grows obstacles by exactly one ring (its 8 neighbours).
///
/// ```
/// use adfa_grid_maps::GridMap;
/// use adfa_grid_maps::layers::{Boundary, Dilation};
/// let mut grid = GridMap::new(9, 9).unwrap();
/// grid.set_free(4, 4, false).unwrap();
/// let dil = Dilation::with_boundary(&grid, 1.0, Boundary::Free).unwrap();
/// assert!(dil.is_dilated(grid.cell(5, 5).unwrap()));
/// assert!(!dil.is_dilated(grid.cell(6, 4).unwrap()));
/// assert_eq!(grid.cells().filter(|&c| dil.is_dilated(c)).count(), 8);
/// ```
#[derive(Clone, Debug)]
pub struct Dilation {
    field: DistanceField,
    radius: f64,
    /// Impassable (obstacle, dilated or border), per padded cell.
    blocked: Vec<bool>,
    free: Vec<bool>,
}

impl Dilation {
    /// Dilates the obstacles of `grid` (the map edge counts as an obstacle) by `radius` cells.
    ///
    /// Memory: 6 bytes per padded cell (distance field and two flag arrays).
    ///
    /// # Errors
    /// [`LayerError::InvalidParameter`] for a NaN, negative or infinite radius.
    pub fn new(grid: &GridMap, radius: f64) -> Result<Self, LayerError> {
        Self::with_boundary(grid, radius, Boundary::Obstacle)
    }

    /// As [`Dilation::new`], choosing what the outside of the map counts as.
    ///
    /// # Errors
    /// As [`Dilation::new`].
    pub fn with_boundary(
        grid: &GridMap,
        radius: f64,
        boundary: Boundary,
    ) -> Result<Self, LayerError> {
        let radius = check_param("dilation radius", radius)?;
        let field = DistanceField::capped(grid, boundary, radius)?;
        let mut d = Dilation {
            field,
            radius,
            blocked: vec![true; grid.padded_len()],
            free: grid.raw().to_vec(),
        };
        let full = CellRect::new(0, 0, grid.width() - 1, grid.height() - 1);
        d.recompute(grid, full, &mut Vec::new());
        Ok(d)
    }

    fn recompute(&mut self, grid: &GridMap, r: CellRect, changed: &mut Vec<Cell>) {
        let radius = self.radius as f32;
        for c in r.cells(grid) {
            let i = c.index();
            let b = !grid.is_free(c) || self.field.distance(c) < radius;
            if b != self.blocked[i] {
                changed.push(c);
                self.blocked[i] = b;
            }
            self.free[i] = grid.is_free(c);
        }
    }

    /// The radius in cells.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The distance field (capped at the radius).
    pub fn field(&self) -> &DistanceField {
        &self.field
    }

    /// Whether `cell` is impassable: an obstacle or a dilated cell.
    #[inline(always)]
    pub fn is_blocked(&self, cell: Cell) -> bool {
        self.blocked[cell.index()]
    }

    /// Whether `cell` is free on the map but impassable after dilation.
    #[inline]
    pub fn is_dilated(&self, cell: Cell) -> bool {
        self.blocked[cell.index()] && self.free[cell.index()]
    }

    /// A copy of `grid` with the dilated cells blocked: run a [`GridSpace`](crate::GridSpace)
    /// on it so diagonal moves do not cut the corners of dilated cells either.
    pub fn dilated_map(&self, grid: &GridMap) -> GridMap {
        let mut out = grid.clone();
        for c in grid.cells() {
            if self.blocked[c.index()] {
                out.set(c, false);
            }
        }
        out
    }
}

impl<C: Cost> NodeCost<Cell, C> for Dilation {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<C> {
        (!self.blocked[node.index()]).then(C::zero)
    }
}

impl<C: Cost> NodeCost<Cell, C> for &Dilation {
    #[inline(always)]
    fn entry_cost(&self, node: Cell) -> Option<C> {
        (!self.blocked[node.index()]).then(C::zero)
    }
}

impl FieldLayer for Dilation {
    fn field(&self) -> &DistanceField {
        &self.field
    }

    fn field_mut(&mut self) -> &mut DistanceField {
        &mut self.field
    }

    fn recompute_region(&mut self, grid: &GridMap, region: CellRect, changed: &mut Vec<Cell>) {
        self.recompute(grid, region, changed);
    }
}
