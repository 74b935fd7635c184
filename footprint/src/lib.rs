//! Rectangular robot footprints for adfa.
#![deny(missing_docs)]
pub mod roadmap;
