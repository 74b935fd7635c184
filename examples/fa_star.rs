//! FA*: dilate obstacles by the body's inscribed radius and add the paper's obstacle level F,
//! so the path keeps off walls without closing narrow passages.
//!
//! Run: `cargo run --example fa_star`

use adfa::core::{Engine, Layered, SearchParams, Target};
use adfa::footprint::Footprint;
use adfa::grid::{GridMap, GridSpace, LevelParams, ObstacleLevel, Octile, min_clearance};

fn main() {
    // 6 m × 3 m room at 0.1 m cells with a pillar row and a door.
    let mut grid = GridMap::new(60, 30).unwrap();
    for y in 0..30 {
        if !(12..18).contains(&y) {
            grid.set_free(30, y, false).unwrap();
        }
    }
    for x in 10..20 {
        grid.set_free(x, 8, false).unwrap();
    }
    let body = Footprint::new(0.6, 0.3, 0.1).unwrap(); // a 0.6 m × 0.3 m quadruped
    let (start, goal) = (
        grid.free_cell(5, 5).unwrap(),
        grid.free_cell(55, 25).unwrap(),
    );

    // Point A* on the raw map: the reference.
    let plain = GridSpace::eight(&grid);
    let mut engine = Engine::new();
    let a = engine
        .search(
            &plain,
            start,
            &Target(goal),
            &Octile::new(&plain, goal),
            &SearchParams::astar(),
        )
        .unwrap();
    let a = a.solution().unwrap().clone();

    // FA*: dilation by the inscribed radius + F0/F1 rings (paper defaults, in unit costs).
    let level =
        ObstacleLevel::<f64>::new(&grid, LevelParams::unit(body.inscribed_cells())).unwrap();
    let dilated = level.dilated_map(&grid);
    let inner = GridSpace::eight(&dilated);
    let fa_space = Layered::new(inner, &level);
    let fa = engine
        .search(
            &fa_space,
            start,
            &Target(goal),
            &Octile::new(&inner, goal),
            &SearchParams::astar(),
        )
        .unwrap();
    let fa = fa
        .solution()
        .expect("the door is wider than the body")
        .clone();

    assert!(
        fa.nodes.iter().all(|&c| !level.is_dilated(c)),
        "FA* never enters a dilated cell"
    );
    let (ca, cf) = (
        min_clearance(&grid, &a.nodes, 0.1),
        min_clearance(&grid, &fa.nodes, 0.1),
    );
    assert!(cf > ca, "FA* keeps further from the walls");
    println!("A*:  {} cells, min clearance {ca:.2} m", a.nodes.len());
    println!(
        "FA*: {} cells, min clearance {cf:.2} m (cost with F: {:.2})",
        fa.nodes.len(),
        fa.cost
    );
}

#[test]
fn example_runs() {
    main();
}
