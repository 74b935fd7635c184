//! Errors of the search core.

use thiserror::Error;

/// What can go wrong in a search. Every variant is a caller's mistake detected at the boundary;
/// the engine never panics on them.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SearchError {
    /// A heuristic weight ε that is NaN or below 1.
    #[error("heuristic weight {0} is invalid: it must be a number >= 1")]
    InvalidWeight(f64),
    /// An edge cost that is NaN or negative.
    #[error("edge {from} -> {to} has invalid cost {cost}: costs must be non-negative numbers")]
    InvalidEdgeCost {
        /// Tail of the edge (debug form).
        from: String,
        /// Head of the edge (debug form).
        to: String,
        /// The cost (display form).
        cost: String,
    },
    /// A dense space produced an index at or above its bound.
    #[error("node index {index} is outside the space's bound {bound}")]
    IndexOutOfBounds {
        /// The index.
        index: usize,
        /// The bound.
        bound: usize,
    },
    /// A start node the space does not accept.
    #[error("start node {0} is not a valid node of the space")]
    InvalidStart(String),
    /// The space has more nodes than the engine's `u32` slots can address.
    #[error("space has {0} nodes; the engine supports at most 2^32 - 2")]
    TooManyNodes(usize),
    /// An ε schedule that is empty, not decreasing, or has a value below 1.
    #[error("invalid epsilon schedule: {0}")]
    InvalidSchedule(String),
}
