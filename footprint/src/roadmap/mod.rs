//! Geometric roadmaps: graphs of 2D positions among polygon obstacles, searched with the
//! footprint of a rectangular robot.
//!
//! - [`Roadmap`]: nodes with positions (indexed in an rstar tree: nearest-node snapping,
//!   k-nearest connection), undirected edges costed by their Euclidean length, polygon
//!   obstacles. It is a [`SearchSpace`](adfa_search_core::SearchSpace) +
//!   [`DenseSpace`](adfa_search_core::DenseSpace) + [`Predecessors`](adfa_search_core::Predecessors)
//!   over [`NodeId`], with the admissible [`Euclidean`] heuristic.
//! - Collision model ([`RoadmapConfig`]): the robot is a `length × width` rectangle whose
//!   heading is the direction of the edge it drives along. Moving from `a` to `b` at that
//!   heading is a pure translation, so the area swept is *exactly* the convex hull of the
//!   rectangles at `a` and at `b`: one rectangle of `(length + |ab|) × width` centred on the
//!   edge's midpoint. An edge is usable when that rectangle (grown by `clearance`) overlaps no
//!   obstacle, tested with parry2d. A node is usable when the disc of the inscribed radius
//!   (the part of the body common to every heading) is free, or the circumscribed disc when
//!   [`RoadmapConfig::turn_in_place`] asks for room to turn on the spot.
//! - Builders: a seeded probabilistic roadmap ([`PrmConfig`], [`Roadmap::add_prm_samples`]) and
//!   a visibility graph over obstacle corners pushed out by the inscribed radius
//!   ([`VisibilityConfig`], [`Roadmap::add_visibility_nodes`]).
//! - Changes: [`Roadmap::add_obstacle`] and [`Roadmap::remove_obstacle`] return the
//!   [`RoadmapChanges`] (edges and nodes blocked or freed) that replanners consume.
//! - Relays: [`turning_points`] of a geometric path (direction change above a threshold).
//!
//! ```
//! use adfa_footprint::roadmap::{Polygon, PrmConfig, Roadmap, RoadmapConfig, Bounds};
//! use adfa_search_core::astar;
//! let config = RoadmapConfig::new(0.6, 0.4).unwrap(); // a 0.6 m × 0.4 m body
//! let wall = Polygon::rectangle([4.0, 0.0], [5.0, 7.0]).unwrap();
//! let prm = PrmConfig::new(Bounds::new([0.0, 0.0], [10.0, 10.0]).unwrap(), 400, 8, 7);
//! let roadmap = Roadmap::prm(config, vec![wall], &prm).unwrap();
//! let s = roadmap.nearest_free_node([1.0, 1.0]).unwrap();
//! let g = roadmap.nearest_free_node([9.0, 1.0]).unwrap();
//! let r = astar(&roadmap, s, g, roadmap.euclidean(g)).unwrap();
//! let path = r.solution().expect("around the wall");
//! // The path goes over the wall's top end (y > 7).
//! assert!(path.nodes.iter().any(|&n| roadmap.position(n).unwrap()[1] > 7.0));
//! ```

mod adjacency;
mod builders;
mod changes;
mod geometry;
mod graph;
mod obstacles;
mod relay;

pub use builders::{PrmConfig, VisibilityConfig};
pub use changes::{RoadmapChange, RoadmapChanges};
pub use geometry::{Bounds, Point2, Polygon, distance};
pub use graph::{EdgeId, Euclidean, NodeId, Roadmap, RoadmapEdge};
pub use obstacles::ObstacleId;
pub use relay::{DirectionChange, EuclideanTo, turning_points};

use thiserror::Error;

/// The robot and collision settings of a [`Roadmap`].
#[derive(Copy, Clone, PartialEq, Debug)]
pub struct RoadmapConfig {
    /// Body length along the heading, metres.
    pub length: f64,
    /// Body width across the heading, metres.
    pub width: f64,
    /// Extra distance kept from obstacles on every side, metres (default 0).
    pub clearance: f64,
    /// Require room to turn on the spot at every node (the circumscribed disc free) instead of
    /// only the inscribed disc (default false: turns at nodes are not checked, as on grids).
    pub turn_in_place: bool,
}

