//! The anytime drivers on Moving AI benchmark samples, against the optimal lengths stored in
//! the `.scen` files (an oracle independent of this crate). Skips with a note when the data
//! directory (env ADFA_BENCH_DATA, default `<workspace>/../shared/benchmarks/movingai`) is
//! absent.

mod anytime_common;

use adfa_grid_maps::{Cell, GridSpace, Octile};
use adfa_search_core::{
    AnytimeConfig, AnytimeEnd, AnytimeSearch, AraStar, EpsList, RestartingWeighted, SearchQuery,
    Target,
};
use anytime_common::{Query, check_improvements, check_path, data_dir, load_map, load_scen};

/// Queries spread over the buckets of a scenario file: every `stride`-th one, at most `n`.
fn spread(qs: &[Query], n: usize) -> Vec<Query> {
    let stride = (qs.len() / n.max(1)).max(1);
    qs.iter().step_by(stride).take(n).copied().collect()
}

/// Stored lengths have 5 to 8 significant digits.
const SCEN_TOL: f64 = 1e-5;

fn check_map(name: &str, n: usize, schedules: &[&str]) -> usize {
    let Some(dir) = data_dir() else { return 0 };
    let Some(grid) = load_map(&dir, name) else {
        eprintln!("note: {name} missing; skipping");
        return 0;
    };
    let space = GridSpace::eight(&grid);
    let mut checked = 0;
    for sched in schedules {
        let cfg = AnytimeConfig::new(sched.parse::<EpsList>().unwrap());
        let mut ara = AraStar::<Cell, f64>::new(cfg.clone());
        let mut restart = RestartingWeighted::<Cell, f64>::new(cfg);
        for q in spread(&load_scen(&dir, name), n) {
            let s = grid.cell(q.start.0, q.start.1).unwrap();
            let g = grid.cell(q.goal.0, q.goal.1).unwrap();
            let h = Octile::new(&space, g);
            let opt = q.optimal;
            let mut path = Vec::new();
            for which in 0..2 {
                let o = if which == 0 {
                    ara.search_anytime(
                        &space,
                        SearchQuery::new(s, &Target(g), &h),
                        &mut path,
                        |_, _| {},
                    )
                } else {
                    restart.search_anytime(
                        &space,
                        SearchQuery::new(s, &Target(g), &h),
                        &mut path,
                        |_, _| {},
                    )
                }
                .unwrap();
                let imps = if which == 0 {
                    ara.improvements()
                } else {
                    restart.improvements()
                };
                let ctx = format!("{name} {q:?} schedule {sched} driver {which}");
                check_improvements(imps, opt, SCEN_TOL).unwrap_or_else(|e| panic!("{ctx}: {e}"));
                check_path(&space, &o, &path, s, g, opt, SCEN_TOL)
                    .unwrap_or_else(|e| panic!("{ctx}: {e}"));
                assert_eq!(o.end, AnytimeEnd::Finished, "{ctx}");
                if sched.ends_with(",1") || *sched == "1" {
                    let c = o.cost.unwrap();
                    assert!(
                        (c - opt).abs() <= SCEN_TOL * opt + 1e-3,
                        "{ctx}: {c} vs {opt}"
                    );
                    assert_eq!(o.bound, 1.0, "{ctx}");
                }
                checked += 1;
            }
        }
    }
    checked
}

#[test]
fn small_maps_against_stored_optima() {
    let mut n = 0;
    for name in [
        "lak304d",
        "den011d",
        "random-100-33",
        "maze-100-1",
        "room-100-10",
        "arena",
    ] {
        n += check_map(name, 12, &["2.5,1.5,1", "5,3,2,1.5,1.25,1.1,1", "2"]);
    }
    if data_dir().is_some() {
        assert!(n > 200, "only {n} runs checked");
    }
}

#[test]
fn large_maps_against_stored_optima() {
    for name in ["random512-30-0", "maze512-32-9", "brc202d"] {
        check_map(name, 2, &["2.5,1.5,1"]);
    }
}
