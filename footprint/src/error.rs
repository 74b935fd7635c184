//! Errors of footprint configuration and use.

use adfa_grid_maps::LayerError;
use thiserror::Error;

/// What can be wrong with a footprint request.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FootprintError {
    /// A length or width that is zero, negative, NaN or infinite.
    #[error("footprint {name} must be a positive finite number of metres, got {value}")]
    InvalidSize {
        /// `"length"` or `"width"`.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A grid resolution that is zero, negative, NaN or infinite.
    #[error("grid resolution must be a positive finite number of metres per cell, got {0}")]
    InvalidResolution(f64),
    /// An offset that is NaN or puts the reference point on or outside the body.
    #[error(
        "body-centre offset ({forward}, {left}) m must be finite and keep the reference point inside the body"
    )]
    InvalidOffset {
        /// Forward offset of the body centre, metres.
        forward: f64,
        /// Leftward offset of the body centre, metres.
        left: f64,
    },
    /// A footprint text that is not `LxW` (e.g. `0.6x0.3`).
    #[error("footprint {0:?} is not of the form LxW in metres (e.g. 0.6x0.3)")]
    Parse(String),
    /// The body spans more cells than supported (4096 across).
    #[error("footprint spans {cells:.3e} cells across at this resolution (at most 4096)")]
    TooManyCells {
        /// Cells across the circumscribed circle.
        cells: f64,
    },
    /// The body does not fit the map in any axis-aligned orientation.
    #[error("footprint {length} x {width} m does not fit the {map_width} x {map_height} m map")]
    LargerThanMap {
        /// Body length, metres.
        length: f64,
        /// Body width, metres.
        width: f64,
        /// Map width, metres.
        map_width: f64,
        /// Map height, metres.
        map_height: f64,
    },
    /// The grid is not the one the checker was built for.
    #[error("checker built for a {}x{} grid, given a {}x{} grid", expected.0, expected.1, found.0, found.1)]
    SizeMismatch {
        /// Size the checker was built for.
        expected: (u32, u32),
        /// Size of the grid given.
        found: (u32, u32),
    },
    /// A layer error (distance field).
    #[error(transparent)]
    Layer(#[from] LayerError),
}
