//! D* Lite: after every update its path is valid and exactly as cheap as a fresh Dijkstra.

mod replan_common;

use adfa_search_core::{
    DStarLite, Layered, ReplanAction, ReplanError, Replanner, SearchStatus, costs_agree, dijkstra,
    path_cost,
};
use proptest::prelude::*;
use replan_common::{Grid, Rng, octile_to, random_grid, random_layer, random_layer_changes};

fn optimum<S: adfa_search_core::DenseSpace<Node = usize, Cost = f64>>(
    space: &S,
    from: usize,
    goal: usize,
) -> Option<f64> {
    dijkstra(space, from, goal)
        .unwrap()
        .solution()
        .map(|p| p.cost)
}

fn check_against_dijkstra<S, R>(
    space: &S,
    replanner: &R,
    cost: Option<f64>,
    robot: usize,
    goal: usize,
) -> Result<(), TestCaseError>
where
    S: adfa_search_core::DenseSpace<Node = usize, Cost = f64>,
    R: Replanner<S>,
{
    let opt = optimum(space, robot, goal);
    prop_assert_eq!(
        cost.is_some(),
        opt.is_some(),
        "cost {:?} vs optimum {:?}",
        cost,
        opt
    );
    if let (Some(c), Some(o)) = (cost, opt) {
        prop_assert!(costs_agree(c, o, 1e-9), "D* Lite {} vs Dijkstra {}", c, o);
        let p = replanner.path();
        prop_assert_eq!(p.first(), Some(&robot));
        prop_assert_eq!(p.last(), Some(&goal));
        let walked = path_cost(space, p);
        prop_assert!(
            walked.is_some_and(|w| costs_agree(w, c, 1e-9)),
            "path {:?}",
            p
        );
    } else {
        prop_assert!(replanner.path().is_empty());
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    /// Walls appear (mostly on the path, sometimes on the goal) and vanish; the robot walks.
    #[test]
    fn dstar_lite_matches_dijkstra_after_every_update(seed in any::<u64>()) {
        plain_case(seed)?;
    }

    /// Entry costs change (a cost layer), including cells becoming impassable.
    #[test]
    fn dstar_lite_on_a_changing_cost_layer(seed in any::<u64>()) {
        layer_case(seed)?;
    }
}

fn plain_case(seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (mut grid, start, goal) = random_grid(&mut rng, 13, 11, 0.2);
    let mut d = DStarLite::new(octile_to);
    let out = d.plan(&grid, start, goal).unwrap();
    check_against_dijkstra(&grid, &d, out.cost, start, goal)?;
    let mut robot = start;
    for _ in 0..14 {
        let path = d.path().to_vec();
        if path.len() > 1 {
            robot = path[(1 + rng.below(3)).min(path.len() - 1)];
        }
        if robot == goal {
            break;
        }
        let mut changed = Vec::new();
        for _ in 0..rng.below(4) {
            let cell = if path.len() > 2 && rng.chance(0.6) {
                path[rng.below(path.len())]
            } else {
                rng.below(grid.w * grid.h)
            };
            if cell != robot {
                grid.free[cell] = !grid.free[cell];
                changed.push(cell);
            }
        }
        let out = d.update(&grid, robot, &changed).unwrap();
        prop_assert_eq!(out.action, ReplanAction::Repaired);
        check_against_dijkstra(&grid, &d, out.cost, robot, goal)?;
    }
    Ok(())
}

fn layer_case(seed: u64) -> Result<(), TestCaseError> {
    let mut rng = Rng::new(seed);
    let (grid, start, goal) = random_grid(&mut rng, 12, 10, 0.1);
    let mut layer = random_layer(&mut rng, grid.w * grid.h);

    let factory =
        |s: &Layered<&Grid, &dyn Fn(usize) -> Option<f64>>, t: usize| octile_to(s.inner, t);
    let mut d = DStarLite::new(factory);
    let out = {
        let l = |i: usize| layer[i];
        let space = Layered::new(&grid, &l as &dyn Fn(usize) -> Option<f64>);
        let out = d.plan(&space, start, goal).unwrap();
        check_against_dijkstra(&space, &d, out.cost, start, goal)?;
        out
    };
    let mut robot = start;
    let _ = out;
    for _ in 0..12 {
        let path = d.path().to_vec();
        if path.len() > 1 {
            robot = path[1.min(path.len() - 1)];
        }
        if robot == goal {
            break;
        }
        let changed = random_layer_changes(&mut rng, &mut layer, &path, robot);
        let l = |i: usize| layer[i];

        let space = Layered::new(&grid, &l as &dyn Fn(usize) -> Option<f64>);
        let out = d.update(&space, robot, &changed).unwrap();
        check_against_dijkstra(&space, &d, out.cost, robot, goal)?;
    }
    Ok(())
}

#[test]
fn plain_regression() {
    plain_case(2732864886196482199).unwrap();
}

#[test]
fn layer_regression() {
    layer_case(14419190146696922614).unwrap();
}

#[test]
fn local_change_repairs_with_few_expansions() {
    // A cup open toward the start: A* from scratch fills it on every search, D* Lite keeps
    // its g values and repairs only around a small wall that appears ahead of the robot.
    let mut grid = Grid::open(60, 40);
    for y in 10..=30 {
        let c = grid.at(40, y);
        grid.free[c] = false;
    }
    for x in 28..=40 {
        for y in [10, 30] {
            let c = grid.at(x, y);
            grid.free[c] = false;
        }
    }
    let (start, goal) = (grid.at(5, 20), grid.at(55, 20));
    let mut d = DStarLite::new(octile_to);
    let first = d.plan(&grid, start, goal).unwrap();
    assert!(costs_agree(
        first.cost.unwrap(),
        optimum(&grid, start, goal).unwrap(),
        1e-12
    ));
    let robot = d.path()[5];
    let ahead = d.path()[10];
    let (ax, ay) = grid.xy(ahead);
    let wall: Vec<usize> = (ay - 1..=ay + 1).map(|y| grid.at(ax, y)).collect();
    for &c in &wall {
        grid.free[c] = false;
    }
    let out = d.update(&grid, robot, &wall).unwrap();
    let opt = optimum(&grid, robot, goal).unwrap();
    assert!(costs_agree(out.cost.unwrap(), opt, 1e-12));
    let fresh = adfa_search_core::astar(&grid, robot, goal, octile_to(&grid, goal)).unwrap();
    assert!(
        out.stats.expanded * 3 < fresh.stats.expanded,
        "repair {} vs fresh A* {}",
        out.stats.expanded,
        fresh.stats.expanded
    );
}

#[test]
fn goal_blocked_then_freed_and_errors() {
    let mut grid = Grid::open(6, 6);
    let mut d = DStarLite::new(octile_to);
    assert_eq!(d.update(&grid, 0, &[]), Err(ReplanError::NotPlanned));
    assert!(matches!(
        d.plan(&grid, 0, 99),
        Err(ReplanError::InvalidGoal(_))
    ));
    let goal = grid.at(5, 5);
    d.plan(&grid, 0, goal).unwrap();
    grid.free[goal] = false;
    let out = d.update(&grid, 0, &[goal]).unwrap();
    assert_eq!(out.status, SearchStatus::NoPath);
    assert!(d.path().is_empty());
    grid.free[goal] = true;
    let out = d.update(&grid, 1, &[goal]).unwrap();
    assert!(costs_agree(
        out.cost.unwrap(),
        optimum(&grid, 1, goal).unwrap(),
        1e-12
    ));
    grid.free[1] = false;
    assert!(matches!(
        d.update(&grid, 1, &[1]),
        Err(ReplanError::InvalidRobot(_))
    ));
    // Planning a goal that starts blocked: no path until it is freed.
    let mut d = DStarLite::new(octile_to);
    grid.free[1] = true;
    grid.free[goal] = false;
    assert_eq!(d.plan(&grid, 0, goal).unwrap().cost, None);
    grid.free[goal] = true;
    assert!(d.update(&grid, 0, &[goal]).unwrap().cost.is_some());
}
