//! Exact rectangular-footprint planning on an (x, y, θ) lattice: 16 headings, forward moves
//! and turns in place, every pose checked against the body (parry2d), with a cost layer on top.
//!
//! Run: `cargo run --example footprint_lattice`

use adfa::core::{Engine, Layered, SearchParams};
use adfa::footprint::{
    CellGoal, Footprint, LatticeCosts, LatticePose, LatticeSpace, OnCell, PoseChecker,
};
use adfa::grid::{GridMap, LevelParams, ObstacleLevel};

fn main() {
    // A corridor 0.5 m wide: the 0.6 m × 0.3 m body passes lengthwise only.
    let mut grid = GridMap::new(40, 20).unwrap();
    for x in 0..40 {
        for y in 0..20 {
            let in_corridor = (8..13).contains(&y) || !(8..32).contains(&x);
            if !in_corridor {
                grid.set_free(x, y, false).unwrap();
            }
        }
    }
    let body = Footprint::new(0.6, 0.3, 0.1).unwrap();
    let checker = PoseChecker::new(&grid, &body).unwrap();
    let lattice = LatticeSpace::new(&grid, &checker, LatticeCosts::unit(0.25)).unwrap();
    let level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(0.0)).unwrap();
    let space = Layered::new(lattice, OnCell(&level));

    let start = LatticePose {
        cell: grid.free_cell(3, 10).unwrap(),
        heading: 4,
    };
    let goal = grid.free_cell(36, 10).unwrap();
    let r = Engine::new()
        .search(
            &space,
            start,
            &CellGoal(goal),
            &lattice.euclidean(goal),
            &SearchParams::astar(),
        )
        .unwrap();
    let path = r.solution().expect("the corridor is passable lengthwise");
    let turns = path
        .nodes
        .windows(2)
        .filter(|w| w[0].cell == w[1].cell)
        .count();
    assert!(
        turns > 0,
        "the robot starts facing sideways and must turn to enter"
    );
    assert!(
        path.nodes
            .iter()
            .all(|p| checker.pose_free(p.cell, usize::from(p.heading)))
    );
    println!(
        "lattice path: {} poses, {turns} turns in place, cost {:.2}, {} expansions",
        path.nodes.len(),
        path.cost,
        r.stats.expanded
    );
}

#[test]
fn example_runs() {
    main();
}
