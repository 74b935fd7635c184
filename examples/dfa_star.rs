//! DFA*: the splicing replanner (DA*) over a space carrying the FA* obstacle level. The robot
//! walks; an obstacle appears on its path; the layer updates locally and the replanner splices
//! from a relay point instead of planning from scratch.
//!
//! Run: `cargo run --example dfa_star`

use adfa::core::replan::RelayRule;
use adfa::core::{BestFirst, Layered, Replanner, Splicing, path_cost};
use adfa::grid::{
    Cell, CellLayer, ChangeSet, GridMap, GridSpace, LevelParams, ObstacleLevel, Octile,
};

fn main() {
    let mut grid = GridMap::new(60, 40).unwrap();
    for y in 5..35 {
        grid.set_free(30, y, false).unwrap(); // a wall with gaps at the top and bottom
    }
    let mut level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(0.0)).unwrap();
    let (start, goal) = (
        grid.free_cell(5, 20).unwrap(),
        grid.free_cell(55, 20).unwrap(),
    );

    // The replanner: A* inside, the paper's relay rule (min f among the turning points).
    let heuristic = |space: &Layered<GridSpace<'_, f64>, &ObstacleLevel<f64>>, target: Cell| {
        Octile::new(&space.inner, target)
    };
    let mut dfa = Splicing::new(BestFirst::astar(), RelayRule::MinF, heuristic);
    let first = {
        let space = Layered::new(GridSpace::eight(&grid), &level);
        dfa.plan(&space, start, goal).unwrap()
    };
    println!(
        "initial plan: cost {:.2}, {} expansions",
        first.cost.unwrap(),
        first.stats.expanded
    );

    // Walk 10 cells, then a blob appears 5 cells ahead on the path.
    let robot = dfa.path()[10];
    let (bx, by) = grid.xy(dfa.path()[15]);
    let mut blob = ChangeSet::default();
    for dy in 0..3 {
        for dx in 0..3 {
            blob.block(bx + dx - 1, by + dy - 1);
        }
    }
    let applied = blob.apply(&mut grid).unwrap();
    let update = level.update(&grid, &applied).unwrap(); // local re-computation only
    let mut changed: Vec<Cell> = update.changed.clone();
    changed.extend(
        applied
            .iter()
            .map(|c| grid.cell(i64::from(c.x), i64::from(c.y)).unwrap()),
    );

    let space = Layered::new(GridSpace::eight(&grid), &level);
    let spliced = dfa.update(&space, robot, &changed).unwrap();
    let path = dfa.path();
    assert_eq!(path.first(), Some(&robot));
    assert_eq!(path.last(), Some(&goal));
    let walked = path_cost(&space, path).expect("the spliced path is valid on the new map");
    assert!((walked - spliced.cost.unwrap()).abs() < 1e-9);
    println!(
        "after the blob: {:?} from relay {:?}, cost {:.2}, {} expansions ({} cells recomputed by the layer)",
        spliced.action,
        spliced.relay.map(|c| grid.xy(c)),
        walked,
        spliced.stats.expanded,
        update.recomputed()
    );
}

#[test]
fn example_runs() {
    main();
}
