//! adfa: anytime, footprint-aware, incremental path planning.
#![deny(missing_docs)]

pub use adfa_footprint as footprint;
pub use adfa_grid_maps as grid;
pub use adfa_search_core as core;

pub mod cli;
pub mod demo;
pub mod demo_map;
pub mod graph_file;
pub mod memory;
pub mod scenarios;

/// The README's Rust examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
pub mod replay;
