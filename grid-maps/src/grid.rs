//! The occupancy grid: a rectangle of free and blocked cells.

use crate::error::GridError;

/// Largest number of cells (including the one-cell border the grid keeps internally) a
/// [`GridMap`] may hold. Cell ids are `u32`, so this is the hard limit of the representation.
pub const MAX_PADDED_CELLS: u64 = u32::MAX as u64;

/// Opaque id of a grid cell.
///
/// Ids index the grid's internal storage, which surrounds the map with a one-cell blocked
/// border so neighbour lookups need no bounds checks. Convert with [`GridMap::cell`] and
/// [`GridMap::xy`]; ids of one grid are meaningless for a grid of another width.
#[derive(Copy, Clone, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Cell(pub(crate) u32);

impl Cell {
    /// The raw index of this cell in the grid's padded storage (`0..GridMap::padded_len()`).
    #[inline]
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// Rebuilds a cell from a raw padded index; the caller guarantees it came from
    /// [`Cell::index`] of the same grid.
    #[inline]
    pub fn from_index(index: usize) -> Self {
        Cell(index as u32)
    }
}

/// An occupancy grid of `width × height` cells, each free or blocked.
///
/// (0, 0) is the top-left cell, `x` is the column and `y` the row (the Moving AI convention).
///
/// Memory: one byte per cell, plus a one-cell border.
///
/// ```
/// use adfa_grid_maps::GridMap;
/// let mut grid = GridMap::new(4, 3).unwrap();
/// grid.set_free(1, 1, false).unwrap();
/// assert!(!grid.is_free_xy(1, 1));
/// assert!(grid.is_free_xy(0, 0));
/// assert!(!grid.is_free_xy(-1, 0)); // outside the map is blocked
/// let c = grid.cell(3, 2).unwrap();
/// assert_eq!(grid.xy(c), (3, 2));
/// ```
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct GridMap {
    width: u32,
    height: u32,
    stride: usize,
    free: Vec<bool>,
}

impl GridMap {
    /// A grid of `width × height` free cells.
    ///
    /// # Errors
    /// [`GridError::EmptyGrid`] when a side is zero, [`GridError::TooLarge`] when the grid does
    /// not fit the `u32` cell ids.
    pub fn new(width: u32, height: u32) -> Result<Self, GridError> {
        Self::filled(width, height, true)
    }

    /// A grid of `width × height` cells, all free (`free = true`) or all blocked.
    ///
    /// # Errors
    /// As [`GridMap::new`].
    pub fn filled(width: u32, height: u32, free: bool) -> Result<Self, GridError> {
        let padded = Self::check_size(width, height)?;
        let stride = width as usize + 2;
        let mut cells = vec![false; padded];
        if free {
            for y in 0..height as usize {
                let row = (y + 1) * stride + 1;
                cells[row..row + width as usize].fill(true);
            }
        }
        Ok(GridMap {
            width,
            height,
            stride,
            free: cells,
        })
    }

    /// Checks that a grid of this size can be represented and returns its padded cell count.
    ///
    /// # Errors
    /// As [`GridMap::new`].
    pub fn check_size(width: u32, height: u32) -> Result<usize, GridError> {
        if width == 0 || height == 0 {
            return Err(GridError::EmptyGrid { width, height });
        }
        let padded = (u64::from(width) + 2) * (u64::from(height) + 2);
        if padded > MAX_PADDED_CELLS {
            return Err(GridError::TooLarge {
                width,
                height,
                max_cells: MAX_PADDED_CELLS,
            });
        }
        Ok(padded as usize)
    }

    /// Number of columns.
    #[inline]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Number of rows.
    #[inline]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Distance in ids between vertically adjacent cells (`width + 2`).
    #[inline]
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// Size of the padded storage: every [`Cell::index`] is below it.
    #[inline]
    pub fn padded_len(&self) -> usize {
        self.free.len()
    }

    /// The cell at column `x`, row `y`, or `None` outside the map.
    #[inline]
    pub fn cell(&self, x: i64, y: i64) -> Option<Cell> {
        if x < 0 || y < 0 || x >= i64::from(self.width) || y >= i64::from(self.height) {
            return None;
        }
        Some(Cell(
            ((y as usize + 1) * self.stride + x as usize + 1) as u32,
        ))
    }

