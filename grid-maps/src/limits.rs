//! Resource limits: how large a map (or graph) a reader accepts before it allocates anything.
//!
//! A `.map` header of two numbers can ask for four billion cells, and a search over them needs
//! far more memory than the grid itself. [`Limits::max_cells`] caps the padded cell count
//! ([`GridMap::padded_len`]) of every grid the readers build; the check runs on the header,
//! before any allocation, and fails with [`GridError::TooLarge`] naming the limit.
//!
//! Memory per cell of what a planner typically allocates per map (padded cells):
//!
//! | what | bytes per cell |
//! |---|---|
//! | [`GridMap`] (free flags and neighbour masks) | 2 |
//! | search engine state (`Engine<Cell, f64>`) | 16 |
//! | distance field / inflation / dilation / obstacle level layers | 4 / 5 / 6 / 7 |
//! | footprint collision checker (`adfa_footprint::PoseChecker`) | 21 (37 for an off-centre body) |
//! | (x, y, θ) lattice search (16 headings × 16 B) | 256 |
//!
//! [`Limits::default`] is [`FALLBACK_MAX_CELLS`]: this crate does not probe the operating
//! system. A program that knows its memory (the `adfa` CLI reads the cgroup limit, the
//! address-space limit and physical memory) passes [`Limits::for_memory`] instead.
//!
//! ```
//! use adfa_grid_maps::{GridError, Limits};
//! let limits = Limits::new(10_000);
//! assert_eq!(limits.check_grid(98, 98).unwrap(), 10_000); // 100 × 100 padded
//! assert!(matches!(limits.check_grid(99, 98), Err(GridError::TooLarge { max_cells: 10_000, .. })));
//! assert!(Limits::default().max_cells >= 1 << 20);
//! ```

use crate::grid::MAX_PADDED_CELLS;
use crate::{GridError, GridMap};

/// Bytes budgeted per padded cell when the default limit is derived from the machine's memory:
/// grid, engine state, a cost layer and slack.
pub const BYTES_PER_CELL: u64 = 32;

/// The default [`Limits::max_cells`]: 2²⁸ cells (8 GiB at [`BYTES_PER_CELL`]).
pub const FALLBACK_MAX_CELLS: u64 = 1 << 28;

/// Limits the readers enforce before allocating.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Hash)]
pub struct Limits {
    /// Largest padded cell count (`(width + 2) × (height + 2)`) of a grid. Readers of other
    /// structures (graphs, lattices) count their elements against it with their own
    /// documented weights.
    pub max_cells: u64,
}

impl Limits {
    /// A limit of `max_cells` padded cells (clamped to what a grid can represent).
    pub const fn new(max_cells: u64) -> Self {
        Limits {
            max_cells: if max_cells > MAX_PADDED_CELLS {
                MAX_PADDED_CELLS
            } else {
                max_cells
            },
        }
    }

    /// No limit beyond what the representation allows (`u32` cell ids).
    pub const fn unlimited() -> Self {
        Limits::new(MAX_PADDED_CELLS)
    }

    /// The limit for a memory budget of `bytes`: `bytes / BYTES_PER_CELL` cells.
    pub const fn for_memory(bytes: u64) -> Self {
        Limits::new(bytes / BYTES_PER_CELL)
    }

    /// Checks that a `width × height` grid is representable and within the limit; returns its
    /// padded cell count.
    ///
    /// # Errors
    /// [`GridError::EmptyGrid`] for a zero side, [`GridError::TooLarge`] (with
    /// [`Limits::max_cells`]) beyond the limit.
    pub fn check_grid(&self, width: u32, height: u32) -> Result<usize, GridError> {
        let padded = GridMap::check_size(width, height)?;
        if padded as u64 > self.max_cells {
            return Err(GridError::TooLarge {
                width,
                height,
                max_cells: self.max_cells,
            });
        }
        Ok(padded)
    }

    /// Largest text file (bytes) a reader of grids of at most [`Limits::max_cells`] cells needs
    /// to accept: two bytes per cell (rows with `\r\n` and trailing blanks) plus 1 MiB.
    pub fn max_text_bytes(&self) -> u64 {
        self.max_cells.saturating_mul(2).saturating_add(1 << 20)
    }
}

impl Default for Limits {
    /// [`FALLBACK_MAX_CELLS`] (no operating-system probing here: see the module docs).
    fn default() -> Self {
        Limits::new(FALLBACK_MAX_CELLS)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clamps_and_checks() {
        assert_eq!(Limits::new(u64::MAX).max_cells, MAX_PADDED_CELLS);
        assert_eq!(Limits::for_memory(3200).max_cells, 100);
        let l = Limits::new(100);
        assert_eq!(l.check_grid(8, 8).unwrap(), 100);
        assert!(matches!(
            l.check_grid(9, 8),
            Err(GridError::TooLarge { max_cells: 100, .. })
        ));
        assert!(matches!(
            l.check_grid(0, 8),
            Err(GridError::EmptyGrid { .. })
        ));
        assert!(matches!(
            Limits::unlimited().check_grid(70_000, 70_000),
            Err(GridError::TooLarge { .. })
        ));
        let d = Limits::default();
        assert_eq!(d.max_cells, FALLBACK_MAX_CELLS);
    }
}
