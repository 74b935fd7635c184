//! Change sets: batches of cell updates, as produced by sensors or GPPC patches.

use crate::{GridError, GridMap};

/// One cell becoming free or blocked.
#[derive(Copy, Clone, PartialEq, Eq, Debug, Hash)]
pub struct CellChange {
    /// Column.
    pub x: u32,
    /// Row.
    pub y: u32,
    /// The cell's new state.
    pub free: bool,
}

/// An ordered batch of cell changes. Later entries win over earlier ones for the same cell.
///
/// ```
/// use adfa_grid_maps::{ChangeSet, GridMap};
/// let mut grid = GridMap::new(3, 3).unwrap();
/// let mut changes = ChangeSet::default();
/// changes.block(1, 1);
/// let applied = changes.apply(&mut grid).unwrap();
/// assert_eq!(applied.len(), 1); // only real changes are reported
/// assert!(!grid.is_free_xy(1, 1));
/// ```
#[derive(Clone, PartialEq, Eq, Debug, Default)]
pub struct ChangeSet {
    /// The changes in order.
    pub changes: Vec<CellChange>,
}

impl ChangeSet {
    /// Adds "cell (x, y) becomes blocked".
    pub fn block(&mut self, x: u32, y: u32) {
        self.changes.push(CellChange { x, y, free: false });
    }

    /// Adds "cell (x, y) becomes free".
    pub fn free(&mut self, x: u32, y: u32) {
        self.changes.push(CellChange { x, y, free: true });
    }

    /// Number of entries.
    pub fn len(&self) -> usize {
        self.changes.len()
    }

    /// Whether there are no entries.
    pub fn is_empty(&self) -> bool {
        self.changes.is_empty()
    }

    /// Applies the changes to `grid` and returns the ones that actually changed a cell, in order.
    ///
    /// # Errors
    /// [`GridError::OutOfBounds`] for a change outside the map; nothing is applied then.
    pub fn apply(&self, grid: &mut GridMap) -> Result<Vec<CellChange>, GridError> {
        for c in &self.changes {
            if grid.cell(c.x, c.y).is_none() {
                return Err(GridError::OutOfBounds {
                    x: c.x,
                    y: c.y,
                    width: grid.width(),
                    height: grid.height(),
                });
            }
        }
        let mut applied = Vec::new();
        for c in &self.changes {
            let cell = grid.cell(c.x, c.y).expect("checked above");
            if grid.is_free(cell) != c.free {
                grid.set(cell, c.free);
                applied.push(*c);
            }
        }
        Ok(applied)
    }
}
