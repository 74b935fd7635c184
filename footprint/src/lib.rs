//! Rectangular robot footprints for adfa.
//!
//! - [`Footprint`]: length × width in metres on a grid of some resolution, with an optional
//!   offset of the body centre; inscribed and circumscribed radii; typed
//!   [`FootprintError`]s for impossible requests.
//! - [`CollisionChecker`]: the exact oriented-rectangle test of any pose against obstacle
//!   cells: an rstar R-tree of obstacle cells as the broad phase, parry2d's cuboid–cuboid
//!   intersection test as the narrow phase.
//! - [`PoseChecker`]: collision states per (cell, heading) and per turn in place: the
//!   distance field as a fast accept/reject (inside the inscribed radius: collides at every
//!   heading; beyond the body's reach: free at every heading), exact tests only in between,
//!   cached in a flat byte array and invalidated locally when cells change.
//! - Footprint-aware search spaces, ordinary [`SearchSpace`](adfa_search_core::SearchSpace)s
//!   (with `DenseSpace` and `Predecessors`), on which every algorithm runs and cost layers
//!   stack: [`FootprintGrid`] (8-connected, body checked at both ends of each move) and
//!   [`LatticeSpace`] ((x, y, θ) with 16 headings, forward moves and turns in place).
//!
//! Geometry is in cells: cell `(x, y)` is the unit square centred on `(x, y)`; headings are
//! angles from +x towards +y. Contacts shallower than [`CONTACT_TOLERANCE`] are not
//! collisions. parry2d types never leave this crate.
#![deny(missing_docs)]
#![forbid(unsafe_code)]

mod body;
mod checker;
mod cost_to_go;
mod curvature;
mod error;
mod footprint;
mod grid;
mod headings;
mod lattice;
mod lattice_changes;
mod pose;
mod smooth;
mod stencil;

pub use body::CONTACT_TOLERANCE;
pub use checker::{CollisionChecker, ObstacleIndex};
pub use cost_to_go::{LatticeCostToGo, LatticeHeuristic, NoLayer};
pub use curvature::{MIN_ARC_RADIUS, PathPiece, RoundedPath};
pub use error::FootprintError;
pub use footprint::Footprint;
pub use grid::FootprintGrid;
pub use headings::{HEADINGS, PRIMITIVES, heading_angle, primitive_length, turn_span};
pub use lattice::{CellGoal, LatticeCosts, LatticeEuclidean, LatticePose, LatticeSpace, OnCell};
pub use lattice_changes::{EuclideanTo, LatticeChanges};
pub use pose::{ExactTest, PoseChecker, TURN_SAMPLE_GAP};
pub use smooth::{PathSmoother, SmoothError, SmoothPose, SmoothedPath};
pub mod roadmap;
