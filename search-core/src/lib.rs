//! Generic best-first search core of adfa.
#![deny(missing_docs)]
