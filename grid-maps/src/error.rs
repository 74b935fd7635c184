//! Errors of grid construction and queries.

use thiserror::Error;

/// What can go wrong building or addressing a grid.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GridError {
    /// A side of zero cells.
    #[error("grid size {width}x{height} has a zero side")]
    EmptyGrid {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
    },
    /// More cells than the representation (or a configured memory cap) allows.
    #[error("grid size {width}x{height} exceeds the limit of {max_cells} cells")]
    TooLarge {
        /// Requested width.
        width: u32,
        /// Requested height.
        height: u32,
        /// The limit in force.
        max_cells: u64,
    },
    /// A coordinate outside the map.
    #[error("cell ({x}, {y}) is outside the {width}x{height} map")]
    OutOfBounds {
        /// Column asked for.
        x: u32,
        /// Row asked for.
        y: u32,
        /// Map width.
        width: u32,
        /// Map height.
        height: u32,
    },
    /// A coordinate on an obstacle where a free cell is required.
    #[error("cell ({x}, {y}) is blocked")]
    Blocked {
        /// Column.
        x: u32,
        /// Row.
        y: u32,
    },
}
