//! ADFA*: splicing (DA*) ∘ anytime ARA* ∘ the FA* obstacle level. Each update gets a time
//! slice; ε falls 2.5 → 1.5 → 1 and the best path within the slice is kept.
//!
//! Run: `cargo run --example adfa_star`

use adfa::core::replan::RelayRule;
use adfa::core::{
    AnytimeConfig, AnytimeSearch, AraStar, Budget, EpsList, Layered, Replanner, SearchQuery,
    Splicing, Target, path_cost,
};
use adfa::grid::{
    Cell, CellLayer, ChangeSet, GridMap, GridSpace, LevelParams, ObstacleLevel, Octile,
};
use std::time::Duration;

fn main() {
    let mut grid = GridMap::new(80, 50).unwrap();
    for x in (10..70).step_by(12) {
        for y in 0..42 {
            grid.set_free(x + (y % 3), y + (x / 12) % 8, false).unwrap();
        }
    }
    let mut level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(0.0)).unwrap();
    let (start, goal) = (
        grid.free_cell(2, 45).unwrap(),
        grid.free_cell(77, 2).unwrap(),
    );

    // One anytime plan, reporting every improvement with its proven bound.
    let space = Layered::new(GridSpace::eight(&grid), &level);
    let schedule: EpsList = "2.5,1.5,1".parse().unwrap();
    let mut ara = AraStar::new(AnytimeConfig::new(schedule.clone()));
    let h = Octile::new(&space.inner, goal);
    let result = ara
        .run(
            &space,
            SearchQuery::new(start, &Target(goal), &h)
                .within(&Budget::unlimited().with_time_limit(Duration::from_secs(5))),
        )
        .unwrap();
    for imp in &result.improvements {
        println!(
            "eps {:.1}: cost {:.2}, bound {:.3}, {} expansions",
            imp.eps, imp.cost, imp.bound, imp.expansions
        );
    }
    assert!(
        result
            .improvements
            .windows(2)
            .all(|w| w[1].cost <= w[0].cost)
    );

    // ADFA*: the splicing replanner with ARA* inside (always a first solution), 20 ms per
    // update: the relative limit is resolved when each plan/update call starts.
    let config = AnytimeConfig::new(schedule).with_at_least_one_solution(true);
    let heuristic =
        |s: &Layered<GridSpace<'_, f64>, &ObstacleLevel<f64>>, t: Cell| Octile::new(&s.inner, t);
    let mut adfa = Splicing::new(AraStar::new(config), RelayRule::MinF, heuristic)
        .with_budget(Budget::unlimited().with_time_limit(Duration::from_millis(20)));
    adfa.plan(&space, start, goal).unwrap();

    // An obstacle appears ahead of the robot; the layer updates locally; ADFA* splices.
    let robot = adfa.path()[8];
    let (bx, by) = grid.xy(adfa.path()[14]);
    let mut blob = ChangeSet::default();
    blob.block(bx, by);
    blob.block(bx + 1, by);
    blob.block(bx, by + 1);
    let applied = blob.apply(&mut grid).unwrap();
    let mut changed = level.update(&grid, &applied).unwrap().changed;
    changed.extend(
        applied
            .iter()
            .map(|c| grid.cell(i64::from(c.x), i64::from(c.y)).unwrap()),
    );
    let space = Layered::new(GridSpace::eight(&grid), &level);
    let o = adfa.update(&space, robot, &changed).unwrap();
    let cost = path_cost(&space, adfa.path()).expect("valid on the new map");
    println!(
        "ADFA* update: {:?}, cost {:.2}, {} expansions",
        o.action, cost, o.stats.expanded
    );
    assert_eq!(adfa.path().last(), Some(&goal));
}

#[test]
fn example_runs() {
    main();
}
