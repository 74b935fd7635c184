//! Grid A* side by side with the peer crates, on the same queries in one run:
//! adfa's engine, `pathfinding::prelude::astar` and `petgraph::algo::astar`.
//!
//! All three solve the same 8-connected, no-corner-cutting graph with the paper's integer
//! costs (10 / 14), so their costs must be equal (asserted before timing). adfa is also timed
//! with f64 costs (1 / √2, the Moving AI convention) and reports expansions per second.
//!
//! Run: `cargo bench --bench grid_astar` (data: `ADFA_BENCH_DATA`, default
//! `../shared/benchmarks/movingai`).

use adfa_grid_maps::movingai::{read_map, read_scen};
use adfa_grid_maps::{Cell, Connectivity, GridMap, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Engine, Heuristic, SearchParams, SearchSpace, Target};
use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use petgraph::graph::{DiGraph, NodeIndex};
use std::path::PathBuf;

struct Case {
    name: &'static str,
    grid: GridMap,
    queries: Vec<(Cell, Cell)>,
}

fn data_dir() -> Option<PathBuf> {
    let dir = std::env::var_os("ADFA_BENCH_DATA")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/benchmarks/movingai")
        });
    dir.is_dir().then_some(dir)
}

/// `count` queries spread over the longer half of the file (by stored length).
fn load_case(dir: &std::path::Path, name: &'static str, count: usize) -> Case {
    let grid = read_map(&dir.join(format!("{name}.map"))).expect("map");
    let scen = read_scen(&dir.join(format!("{name}.map.scen"))).expect("scen");
    let mut qs = scen.queries;
    qs.sort_by(|a, b| a.optimal.total_cmp(&b.optimal));
    let long = &qs[qs.len() / 2..];
    let step = (long.len() / count).max(1);
    let queries = long
        .iter()
        .step_by(step)
        .take(count)
        .map(|q| {
            let s = grid.cell(q.start.0, q.start.1).unwrap();
            let g = grid.cell(q.goal.0, q.goal.1).unwrap();
            (s, g)
        })
        .collect();
    Case {
        name,
        grid,
        queries,
    }
}

/// Up to eight successors without allocating, for pathfinding's iterator-returning API (the
/// iterator owns its array: no allocation per expansion on pathfinding's side either).
fn successor_array(
    space: &GridSpace<'_, u32>,
    buf: &mut Vec<(Cell, u32)>,
    n: u32,
) -> impl Iterator<Item = (u32, u32)> + use<> {
    buf.clear();
    space.successors(Cell::from_index(n as usize), buf);
    let mut out = [(0u32, 0u32); 8];
    for (o, &(c, w)) in out.iter_mut().zip(buf.iter()) {
        *o = (c.index() as u32, w);
    }
    out.into_iter().take(buf.len())
}

fn petgraph_of(space: &GridSpace<'_, u32>) -> (DiGraph<Cell, u32>, Vec<Option<NodeIndex>>) {
    let grid = space.grid();
    let mut g = DiGraph::new();
    let mut index = vec![None; grid.padded_len()];
    for c in grid.cells().filter(|&c| grid.is_free(c)) {
        index[c.index()] = Some(g.add_node(c));
    }
    let mut buf = Vec::new();
    for c in grid.cells().filter(|&c| grid.is_free(c)) {
        buf.clear();
        space.successors(c, &mut buf);
        for &(m, w) in &buf {
            g.add_edge(index[c.index()].unwrap(), index[m.index()].unwrap(), w);
        }
    }
    (g, index)
}

