//! DFA*: the splicing replanner (DA*) over the FA* obstacle level, as a robot uses it. The
//! robot walks; an obstacle appears on its path; the planner updates the map and the layer
//! locally and DFA* splices from a relay point instead of planning from scratch.
//!
//! Run: `cargo run --example dfa_star`

use adfa::grid::{ChangeSet, GridMap};
use adfa::planner::{Algorithm, GridPlanner, PlannerOptions};

fn main() {
    let mut grid = GridMap::new(60, 40).unwrap();
    for y in 5..35 {
        grid.set_free(30, y, false).unwrap(); // a wall with gaps at the top and bottom
    }
    // The paper's obstacle level (F0 = 1.5, F1 = 0.5, two rings) is the default layer.
    let mut dfa = GridPlanner::new(grid, Algorithm::Dfa, PlannerOptions::default()).unwrap();
    let first = dfa.plan((5, 20), (55, 20)).unwrap();
    println!(
        "initial plan: cost {:.2}, {} expansions",
        first.cost.unwrap(),
        first.stats.expanded
    );

    // Walk 10 cells, then a blob appears 5 cells ahead on the path.
    let robot = dfa.path_xy()[10];
    let (bx, by) = dfa.path_xy()[15];
    let mut blob = ChangeSet::default();
    for dy in 0..3 {
        for dx in 0..3 {
            blob.block(bx + dx - 1, by + dy - 1);
        }
    }
    dfa.apply(&blob).unwrap(); // map, layer (locally) and the changed cells, in one call
    let spliced = dfa.update(robot).unwrap();

    let path = dfa.path_xy();
    assert_eq!(path.first(), Some(&robot));
    assert_eq!(path.last(), Some(&(55, 20)));
    let walked = dfa
        .path_cost()
        .expect("the spliced path is valid on the new map");
    assert!((walked - spliced.cost.unwrap()).abs() < 1e-9);
    println!(
        "after the blob: {:?} from relay {:?}, cost {:.2}, {} expansions, {:.1} m",
        spliced.action,
        spliced.relay.map(|c| dfa.grid().xy(c)),
        walked,
        spliced.stats.expanded,
        dfa.path_length_m()
    );
}

#[test]
fn example_runs() {
    main();
}