    /// Column and row of a cell.
    #[inline]
    pub fn xy(&self, cell: Cell) -> (u32, u32) {
        let i = cell.0 as usize;
        ((i % self.stride - 1) as u32, (i / self.stride - 1) as u32)
    }

    /// Whether `cell` is an id of a map cell of this grid (not a border id, not out of range).
    #[inline]
    pub fn contains(&self, cell: Cell) -> bool {
        let (i, w) = (cell.index(), self.stride);
        i < self.free.len() && {
            let (x, y) = (i % w, i / w);
            x >= 1 && y >= 1 && x <= self.width as usize && y <= self.height as usize
        }
    }

    /// Whether a cell is free. Border ids (never returned by [`GridMap::cell`]) read as blocked.
    #[inline]
    pub fn is_free(&self, cell: Cell) -> bool {
        self.free[cell.0 as usize]
    }

    /// Whether the cell at `(x, y)` is free; anything outside the map is blocked.
    #[inline]
    pub fn is_free_xy(&self, x: i64, y: i64) -> bool {
        self.cell(x, y).is_some_and(|c| self.is_free(c))
    }

    /// Marks a cell free or blocked.
    #[inline]
    pub fn set(&mut self, cell: Cell, free: bool) {
        let (x, y) = self.xy(cell);
        debug_assert!(x < self.width && y < self.height);
        self.free[cell.0 as usize] = free;
    }

    /// Marks the cell at `(x, y)` free or blocked.
    ///
    /// # Errors
    /// [`GridError::OutOfBounds`] outside the map.
    pub fn set_free(&mut self, x: i64, y: i64, free: bool) -> Result<(), GridError> {
        let cell = self.cell(x, y).ok_or(GridError::OutOfBounds {
            x,
            y,
            width: self.width,
            height: self.height,
        })?;
        self.free[cell.0 as usize] = free;
        Ok(())
    }

    /// The padded free/blocked array, indexed by [`Cell::index`] (border cells are `false`).
    #[inline]
    pub fn raw(&self) -> &[bool] {
        &self.free
    }

    /// Iterates over every cell of the map (free or not), row by row.
    pub fn cells(&self) -> impl Iterator<Item = Cell> + '_ {
        (0..self.height as usize).flat_map(move |y| {
            let row = (y + 1) * self.stride + 1;
            (row..row + self.width as usize).map(|i| Cell(i as u32))
        })
    }

    /// Number of free cells.
    pub fn free_count(&self) -> usize {
        self.free.iter().filter(|&&f| f).count()
    }

    /// Resolves a user-supplied coordinate to a free cell.
    ///
    /// # Errors
    /// [`GridError::OutOfBounds`] outside the map, [`GridError::Blocked`] on an obstacle.
    pub fn free_cell(&self, x: i64, y: i64) -> Result<Cell, GridError> {
        let cell = self.cell(x, y).ok_or(GridError::OutOfBounds {
            x,
            y,
            width: self.width,
            height: self.height,
        })?;
        if !self.is_free(cell) {
            return Err(GridError::Blocked { x, y });
        }
        Ok(cell)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn border_is_blocked_and_ids_round_trip() {
        let g = GridMap::new(3, 2).unwrap();
        assert_eq!(g.free_count(), 6);
        for c in g.cells() {
            let (x, y) = g.xy(c);
            assert_eq!(g.cell(i64::from(x), i64::from(y)), Some(c));
        }
        assert!(g.cell(3, 0).is_none());
        assert!(g.cell(0, 2).is_none());
        assert!(!g.is_free_xy(-1, -1));
    }

    #[test]
    fn size_errors() {
        assert!(matches!(
            GridMap::new(0, 5),
            Err(GridError::EmptyGrid { .. })
        ));
        assert!(matches!(
            GridMap::new(u32::MAX, 2),
            Err(GridError::TooLarge { .. })
        ));
        assert!(matches!(
            GridMap::new(70_000, 70_000),
            Err(GridError::TooLarge { .. })
        ));
    }

    #[test]
    fn free_cell_errors() {
        let mut g = GridMap::new(3, 3).unwrap();
        g.set_free(1, 1, false).unwrap();
        assert!(matches!(g.free_cell(1, 1), Err(GridError::Blocked { .. })));
        assert!(matches!(
            g.free_cell(5, 1),
            Err(GridError::OutOfBounds { .. })
        ));
        assert!(g.free_cell(0, 1).is_ok());
    }
}
