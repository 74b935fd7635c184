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
/// Memory: two bytes per cell (free flag and the neighbour mask, see
/// [`GridMap::neighbour_mask`]), plus a one-cell border.
///
/// ```
/// use adfa_grid_maps::GridMap;
/// let mut grid = GridMap::new(4, 3).unwrap();
/// grid.set_free(1, 1, false).unwrap();
/// assert!(!grid.is_free_xy(1, 1));
/// assert!(grid.is_free_xy(0, 0));
/// assert!(!grid.is_free_xy(4, 0)); // outside the map is blocked
/// let c = grid.cell(3, 2).unwrap();
/// assert_eq!(grid.xy(c), (3, 2)); // coordinates are u32 in and out
/// assert_eq!(grid.offset((3, 2), -3, -2), grid.cell(0, 0)); // signed steps
/// assert_eq!(grid.offset((0, 0), -1, 0), None);
/// ```
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct GridMap {
    width: u32,
    height: u32,
    stride: usize,
    free: Vec<bool>,
    /// Per padded cell: which of its eight neighbours are free (see
    /// [`GridMap::neighbour_mask`]). Derived from `free`, kept in step by every setter.
    neighbours: Vec<u8>,
}

/// Bit of each neighbour in a [`GridMap::neighbour_mask`], as (bit, dx, dy).
pub const NEIGHBOUR_BITS: [(u8, i32, i32); 8] = [
    (0, 0, -1),  // north
    (1, 0, 1),   // south
    (2, 1, 0),   // east
    (3, -1, 0),  // west
    (4, 1, -1),  // north-east
    (5, -1, -1), // north-west
    (6, 1, 1),   // south-east
    (7, -1, 1),  // south-west
];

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
        let mut grid = GridMap {
            width,
            height,
            stride,
            free: cells,
            neighbours: vec![0; padded],
        };
        grid.rebuild_neighbours();
        Ok(grid)
    }

    /// Recomputes every neighbour mask from the free flags.
    fn rebuild_neighbours(&mut self) {
        let w = self.stride;
        for y in 1..=self.height as usize {
            for x in 1..=self.width as usize {
                let i = y * w + x;
                self.neighbours[i] = self.mask_of(i);
            }
        }
    }

    /// The neighbour mask of interior (map) cell `i`, computed from the free flags.
    fn mask_of(&self, i: usize) -> u8 {
        let w = self.stride as isize;
        NEIGHBOUR_BITS.iter().fold(0, |m, &(bit, dx, dy)| {
            let j = (i as isize + dy as isize * w + dx as isize) as usize;
            m | (u8::from(self.free[j]) << bit)
        })
    }

    /// Sets the free flag of map cell `i` and the masks of the map cells around it.
    fn write_free(&mut self, i: usize, free: bool) {
        if self.free[i] == free {
            return;
        }
        self.free[i] = free;
        let w = self.stride as isize;
        let (x, y) = ((i % self.stride) as i32, (i / self.stride) as i32);
        let (max_x, max_y) = (self.width as i32, self.height as i32);
        for &(bit, dx, dy) in &NEIGHBOUR_BITS {
            // Padding cells keep mask 0.
            let (nx, ny) = (x + dx, y + dy);
            if nx < 1 || ny < 1 || nx > max_x || ny > max_y {
                continue;
            }
            // The neighbour at (dx, dy) sees this cell in the opposite direction, whose bit
            // is the partner of `bit` (pairs 0/1, 2/3, 4/7, 5/6).
            let j = (i as isize + dy as isize * w + dx as isize) as usize;
            let opposite = [1, 0, 3, 2, 7, 6, 5, 4][bit as usize];
            let m = &mut self.neighbours[j];
            *m = (*m & !(1 << opposite)) | (u8::from(free) << opposite);
        }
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
    ///
    /// Coordinates on the grid API are `u32` throughout (as [`GridMap::width`],
    /// [`GridMap::xy`] and [`ChangeSet`](crate::ChangeSet)); for signed offsets use
    /// [`GridMap::offset`].
    #[inline]
    pub fn cell(&self, x: u32, y: u32) -> Option<Cell> {
        if x >= self.width || y >= self.height {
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

    /// The cell `dx` columns and `dy` rows from `(x, y)`, or `None` when that lies outside
    /// the map (on either side).
    ///
    /// ```
    /// use adfa_grid_maps::GridMap;
    /// let grid = GridMap::new(4, 3).unwrap();
    /// assert_eq!(grid.offset((1, 1), -1, 1), grid.cell(0, 2));
    /// assert_eq!(grid.offset((0, 0), -1, 0), None);
    /// assert_eq!(grid.offset((3, 2), 1, 0), None);
    /// ```
    #[inline]
    pub fn offset(&self, (x, y): (u32, u32), dx: i64, dy: i64) -> Option<Cell> {
        let x = u32::try_from(i64::from(x).checked_add(dx)?).ok()?;
        let y = u32::try_from(i64::from(y).checked_add(dy)?).ok()?;
        self.cell(x, y)
    }

    /// Whether the cell `dx` columns and `dy` rows from `(x, y)` is free; anything off the
    /// map (on either side) is blocked, as for [`GridMap::is_free_xy`].
    ///
    /// ```
    /// use adfa_grid_maps::GridMap;
    /// let grid = GridMap::new(4, 3).unwrap();
    /// assert!(grid.is_free_offset((1, 1), -1, 1));
    /// assert!(!grid.is_free_offset((0, 0), -1, 0));
    /// ```
    #[inline]
    pub fn is_free_offset(&self, at: (u32, u32), dx: i64, dy: i64) -> bool {
        self.offset(at, dx, dy).is_some_and(|c| self.is_free(c))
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
    pub fn is_free_xy(&self, x: u32, y: u32) -> bool {
        self.cell(x, y).is_some_and(|c| self.is_free(c))
    }

    /// Marks a cell free or blocked. Ids outside the map (the padding; only reachable through
    /// [`Cell::from_index`]) are left alone: the border stays blocked.
    #[inline]
    pub fn set(&mut self, cell: Cell, free: bool) {
        if self.contains(cell) {
            self.write_free(cell.index(), free);
        }
    }

    /// Marks the cell at `(x, y)` free or blocked.
    ///
    /// # Errors
    /// [`GridError::OutOfBounds`] outside the map.
    pub fn set_free(&mut self, x: u32, y: u32, free: bool) -> Result<(), GridError> {
        let cell = self.cell(x, y).ok_or(GridError::OutOfBounds {
            x,
            y,
            width: self.width,
            height: self.height,
        })?;
        self.write_free(cell.index(), free);
        Ok(())
    }

    /// Which of the eight neighbours of `cell` are free, one bit each as listed in
    /// [`NEIGHBOUR_BITS`] (north, south, east, west, then the diagonals NE, NW, SE, SW).
    /// Successor generation reads this one byte instead of eight flags. Padding ids read 0.
    ///
    /// ```
    /// use adfa_grid_maps::GridMap;
    /// let mut grid = GridMap::new(3, 3).unwrap();
    /// grid.set_free(1, 0, false).unwrap(); // north of the centre
    /// let centre = grid.cell(1, 1).unwrap();
    /// assert_eq!(grid.neighbour_mask(centre), 0b1111_1110);
    /// let corner = grid.cell(0, 0).unwrap();
    /// assert_eq!(grid.neighbour_mask(corner), 0b0100_0010); // south, south-east
    /// ```
    #[inline]
    pub fn neighbour_mask(&self, cell: Cell) -> u8 {
        self.neighbours.get(cell.index()).copied().unwrap_or(0)
    }

    /// The padded neighbour-mask array, indexed by [`Cell::index`] (see
    /// [`GridMap::neighbour_mask`]).
    #[inline]
    pub fn raw_neighbours(&self) -> &[u8] {
        &self.neighbours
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

    /// Euclidean length, in cells, of the polyline through the centres of `cells`.
    ///
    /// ```
    /// use adfa_grid_maps::GridMap;
    /// let grid = GridMap::new(4, 4).unwrap();
    /// let path = [grid.cell(0, 0).unwrap(), grid.cell(1, 1).unwrap(), grid.cell(3, 1).unwrap()];
    /// assert!((grid.path_length(&path) - (2f64.sqrt() + 2.0)).abs() < 1e-12);
    /// ```
    pub fn path_length(&self, cells: &[Cell]) -> f64 {
        self.polyline_length(cells.iter().copied())
    }

    /// [`GridMap::path_length`] of any sequence of cells (e.g. the cells of a pose path; a
    /// cell repeated, a turn in place, adds nothing).
    ///
    /// ```
    /// use adfa_grid_maps::GridMap;
    /// let grid = GridMap::new(4, 4).unwrap();
    /// let (a, b) = (grid.cell(0, 0).unwrap(), grid.cell(1, 1).unwrap());
    /// assert_eq!(grid.polyline_length([a, a, b]), std::f64::consts::SQRT_2);
    /// ```
    pub fn polyline_length(&self, cells: impl IntoIterator<Item = Cell>) -> f64 {
        let mut cells = cells.into_iter().map(|c| self.xy(c));
        let Some(mut a) = cells.next() else {
            return 0.0;
        };
        let mut total = 0.0;
        for b in cells {
            total += (f64::from(a.0) - f64::from(b.0)).hypot(f64::from(a.1) - f64::from(b.1));
            a = b;
        }
        total
    }

    /// Number of free cells.
    pub fn free_count(&self) -> usize {
        self.free.iter().filter(|&&f| f).count()
    }

    /// Resolves a user-supplied coordinate to a free cell.
    ///
    /// # Errors
    /// [`GridError::OutOfBounds`] outside the map, [`GridError::Blocked`] on an obstacle.
    pub fn free_cell(&self, x: u32, y: u32) -> Result<Cell, GridError> {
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
            assert_eq!(g.cell(x, y), Some(c));
        }
        assert!(g.cell(3, 0).is_none());
        assert!(g.cell(0, 2).is_none());
        assert!(g.offset((0, 0), -1, -1).is_none());
    }

    #[test]
    fn neighbour_masks_follow_every_change() {
        let mut g = GridMap::new(7, 5).unwrap();
        let mut state = 7u32;
        for _ in 0..300 {
            state = state.wrapping_mul(1_103_515_245).wrapping_add(12_345);
            let (x, y) = ((state >> 8) % 7, (state >> 16) % 5);
            if state % 3 == 0 {
                let c = g.cell(x, y).unwrap();
                g.set(c, state % 2 == 0);
            } else {
                g.set_free(x, y, state % 2 == 0).unwrap();
            }
            for c in g.cells() {
                let (cx, cy) = g.xy(c);
                let want = NEIGHBOUR_BITS.iter().fold(0u8, |m, &(bit, dx, dy)| {
                    let free = g.is_free_offset((cx, cy), i64::from(dx), i64::from(dy));
                    m | (u8::from(free) << bit)
                });
                assert_eq!(g.neighbour_mask(c), want, "cell ({cx}, {cy})");
            }
        }
        // Padding ids are ignored by `set` and keep the border blocked.
        g.set(Cell::from_index(0), true);
        assert!(!g.raw()[0]);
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
