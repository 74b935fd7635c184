//! Cost layers: per-cell entry costs that decorate any grid space (FA*'s obstacle level).
//!
//! Every layer implements [`NodeCost<Cell, C>`](adfa_search_core::NodeCost) for `C = f64` (unit
//! costs) and `C = u32` (the paper's 10/14 units), so it composes with
//! [`Layered`](adfa_search_core::Layered) over [`GridSpace`](crate::GridSpace) or any other space
//! whose nodes are [`Cell`]s, and layers stack (`Layered<Layered<S, A>, B>`).
//!
//! - [`DistanceField`]: the Euclidean distance transform (O(cells), Felzenszwalb–Huttenlocher),
//!   from cell centres to the nearest obstacle cell.
//! - [`Dilation`]: cells whose centre is closer than a radius to an obstacle are impassable.
//! - [`ObstacleLevel`]: the paper's obstacle level F (eq. 6) on `k` rings beyond the dilation.
//! - [`Inflation`]: Nav2-style exponential decay from the inscribed to an inflation radius.
//!
//! All layers keep a capped distance field and update incrementally through [`CellLayer`]:
//! after cells change, only the region within the layer's reach of a changed cell is
//! recomputed, and the cells whose entry cost changed are reported (replanners re-check
//! paths through them).
//!
//! **Corner cutting.** [`Layered`](adfa_search_core::Layered) removes impassable cells but the
//! inner [`GridSpace`](crate::GridSpace) applies its no-corner-cutting rule to the *map's*
//! obstacles only. To forbid diagonal moves past the corners of dilated cells too, run the
//! space on the dilated map ([`Dilation::dilated_map`], [`ObstacleLevel::dilated_map`]) and put
//! the layer on top:
//!
//! ```
//! use adfa_grid_maps::{GridMap, GridSpace, Octile};
//! use adfa_grid_maps::layers::ObstacleLevel;
//! use adfa_search_core::{astar, Layered};
//! let mut grid = GridMap::new(12, 9).unwrap();
//! for y in 0..5 { grid.set_free(6, y, false).unwrap(); }
//! let level = ObstacleLevel::<f64>::unit(&grid, 1.0).unwrap(); // radius 1 cell, F0 1.5, F1 0.5
//! let dilated = level.dilated_map(&grid);
//! let space = Layered::new(GridSpace::eight(&dilated), &level);
//! let (s, g) = (grid.cell(1, 1).unwrap(), grid.cell(10, 1).unwrap());
//! let path = astar(&space, s, g, Octile::new(&space.inner, g)).unwrap().path.unwrap();
//! assert!(path.nodes.iter().all(|&c| !level.is_dilated(c)));
//! assert!(path.nodes.iter().all(|&c| grid.xy(c).1 != 7)); // row 7 borders the map edge: F0
//! ```

pub mod dilation;
pub mod distance;
pub mod inflation;
pub mod level;

pub use dilation::Dilation;
pub use distance::{Boundary, DistanceField, min_clearance};
pub use inflation::{Inflation, InflationParams};
pub use level::{LevelKind, LevelParams, ObstacleLevel, RingDecay};

use crate::{Cell, CellChange, GridMap};
use thiserror::Error;

/// Invalid layer parameters or a layer used with the wrong grid.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum LayerError {
    /// A parameter that is NaN, negative or otherwise out of range.
    #[error("invalid {name}: {value}")]
    InvalidParameter {
        /// Which parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A cost that the layer's cost type cannot represent.
    #[error("{name} = {value} cannot be represented in the layer's cost type")]
    UnrepresentableCost {
        /// Which cost.
        name: &'static str,
        /// The value.
        value: f64,
    },
    /// The grid is not the one the layer was built for.
    #[error("layer built for a {}x{} grid, given a {}x{} grid", expected.0, expected.1, found.0, found.1)]
    SizeMismatch {
        /// Size the layer was built for.
        expected: (u32, u32),
        /// Size of the grid given.
        found: (u32, u32),
    },
}

/// An inclusive rectangle of map cells.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub struct CellRect {
    /// First column.
    pub x0: u32,
    /// First row.
    pub y0: u32,
    /// Last column (inclusive).
    pub x1: u32,
    /// Last row (inclusive).
    pub y1: u32,
}

impl CellRect {
    /// The rectangle `[x0, x1] × [y0, y1]`.
    pub fn new(x0: u32, y0: u32, x1: u32, y1: u32) -> Self {
        CellRect { x0, y0, x1, y1 }
    }

    /// Number of cells.
    pub fn area(&self) -> u64 {
        (u64::from(self.x1) - u64::from(self.x0) + 1)
            * (u64::from(self.y1) - u64::from(self.y0) + 1)
    }

    /// Whether `(x, y)` lies inside.
    pub fn contains(&self, x: u32, y: u32) -> bool {
        (self.x0..=self.x1).contains(&x) && (self.y0..=self.y1).contains(&y)
    }

    /// Grown by `by` cells on every side, clipped to a `width × height` map.
    pub fn grown(&self, by: u32, width: u32, height: u32) -> Self {
        CellRect {
            x0: self.x0.saturating_sub(by),
            y0: self.y0.saturating_sub(by),
            x1: self.x1.saturating_add(by).min(width - 1),
            y1: self.y1.saturating_add(by).min(height - 1),
        }
    }

