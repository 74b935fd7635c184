//! Occupancy grids for adfa: 4/8-connected search spaces, grid heuristics, cost layers
//! (distance transform, dilation, the paper's obstacle level, inflation), change sets, the
//! Moving AI benchmark formats, ROS map_server maps (feature `ros`, on by default) and SVG
//! rendering (feature `svg`, off by default).
//!
//! Coordinates are `u32` column and row throughout (`GridMap::cell`, `GridMap::xy`,
//! `ChangeSet`, `GridError`); `GridMap::offset` takes signed steps from a cell and returns
//! `None` off the map. Searches work on `Cell` ids (padded indices), never on coordinates.
#![deny(missing_docs)]

pub mod changes;
pub mod error;
pub mod files;
pub mod grid;
pub mod heuristic;
pub mod layers;
pub mod limits;
pub mod movingai;
pub mod quote;
#[cfg(feature = "svg")]
pub mod render;
#[cfg(feature = "ros")]
pub mod ros;
pub mod space;

pub use changes::{CellChange, ChangeSet};
pub use error::GridError;
pub use grid::{Cell, GridMap};
pub use heuristic::{Euclidean, GridDistance, GridDistanceTo, Manhattan, Octile, OctileTo, OnGrid};
pub use layers::{
    Boundary, CellLayer, CellRect, Dilation, DistanceField, Inflation, InflationParams, LayerError,
    LayerUpdate, LevelKind, LevelParams, ObstacleLevel, RingDecay, min_clearance,
};
pub use limits::Limits;
pub use movingai::{
    DynamicCommand, DynamicScenario, ParseError, ParseErrorKind, Patch, PatchSet, ScenKind,
    ScenQuery, Scenario,
};
#[cfg(feature = "svg")]
pub use render::SvgMap;
pub use space::{Connectivity, CornerPolicy, GridSpace, MoveCosts};
