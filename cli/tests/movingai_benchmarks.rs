//! Oracle test on real benchmark data: A* costs against the stored optima of every Moving AI
//! scenario file (a sample of each) and of the whole GPPC dynamic file.

mod common;

use adfa::planner::Algorithm;
use adfa_cli::scenarios::{Runner, load, run_file};

/// Queries sampled per v1 file (spread evenly over the file, so every bucket is covered).
const SAMPLE_PER_FILE: u64 = 60;

#[test]
fn every_scen_file_sample_matches_stored_optima() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    let mut files = common::files_with_suffix(&dir, ".scen");
    files.extend(common::files_with_suffix(&dir.join("alt_scen"), ".scen"));
    assert!(
        files.len() >= 20,
        "expected the benchmark's scen files in {}",
        dir.display()
    );
    let mut runner = Runner::new(Algorithm::Astar, 1.0).unwrap();
    let (mut checked, mut total_queries) = (0, 0);
    for f in &files {
        let loaded = load(f, None).unwrap_or_else(|e| panic!("{e}"));
        let n = loaded.query_count();
        let every = n.div_ceil(SAMPLE_PER_FILE).max(1);
        let r = run_file(f, loaded, every, &mut runner, &mut || {}).unwrap();
        assert_eq!(
            r.mismatches,
            0,
            "{}: {:?}",
            f.display(),
            r.mismatch_examples
        );
        assert!(
            r.checked >= n.min(SAMPLE_PER_FILE) / 2,
            "{}: only {} checked",
            f.display(),
            r.checked
        );
        checked += r.checked;
        total_queries += n;
    }
    println!(
        "checked {checked} of {total_queries} queries in {} files: 0 mismatches",
        files.len()
    );
}

#[test]
fn rmtst01_unreachable_pairs_are_reported_as_no_path() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    let f = dir.join("rmtst01.map.scen");
    let loaded = load(&f, None).unwrap();
    let mut runner = Runner::new(Algorithm::Astar, 1.0).unwrap();
    let r = run_file(&f, loaded, 1, &mut runner, &mut || {}).unwrap();
    assert_eq!(r.mismatches, 0);
    assert_eq!(r.no_path, 2, "the file has two unreachable pairs");
}

#[test]
fn whole_dynamic_file_matches_stored_optima() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    let f = dir.join("dynamic/dao_arena2.scen");
    let loaded = load(&f, None).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(loaded.query_count(), 2000);
    let mut runner = Runner::new(Algorithm::Astar, 1.0).unwrap();
    let r = run_file(&f, loaded, 1, &mut runner, &mut || {}).unwrap();
    assert_eq!(r.checked, 2000);
    assert_eq!(r.mismatches, 0, "{:?}", r.mismatch_examples);
}

#[test]
fn weighted_astar_is_caught_by_the_checker() {
    // The checker must be able to fail: weighted A* on long maze queries is suboptimal.
    let Some(dir) = common::bench_data() else {
        return;
    };
    let f = dir.join("maze512-4-0.map.scen");
    let loaded = load(&f, None).unwrap();
    let mut runner = Runner::new(Algorithm::Wastar, 3.0).unwrap();
    let r = run_file(&f, loaded, 500, &mut runner, &mut || {}).unwrap();
    assert!(
        r.mismatches > 0,
        "weighted A* matched every optimum: the check is too loose"
    );
}