fn bench(c: &mut Criterion) {
    let Some(dir) = data_dir() else {
        eprintln!("skipping: benchmark data not found (set ADFA_BENCH_DATA)");
        return;
    };
    let cases = [
        load_case(&dir, "arena2", 20),
        load_case(&dir, "maze512-4-0", 10),
        load_case(&dir, "random512-30-0", 20),
    ];
    for case in &cases {
        let grid = &case.grid;
        let paper = GridSpace::new(grid, Connectivity::Eight, MoveCosts::paper());
        let unit = GridSpace::eight(grid);
        let (pg, pg_index) = petgraph_of(&paper);
        let mut engine = Engine::new();
        let mut unit_engine = Engine::new();
        let mut path = Vec::new();

        // Equal costs first: the comparison is only meaningful if all three agree.
        let mut expansions = 0u64;
        let mut paper_expansions = 0u64;
        for &(s, t) in &case.queries {
            let h = Octile::new(&paper, t);
            let outcome = engine
                .search_into(
                    &paper,
                    s,
                    &Target(t),
                    &h,
                    &SearchParams::astar(),
                    &mut path,
                    &mut (),
                )
                .unwrap();
            paper_expansions += outcome.stats.expanded;
            let ours = outcome.cost;
            let mut buf = Vec::new();
            let pf = pathfinding::prelude::astar(
                &(s.index() as u32),
                |&n| successor_array(&paper, &mut buf, n),
                |&n| h.estimate(Cell::from_index(n as usize)),
                |&n| n == t.index() as u32,
            )
            .map(|(_, c)| c);
            let pt = pg_index[t.index()].unwrap();
            let pgc = petgraph::algo::astar(
                &pg,
                pg_index[s.index()].unwrap(),
                |n| n == pt,
                |e| *e.weight(),
                |n| h.estimate(pg[n]),
            )
            .map(|(c, _)| c);
            assert_eq!(ours, pf, "{}: pathfinding disagrees", case.name);
            assert_eq!(ours, pgc, "{}: petgraph disagrees", case.name);
            let o = unit_engine
                .search_into(
                    &unit,
                    s,
                    &Target(t),
                    &Octile::new(&unit, t),
                    &SearchParams::astar(),
                    &mut path,
                    &mut (),
                )
                .unwrap();
            expansions += o.stats.expanded;
        }
        eprintln!(
            "{}: {} queries; adfa expands {paper_expansions} nodes with 10-14 costs, \
             {expansions} with f64 costs (expansions/s = these / the medians below)",
            case.name,
            case.queries.len()
        );

        let mut group = c.benchmark_group(format!("astar/{}", case.name));
        group.sample_size(10);
        group.throughput(Throughput::Elements(case.queries.len() as u64));
        group.bench_function(BenchmarkId::new("adfa", "10-14"), |b| {
            b.iter(|| {
                for &(s, t) in &case.queries {
                    let h = Octile::new(&paper, t);
                    engine
                        .search_into(
                            &paper,
                            s,
                            &Target(t),
                            &h,
                            &SearchParams::astar(),
                            &mut path,
                            &mut (),
                        )
                        .unwrap();
                }
            })
        });
        group.bench_function(BenchmarkId::new("pathfinding", "10-14"), |b| {
            let mut buf = Vec::new();
            b.iter(|| {
                for &(s, t) in &case.queries {
                    let h = Octile::new(&paper, t);
                    let goal = t.index() as u32;
                    pathfinding::prelude::astar(
                        &(s.index() as u32),
                        |&n| successor_array(&paper, &mut buf, n),
                        |&n| h.estimate(Cell::from_index(n as usize)),
                        |&n| n == goal,
                    );
                }
            })
        });
        group.bench_function(BenchmarkId::new("petgraph", "10-14"), |b| {
            b.iter(|| {
                for &(s, t) in &case.queries {
                    let h = Octile::new(&paper, t);
                    let pt = pg_index[t.index()].unwrap();
                    petgraph::algo::astar(
                        &pg,
                        pg_index[s.index()].unwrap(),
                        |n| n == pt,
                        |e| *e.weight(),
                        |n| h.estimate(pg[n]),
                    );
                }
            })
        });
        group.finish();

        let mut group = c.benchmark_group(format!("expansions/{}", case.name));
        group.sample_size(10);
        group.throughput(Throughput::Elements(expansions));
        group.bench_function(BenchmarkId::new("adfa", "f64"), |b| {
            b.iter(|| {
                for &(s, t) in &case.queries {
                    let h = Octile::new(&unit, t);
                    unit_engine
                        .search_into(
                            &unit,
                            s,
                            &Target(t),
                            &h,
                            &SearchParams::astar(),
                            &mut path,
                            &mut (),
                        )
                        .unwrap();
                }
            })
        });
        group.finish();
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
