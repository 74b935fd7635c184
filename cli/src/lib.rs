//! The `adfa` command-line tool as a library: the commands (`demo`, `plan`, `scen`, `replay`,
//! `map`), the Moving AI scenario runner, the dynamic replay, the demo and the JSON graph
//! format. The planning library itself is the `adfa` crate; this package only drives it.
#![deny(missing_docs)]
#![forbid(unsafe_code)]

pub mod cli;
pub mod demo;
pub mod demo_map;
pub mod graph_file;
pub mod memory;
pub mod replay;
pub mod scenarios;
