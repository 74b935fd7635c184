//! Occupancy grids for adfa: 4/8-connected search spaces, grid heuristics, change sets and the
//! Moving AI benchmark formats.
#![deny(missing_docs)]

pub mod changes;
pub mod error;
pub mod grid;
pub mod heuristic;
pub mod movingai;
pub mod space;

pub use changes::{CellChange, ChangeSet};
pub use error::GridError;
pub use grid::{Cell, GridMap};
pub use heuristic::{Euclidean, Manhattan, Octile};
pub use movingai::{
    DynamicCommand, DynamicScenario, ParseError, ParseErrorKind, Patch, PatchSet, ScenKind,
    ScenQuery, Scenario,
};
pub use space::{Connectivity, CornerPolicy, GridSpace, MoveCosts};
