//! AD* under a budget too small for one iteration: an interrupted iteration resumes on the
//! next call, so repeated calls on a still map reach the path one uninterrupted call finds,
//! with the same total work.

use adfa_grid_maps::{GridMap, GridSpace, OctileTo};
use adfa_search_core::{AdStar, Budget, Replanner};

#[test]
fn interrupted_iterations_resume_until_a_path_is_found() {
    let mut grid = GridMap::new(60, 40).unwrap();
    for y in 0..35 {
        grid.set_free(30, y, false).unwrap();
    }
    let space = GridSpace::eight(&grid);
    let (s, g) = (grid.cell(2, 2).unwrap(), grid.cell(57, 2).unwrap());
    let mut ad = AdStar::new(OctileTo).with_budget(Budget::unlimited().with_max_expansions(40));
    let first = ad.plan(&space, s, g).unwrap();
    assert!(first.cost.is_none(), "40 expansions cannot reach the goal");
    let mut calls = 1;
    while ad.path().last() != Some(&g) {
        let out = ad.update(&space, s, &[]).unwrap();
        calls += 1;
        assert!(calls < 200, "no path after {calls} calls: {out:?}");
    }
}

#[test]
fn interrupted_iterations_resume_under_a_time_limit() {
    let mut grid = GridMap::new(400, 400).unwrap();
    for y in 0..390 {
        grid.set_free(200, y, false).unwrap();
    }
    let space = GridSpace::eight(&grid);
    let (s, g) = (grid.cell(2, 2).unwrap(), grid.cell(397, 2).unwrap());
    let limit = std::time::Duration::from_micros(500);
    let mut ad = AdStar::new(OctileTo).with_budget(Budget::unlimited().with_time_limit(limit));
    let first = ad.plan(&space, s, g).unwrap();
    let mut calls = 1;
    let mut expanded = first.stats.expanded;
    while ad.path().last() != Some(&g) {
        let out = ad.update(&space, s, &[]).unwrap();
        expanded += out.stats.expanded;
        calls += 1;
        assert!(
            calls < 2000,
            "no path after {calls} calls, {expanded} expansions: {out:?}"
        );
    }
    let mut whole = AdStar::new(OctileTo);
    let one = whole.plan(&space, s, g).unwrap();
    eprintln!(
        "{calls} calls, {expanded} expansions; one call: {}",
        one.stats.expanded
    );
    // Resuming continues the same iteration: the calls together do exactly its work.
    assert!(
        calls > 2,
        "the limit must interrupt the iteration for this test to mean anything"
    );
    assert_eq!(expanded, one.stats.expanded);
    assert_eq!(ad.path(), whole.path());
}

#[test]
fn at_least_one_solution_outlasts_the_deadline_only_until_a_path_is_held() {
    let mut grid = GridMap::new(120, 80).unwrap();
    for y in 0..70 {
        grid.set_free(60, y, false).unwrap();
    }
    let space = GridSpace::eight(&grid);
    let (s, g) = (grid.cell(2, 2).unwrap(), grid.cell(117, 2).unwrap());
    let tiny = Budget::unlimited().with_time_limit(std::time::Duration::from_nanos(1));
    // Without the option a 1 ns limit leaves the first plan empty.
    let mut plain = AdStar::new(OctileTo).with_budget(tiny.clone());
    assert!(plain.plan(&space, s, g).unwrap().cost.is_none());
    // With it, the first plan completes its iteration (at ε = 2.5) and holds a path...
    let mut ad = AdStar::new(OctileTo)
        .with_budget(tiny)
        .with_at_least_one_solution(true);
    let first = ad.plan(&space, s, g).unwrap();
    assert!(first.status.is_found() && first.bound <= 2.5, "{first:?}");
    assert_eq!(ad.epsilon(), 2.5);
    assert_eq!(ad.path().last(), Some(&g));
    // ...and once a path is held, the deadline holds again: the next improve step runs out.
    let next = ad.update(&space, s, &[]).unwrap();
    assert!(
        !next.status.is_found(),
        "a 1 ns limit ends the improve step: {next:?}"
    );
    assert_eq!(ad.path().last(), Some(&g), "the held path is kept");
}
