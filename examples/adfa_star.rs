//! ADFA*: anytime ARA* under the paper's splicing, over the FA* obstacle level. First one
//! anytime plan with every improvement and its proven bound (the composition underneath),
//! then ADFA* as a robot planner with a 20 ms slice per update, and AD* beside it.
//!
//! Run: `cargo run --example adfa_star`

use adfa::core::{
    AnytimeConfig, AnytimeSearch, AraStar, Budget, EpsList, Layered, SearchQuery, Target,
};
use adfa::grid::{ChangeSet, GridMap, GridSpace, LevelParams, ObstacleLevel, Octile};
use adfa::planner::{Algorithm, GridPlanner, PlannerOptions};
use std::time::Duration;

fn main() {
    let mut grid = GridMap::new(80, 50).unwrap();
    for x in (10..70).step_by(12) {
        for y in 0..42 {
            grid.set_free(x + (y % 3), y + (x / 12) % 8, false).unwrap();
        }
    }
    let (start, goal) = (
        grid.free_cell(2, 45).unwrap(),
        grid.free_cell(77, 2).unwrap(),
    );

    // One anytime plan, reporting every improvement with its proven bound.
    let level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(0.0)).unwrap();
    let space = Layered::new(GridSpace::eight(&grid), &level);
    let schedule: EpsList = "2.5,1.5,1".parse().unwrap();
    let mut ara = AraStar::new(AnytimeConfig::new(schedule));
    let h = Octile::new(&space.inner, goal);
    let budget = Budget::unlimited().with_time_limit(Duration::from_secs(5));
    let target = Target(goal);
    let query = SearchQuery::new(start, &target, &h).within(&budget);
    let result = ara.run(&space, query).unwrap();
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

    // ADFA* and AD* as robot planners, 20 ms per plan/update call (resolved when each call
    // starts). An obstacle appears ahead of the robot; both replan.
    for algorithm in [Algorithm::Adfa, Algorithm::AdstarFa] {
        let options = PlannerOptions {
            time_limit: Some(Duration::from_millis(20)),
            ..PlannerOptions::default()
        };
        let mut planner = GridPlanner::new(grid.clone(), algorithm, options).unwrap();
        planner.plan((2, 45), (77, 2)).unwrap();
        let robot = planner.path_xy()[8];
        let (bx, by) = planner.path_xy()[14];
        let mut blob = ChangeSet::default();
        blob.block(bx, by);
        blob.block(bx + 1, by);
        blob.block(bx, by + 1);
        planner.apply(&blob).unwrap();
        let o = planner.update(robot).unwrap();
        let cost = planner.path_cost().expect("valid on the new map");
        println!(
            "{algorithm} update: {:?}, cost {cost:.2}, proven bound {}, {} expansions",
            o.action, o.bound, o.stats.expanded
        );
        assert_eq!(planner.path_xy().last(), Some(&(77, 2)));
    }
}

#[test]
fn example_runs() {
    main();
}
