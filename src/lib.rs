//! adfa: anytime, footprint-aware, incremental path planning.
//!
//! The library is a facade over three crates, re-exported under short names:
//! - [`core`] (`adfa-search-core`): the search engine, the anytime drivers and the replanners,
//!   generic over any search space;
//! - [`grid`] (`adfa-grid-maps`): occupancy grids, cost layers (the FA* obstacle level,
//!   inflation, dilation), map formats and change sets;
//! - [`footprint`] (`adfa-footprint`): the robot's rectangular body, collision checks and the
//!   footprint-aware spaces (the exact-body grid and the (x, y, θ) lattice).
//!
//! On top of them, [`planner`] holds the robot planner: [`GridPlanner`] owns a map, its
//! dilation by the robot's body, a cost layer and one replanner chosen by name
//! ([`Algorithm`]), and keeps them in step as the map changes.
//!
//! The `adfa` command-line tool is a separate package (`adfa-cli`, in `cli/`): depending on
//! `adfa` compiles no command-line machinery.
#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub use adfa_footprint as footprint;
pub use adfa_grid_maps as grid;
pub use adfa_search_core as core;

pub mod planner;
pub use planner::{
    Algorithm, Body, BodyModel, GridPlanner, LayerChoice, MapFrame, PlannerError, PlannerOptions,
};

/// The README's Rust examples, compiled and run as doc tests.
#[cfg(doctest)]
#[doc = include_str!("../README.md")]
pub struct ReadmeDoctests;
