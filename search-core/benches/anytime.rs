//! Criterion benchmarks of the anytime drivers on Moving AI maps (512² and larger): per map,
//! the time of a batch of long scenario queries for
//! - `astar`: optimal A* (the reference),
//! - `ara_first`: ARA*'s first solution (schedule `2.5` only),
//! - `ara_full`: ARA* over 2.5 → 1.5 → 1,
//! - `restart_full`: weighted A* restarted at 2.5, 1.5 and 1.
//!
//! `cargo bench -p adfa-search-core --bench anytime`; data from ADFA_BENCH_DATA or
//! `<workspace>/../shared/benchmarks/movingai` (skipped with a note when absent). Knobs:
//! ADFA_BENCH_MAPS (comma list), ADFA_BENCH_QUERIES (per map, default 8). Per-query ratios
//! and the deadline lateness are printed by the `anytime_measure` ignored tests.

#[path = "../tests/anytime_common/mod.rs"]
mod anytime_common;

use adfa_grid_maps::{Cell, GridSpace, Octile};
use adfa_search_core::{
    AnytimeConfig, AraStar, BestFirst, EpsList, PathSearch, RestartingWeighted, SearchQuery, Target,
};
use anytime_common::{data_dir, load_map, load_scen, longest};
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;
use std::time::Duration;

/// Runs every query once (the anytime drivers through [`PathSearch`]: their whole run).
fn run_all<'g, P: PathSearch<GridSpace<'g, f64>>>(
    search: &mut P,
    space: &GridSpace<'g, f64>,
    queries: &[(Cell, Cell)],
    path: &mut Vec<Cell>,
) {
    for &(s, g) in queries {
        let h = Octile::new(space, g);
        let target = Target(g);
        let query = SearchQuery::new(s, &target, &h);

        black_box(search.search_path(space, query, path).unwrap());
    }
}

fn bench(c: &mut Criterion) {
    let Some(dir) = data_dir() else { return };
    let maps = std::env::var("ADFA_BENCH_MAPS")
        .unwrap_or_else(|_| "random512-30-0,random512-40-1,maze512-4-0,ost100d,brc202d".into());
    let n: usize = std::env::var("ADFA_BENCH_QUERIES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(8);
    for name in maps.split(',') {
        let Some(grid) = load_map(&dir, name) else {
            eprintln!("note: {name} missing; skipping");
            continue;
        };
        let space = GridSpace::eight(&grid);
        let queries: Vec<(Cell, Cell)> = longest(&load_scen(&dir, name), n)
            .iter()
            .filter_map(|q| {
                Some((
                    grid.cell(q.start.0, q.start.1)?,
                    grid.cell(q.goal.0, q.goal.1)?,
                ))
            })
            .collect();
        let mut group = c.benchmark_group(format!("anytime/{name}/{}q", queries.len()));
        group
            .sample_size(10)
            .warm_up_time(Duration::from_millis(500))
            .measurement_time(Duration::from_secs(3));
        let mut path = Vec::new();
        let mut astar = BestFirst::<Cell, f64>::astar();
        group.bench_function("astar", |b| {
            b.iter(|| run_all(&mut astar, &space, &queries, &mut path))
        });
        let mut first =
            AraStar::<Cell, f64>::new(AnytimeConfig::new(EpsList::new(vec![2.5]).unwrap()));
        group.bench_function("ara_first", |b| {
            b.iter(|| run_all(&mut first, &space, &queries, &mut path))
        });
        let mut ara = AraStar::<Cell, f64>::new(AnytimeConfig::default());
        group.bench_function("ara_full", |b| {
            b.iter(|| run_all(&mut ara, &space, &queries, &mut path))
        });
        let mut restart = RestartingWeighted::<Cell, f64>::new(AnytimeConfig::default());
        group.bench_function("restart_full", |b| {
            b.iter(|| run_all(&mut restart, &space, &queries, &mut path))
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
