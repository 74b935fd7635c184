//! A* on a grid: build a map, plan with a kept engine, read the statistics.
//!
//! Run: `cargo run --example astar_grid`

use adfa::core::{Engine, SearchParams, Target, ZeroHeuristic};
use adfa::grid::movingai::parse_map;
use adfa::grid::{GridSpace, Octile};

const MAP: &str = "type octile
height 7
width 12
map
............
.@@@@@@@@@@.
.@........@.
.@.@@@@@@.@.
.@......@...
.@@@@@@.@@@.
............
";

fn main() {
    let grid = parse_map(MAP).expect("a well-formed map");
    let space = GridSpace::eight(&grid); // 8-connected, no corner cutting, costs 1 and √2
    let start = grid.free_cell(2, 2).expect("free start");
    let goal = grid.free_cell(11, 6).expect("free goal");

    // One engine for every query: its buffers are reused (no allocation once warm).
    let mut engine = Engine::new();
    let astar = engine
        .search(
            &space,
            start,
            &Target(goal),
            &Octile::new(&space, goal),
            &SearchParams::astar(),
        )
        .expect("valid query");
    let dijkstra = engine
        .search(
            &space,
            start,
            &Target(goal),
            &ZeroHeuristic,
            &SearchParams::astar(),
        )
        .expect("valid query");

    let a = astar.solution().expect("a path exists");
    let d = dijkstra.solution().expect("a path exists");
    assert!((a.cost - d.cost).abs() < 1e-9, "A* is optimal");
    assert!(
        astar.stats.expanded <= dijkstra.stats.expanded,
        "the heuristic saves work"
    );
    println!(
        "A*: cost {:.3}, {} cells, {} expansions (Dijkstra: {} expansions)",
        a.cost,
        a.nodes.len(),
        astar.stats.expanded,
        dijkstra.stats.expanded
    );
}

#[test]
fn example_runs() {
    main();
}
