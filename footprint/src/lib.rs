//! Rectangular robot footprints for adfa.
#![deny(missing_docs)]
