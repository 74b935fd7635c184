//! Shared helpers of the integration tests.
#![allow(dead_code)]

use std::path::PathBuf;

/// The benchmark data folder: `ADFA_BENCH_DATA`, or `../shared/benchmarks/movingai` beside the
/// checkout. `None` (with a printed note) when it is absent, unless `ADFA_REQUIRE_BENCH_DATA`
/// is set (CI), in which case the absence is a test failure.
pub fn bench_data() -> Option<PathBuf> {
    let dir = std::env::var_os("ADFA_BENCH_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/benchmarks/movingai")
        });
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("ADFA_REQUIRE_BENCH_DATA").is_some() {
        panic!(
            "ADFA_REQUIRE_BENCH_DATA is set but {} is not a folder",
            dir.display()
        );
    }
    println!(
        "skipping: benchmark data not found at {} (set ADFA_BENCH_DATA)",
        dir.display()
    );
    None
}

/// Files in `dir` whose names end with `suffix`, sorted.
pub fn files_with_suffix(dir: &std::path::Path, suffix: &str) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|rd| rd.filter_map(|e| e.ok().map(|e| e.path())).collect())
        .unwrap_or_default();
    v.retain(|p| p.is_file() && p.to_string_lossy().ends_with(suffix));
    v.sort();
    v
}

/// The public ROS maps folder: `ADFA_ROS_MAPS`, or `../shared/maps/ros` beside the checkout.
/// `None` (with a printed note) when it is absent, unless `ADFA_REQUIRE_BENCH_DATA` is set.
pub fn ros_maps() -> Option<PathBuf> {
    let dir = std::env::var_os("ADFA_ROS_MAPS")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../shared/maps/ros"));
    if dir.is_dir() {
        return Some(dir);
    }
    if std::env::var_os("ADFA_REQUIRE_BENCH_DATA").is_some() {
        panic!(
            "ADFA_REQUIRE_BENCH_DATA is set but the ROS maps folder {} is absent (set ADFA_ROS_MAPS)",
            dir.display()
        );
    }
    println!(
        "skipping: ROS maps not found at {} (set ADFA_ROS_MAPS)",
        dir.display()
    );
    None
}
