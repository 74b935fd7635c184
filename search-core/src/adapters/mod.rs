//! Adapters: search spaces from other graph representations.
//!
//! - [`closure`]: successor closures ([`FnSpace`], [`FillSpace`]) and the one-call
//!   [`astar_fn`] / [`dijkstra_fn`], for quick research variants.
//! - `petgraph` (feature `petgraph`): any petgraph graph as a dense space, `PetgraphSpace`.

pub mod closure;
#[cfg(feature = "petgraph")]
pub mod petgraph;

#[cfg(feature = "petgraph")]
pub use self::petgraph::{EdgeCost, MapWeight, PetgraphSpace, Weight};
pub use closure::{FillSpace, FnSpace, astar_fn, dijkstra_fn};