    /// Whether the two overlap or share an edge.
    pub fn touches(&self, o: &CellRect) -> bool {
        u64::from(self.x0) <= u64::from(o.x1) + 1
            && u64::from(o.x0) <= u64::from(self.x1) + 1
            && u64::from(self.y0) <= u64::from(o.y1) + 1
            && u64::from(o.y0) <= u64::from(self.y1) + 1
    }

    /// Merges overlapping or edge-adjacent rectangles in place until none touch (quadratic
    /// in their number, which is small: one per cluster of changes).
    ///
    /// ```
    /// use adfa_grid_maps::CellRect;
    /// let mut rects = vec![CellRect::new(0, 0, 1, 1), CellRect::new(5, 5, 6, 6), CellRect::new(2, 0, 3, 1)];
    /// CellRect::merge_touching(&mut rects);
    /// assert_eq!(rects, vec![CellRect::new(0, 0, 3, 1), CellRect::new(5, 5, 6, 6)]);
    /// ```
    pub fn merge_touching(rects: &mut Vec<CellRect>) {
        let mut merged = true;
        while merged {
            merged = false;
            let mut i = 0;
            while i < rects.len() {
                let mut j = i + 1;
                while j < rects.len() {
                    if rects[i].touches(&rects[j]) {
                        let r = rects.swap_remove(j);
                        rects[i] = rects[i].union(&r);
                        merged = true;
                    } else {
                        j += 1;
                    }
                }
                i += 1;
            }
        }
    }

    /// The bounding rectangle of both.
    pub fn union(&self, o: &CellRect) -> Self {
        CellRect {
            x0: self.x0.min(o.x0),
            y0: self.y0.min(o.y0),
            x1: self.x1.max(o.x1),
            y1: self.y1.max(o.y1),
        }
    }

    /// The cells inside, row by row.
    pub fn cells<'g>(&self, grid: &'g GridMap) -> impl Iterator<Item = Cell> + 'g {
        let r = *self;
        (r.y0..=r.y1).flat_map(move |y| (r.x0..=r.x1).filter_map(move |x| grid.cell(x, y)))
    }
}

/// What an incremental layer update did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct LayerUpdate {
    /// The rectangles whose entry costs were recomputed.
    pub regions: Vec<CellRect>,
    /// The cells whose entry cost (or passability) changed, in no particular order.
    pub changed: Vec<Cell>,
}

impl LayerUpdate {
    /// Number of cells recomputed.
    pub fn recomputed(&self) -> u64 {
        self.regions.iter().map(|r| r.area()).sum()
    }
}

/// A layer that follows map changes incrementally.
pub trait CellLayer {
    /// Cells (per axis) beyond which a changed cell cannot affect this layer's costs.
    fn reach(&self) -> u32;

    /// Brings the layer up to date after `changes` (as returned by
    /// [`ChangeSet::apply`](crate::ChangeSet::apply)) were applied to `grid`.
    ///
    /// # Errors
    /// [`LayerError::SizeMismatch`] when `grid` is not the grid the layer was built for.
    fn update(&mut self, grid: &GridMap, changes: &[CellChange])
    -> Result<LayerUpdate, LayerError>;
}

/// A layer computed region by region from a [`DistanceField`] (dilation, inflation): it
/// reaches as far as the field, and its update is the field's, then a recomputation of every
/// region the field reports.
pub(crate) trait FieldLayer {
    /// The field the layer is computed from.
    fn field(&self) -> &DistanceField;

    /// The same, to update.
    fn field_mut(&mut self) -> &mut DistanceField;

    /// Recomputes the costs in `region`, appending the cells whose cost changed.
    fn recompute_region(&mut self, grid: &GridMap, region: CellRect, changed: &mut Vec<Cell>);
}

impl<L: FieldLayer> CellLayer for L {
    fn reach(&self) -> u32 {
        self.field().reach() as u32
    }

    fn update(
        &mut self,
        grid: &GridMap,
        changes: &[CellChange],
    ) -> Result<LayerUpdate, LayerError> {
        let regions = self.field_mut().update(grid, changes)?;
        let mut changed = Vec::new();
        for r in &regions {
            self.recompute_region(grid, *r, &mut changed);
        }
        Ok(LayerUpdate { regions, changed })
    }
}

/// Shared storage of coded layers: one byte per cell indexing a cost table.

#[derive(Clone, Debug)]
pub(crate) struct Codes<C> {
    pub codes: Vec<u8>,
    pub table: Box<[Option<C>; 256]>,
}

impl<C: Copy> Codes<C> {
    #[inline(always)]
    pub fn cost(&self, cell: Cell) -> Option<C> {
        // Border ids read as impassable through their code (set at build).
        self.table[self.codes[cell.index()] as usize]
    }
}

pub(crate) fn check_param(name: &'static str, value: f64) -> Result<f64, LayerError> {
    if value.is_nan() || value < 0.0 || value.is_infinite() {
        Err(LayerError::InvalidParameter { name, value })
    } else {
        Ok(value)
    }
}
