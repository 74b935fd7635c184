//! The replay's seeded generator: the workspace's one SplitMix64
//! ([`adfa_search_core::rng::SplitMix64`]), deterministic across platforms and crate
//! versions, so a replay seed always means the same run.

pub use adfa_search_core::rng::SplitMix64;