impl RoadmapConfig {
    /// A `length × width` body, no clearance, no turn-in-place check.
    ///
    /// # Errors
    /// [`RoadmapError::InvalidFootprint`] unless both are finite and positive.
    pub fn new(length: f64, width: f64) -> Result<Self, RoadmapError> {
        let c = RoadmapConfig {
            length,
            width,
            clearance: 0.0,
            turn_in_place: false,
        };
        c.validate()?;
        Ok(c)
    }

    /// Sets the clearance.
    pub fn with_clearance(mut self, clearance: f64) -> Self {
        self.clearance = clearance;
        self
    }

    /// Sets the turn-in-place check.
    pub fn with_turn_in_place(mut self, on: bool) -> Self {
        self.turn_in_place = on;
        self
    }

    /// Checks the fields (the builders call it).
    ///
    /// # Errors
    /// [`RoadmapError::InvalidFootprint`] or [`RoadmapError::InvalidClearance`].
    pub fn validate(&self) -> Result<(), RoadmapError> {
        let ok = |v: f64| v.is_finite() && v > 0.0 && v < 1e9;
        if !ok(self.length) || !ok(self.width) {
            return Err(RoadmapError::InvalidFootprint {
                length: self.length,
                width: self.width,
            });
        }
        if !(self.clearance.is_finite() && self.clearance >= 0.0 && self.clearance < 1e9) {
            return Err(RoadmapError::InvalidClearance(self.clearance));
        }
        Ok(())
    }

    /// Half the shorter side: the disc every heading of the body covers.
    pub fn inscribed_radius(&self) -> f64 {
        self.length.min(self.width) / 2.0
    }

    /// Half the diagonal: the disc that covers the body at every heading.
    pub fn circumscribed_radius(&self) -> f64 {
        self.length.hypot(self.width) / 2.0
    }

    /// The radius of the disc that must be free at a node.
    pub fn node_radius(&self) -> f64 {
        let r = if self.turn_in_place {
            self.circumscribed_radius()
        } else {
            self.inscribed_radius()
        };
        r + self.clearance
    }
}

/// What can go wrong building or editing a roadmap.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RoadmapError {
    /// Length or width not a positive finite number.
    #[error("footprint {length} x {width} is invalid: both sides must be positive finite metres")]
    InvalidFootprint {
        /// The length given.
        length: f64,
        /// The width given.
        width: f64,
    },
    /// A clearance that is negative or not finite.
    #[error("clearance {0} is invalid: it must be a non-negative finite distance")]
    InvalidClearance(f64),
    /// A polygon that is not simple, too small, or has non-finite vertices.
    #[error("invalid obstacle polygon: {0}")]
    InvalidPolygon(String),
    /// A point with a non-finite coordinate.
    #[error("point ({0}, {1}) is not finite")]
    InvalidPoint(f64, f64),
    /// A sampling box that is empty or not finite.
    #[error("bounds {min:?}..{max:?} are invalid: need finite min < max on both axes")]
    InvalidBounds {
        /// Lower corner given.
        min: Point2,
        /// Upper corner given.
        max: Point2,
    },
    /// A node id that the roadmap does not have.
    #[error("unknown roadmap node {0}")]
    UnknownNode(u32),
    /// An obstacle id that the roadmap does not have (or no longer has).
    #[error("unknown obstacle {0}")]
    UnknownObstacle(u32),
    /// An edge between two nodes at the same position (its heading is undefined).
    #[error("nodes {0} and {1} are at the same position: the edge has no heading")]
    ZeroLengthEdge(u32, u32),
    /// More nodes or edges than 32-bit ids can address.
    #[error("the roadmap is full: at most 2^32 - 2 nodes and edges")]
    TooLarge,
    /// A builder setting out of range.
    #[error("invalid builder setting: {0}")]
    InvalidSetting(String),
}
