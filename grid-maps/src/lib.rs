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
pub use movingai::{
    DynamicCommand, DynamicScenario, ParseError, ParseErrorKind, Patch, PatchSet, ScenKind,
    ScenQuery, Scenario,
};
