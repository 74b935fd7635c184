//! adfa: anytime, footprint-aware, incremental path planning.
#![deny(missing_docs)]

pub use adfa_footprint as footprint;
pub use adfa_grid_maps as grid;
pub use adfa_search_core as core;

pub mod replay;
