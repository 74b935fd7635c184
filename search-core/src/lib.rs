//! Generic best-first search core of adfa.
//!
//! - [`SearchSpace`]: a graph, filling a caller-owned successor buffer; [`DenseSpace`] lets
//!   the engine keep per-node state in flat arrays (no hashing); [`HashIndexed`] adapts any
//!   other space.
//! - [`Cost`]: integers and floats, with a total-order key.
//! - [`Heuristic`], [`Goal`]: closures or small types.
//! - [`adapters`]: petgraph graphs (feature `petgraph`) and successor closures as spaces.
//! - [`Engine`]: one reusable best-first engine giving A*, weighted A* and Dijkstra, with a
//!   [`Budget`], an [`Observer`] hook and [`SearchStats`].
//! - [`anytime`]: ARA* ([`AraStar`]) and restarting weighted A* over an [`EpsSchedule`],
//!   reporting each [`Improvement`] with its proven bound.
//!
//! ```
//! use adfa_search_core::{astar, HashIndexed, SearchSpace};
//! // A 5×5 open grid as a closure-free space over (x, y) pairs.
//! struct Open;
//! impl SearchSpace for Open {
//!     type Node = (i32, i32);
//!     type Cost = u32;
//!     fn successors(&self, (x, y): (i32, i32), out: &mut Vec<((i32, i32), u32)>) {
//!         for (dx, dy) in [(1, 0), (-1, 0), (0, 1), (0, -1)] {
//!             let (nx, ny) = (x + dx, y + dy);
//!             if (0..5).contains(&nx) && (0..5).contains(&ny) { out.push(((nx, ny), 1)); }
//!         }
//!     }
//! }
//! let manhattan = |(x, y): (i32, i32)| ((4 - x).abs() + (4 - y).abs()) as u32;
//! let r = astar(&HashIndexed::new(Open), (0, 0), (4, 4), manhattan).unwrap();
//! assert_eq!(r.solution().unwrap().cost, 8);
//! ```
#![deny(missing_docs)]

pub mod adapters;
pub mod anytime;
pub mod budget;
pub mod convenience;
pub mod cost;
pub mod engine;
pub mod error;
pub mod goal;
pub mod hashed;
pub mod heuristic;
pub mod layered;
pub mod observer;
pub mod outcome;
pub mod paths;
pub mod positions;
pub mod prefetch;
pub mod replan;
pub mod rng;
pub mod search;

pub mod space;

#[cfg(feature = "petgraph")]
pub use adapters::{EdgeCost, MapWeight, PetgraphSpace, Weight};
pub use adapters::{FillSpace, FnSpace, astar_fn, dijkstra_fn};
pub use anytime::{
    AnytimeConfig, AnytimeDriver, AnytimeEnd, AnytimeOutcome, AnytimeResult, AnytimeSearch,
    AraStar, EpsDecrement, EpsList, EpsSchedule, Improvement, PaperSchedule, ProfilePoint,
    QualityProfile, RestartingWeighted, profile_anytime,
};
pub use budget::{Budget, BudgetLimit};
pub use convenience::{astar, dijkstra, weighted_astar};
pub use cost::Cost;
pub use engine::{ClosedPolicy, Engine, OpenQueue, SearchParams, check_weight};
pub use error::SearchError;
pub use goal::{Goal, Target};
pub use hashed::HashIndexed;
pub use heuristic::{Heuristic, Scaled, ZeroHeuristic};
pub use layered::{Layered, NodeCost};
pub use observer::{ExpansionTrace, Observer};
pub use outcome::{Path, SearchOutcome, SearchResult, SearchStats, SearchStatus};
pub use paths::{costs_agree, path_cost};
pub use positions::{EuclideanBy, EuclideanFrom};
pub use prefetch::prefetch;
pub use replan::{
    AdStar, AdStarRun, AdStarStart, DStarLite, FromScratch, HeuristicFactory, ReplanAction,
    ReplanError, ReplanOutcome, Replanner, SpliceTarget, Splicing,
};
pub use search::{BestFirst, PathSearch, SearchQuery, TimeLimited};

pub use space::{DenseSpace, Predecessors, SearchSpace};
