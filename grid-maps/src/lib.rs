//! Occupancy grids for adfa: 4/8-connected search spaces, grid heuristics, change sets and the
//! Moving AI benchmark formats.
#![deny(missing_docs)]

pub mod changes;
pub mod error;
pub mod grid;
pub mod movingai;

pub use changes::{CellChange, ChangeSet};
pub use error::GridError;
pub use grid::{Cell, GridMap};
pub mod heuristic;
pub mod layers;
pub mod render;
pub mod space;
pub use heuristic::{Euclidean, Manhattan, Octile};
pub use layers::{
    Boundary, CellLayer, CellRect, Dilation, DistanceField, Inflation, InflationParams, LayerError,
    LayerUpdate, LevelKind, LevelParams, ObstacleLevel, RingDecay, min_clearance,
};
pub use render::SvgMap;
pub use space::{Connectivity, CornerPolicy, GridSpace, MoveCosts};
