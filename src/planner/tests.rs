//! The planner against an independent reference: after every map change, the held path is
//! checked on a space built from scratch (fresh layer, fresh dilation) and its cost against
//! Dijkstra there.

use super::*;
use adfa_grid_maps::{Dilation, LevelParams, ObstacleLevel};
use adfa_search_core::{costs_agree, dijkstra};
use proptest::prelude::*;

/// Dijkstra's optimum from `from` to `goal` on a space built from scratch for `grid`.
fn oracle(
    grid: &GridMap,
    algorithm: Algorithm,
    radius: f64,
    path: &[Cell],
    from: Cell,
    goal: Cell,
) -> (Option<f64>, Option<f64>) {
    let g = grid;
    if algorithm.uses_layer() {
        let level = ObstacleLevel::<f64>::new(g, LevelParams::unit(radius)).unwrap();
        let space = Layered::new(GridSpace::eight(g), &level);
        let opt = dijkstra(&space, from, goal).unwrap().path.map(|p| p.cost);
        (opt, path_cost(&space, path))
    } else {
        let dilation = Dilation::new(g, radius).unwrap();
        let space = Layered::new(GridSpace::eight(g), &dilation);
        let opt = dijkstra(&space, from, goal).unwrap().path.map(|p| p.cost);
        (opt, path_cost(&space, path))
    }
}

fn is_optimal(a: Algorithm) -> bool {
    matches!(
        a,
        Algorithm::Astar
            | Algorithm::Dijkstra
            | Algorithm::Fa
            | Algorithm::Ara
            | Algorithm::DstarLite
    )
}

fn random_grid(w: u32, h: u32, seed: u64, density: u64) -> GridMap {
    let mut g = GridMap::new(w, h).unwrap();
    let mut s = seed;
    for y in 0..h {
        for x in 0..w {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            if (s >> 33) % 100 < density {
                g.set_free(i64::from(x), i64::from(y), false).unwrap();
            }
        }
    }
    g
}

/// Runs one mission: plan, then walk `rounds` ticks of 2 cells with `blobs` changes each,
/// checking every held path against the oracle.
fn mission(algorithm: Algorithm, radius_m: f64, seed: u64, events: &[(u32, u32, bool)]) {
    let (w, h) = (24, 16);
    let mut grid = random_grid(w, h, seed, 12);
    let (start, goal) = ((1, 1), (w - 2, h - 2));
    for (x, y) in [start, goal] {
        for dy in -2i64..=2 {
            for dx in -2i64..=2 {
                let _ = grid.set_free(i64::from(x) + dx, i64::from(y) + dy, true);
            }
        }
    }
    let options = PlannerOptions {
        body: if radius_m > 0.0 {
            Body::Disc(radius_m)
        } else {
            Body::Point
        },
        ..PlannerOptions::default()
    };
    let mut p = GridPlanner::new(grid, algorithm, options).unwrap();
    let radius = p.radius_cells();
    let out = p.plan(start, goal).unwrap();
    let goal_cell = p.goal().unwrap();
    let mut robot = p.grid().cell(1, 1).unwrap();
    let check = |p: &GridPlanner, robot: Cell, reported: Option<f64>, bound: f64| {
        let (opt, walked) = oracle(p.grid(), algorithm, radius, p.path(), robot, goal_cell);
        match opt {
            None => assert!(
                p.path().is_empty() || reported.is_none(),
                "{algorithm}: path to an unreachable goal"
            ),
            Some(o) => {
                let c = reported.expect("a reachable goal is found without a time limit");
                assert_eq!(p.path().first(), Some(&robot), "{algorithm}");
                assert_eq!(p.path().last(), Some(&goal_cell), "{algorithm}");
                let walked = walked.expect("the held path is valid on a space built from scratch");
                assert!(
                    costs_agree(walked, c, 1e-9),
                    "{algorithm}: reported {c}, walked {walked}"
                );
                if is_optimal(algorithm) {
                    assert!(
                        costs_agree(c, o, 1e-9),
                        "{algorithm}: cost {c}, optimum {o}"
                    );
                } else {
                    assert!(c >= o - 1e-9, "{algorithm}: cost {c} below the optimum {o}");
                }
                if algorithm == Algorithm::Wastar {
                    assert!(c <= 2.5 * o + 1e-9);
                }
                // AD* runs one iteration per call: its path holds its proven bound.
                assert!(
                    c <= bound * o * (1.0 + 1e-9),
                    "{algorithm}: cost {c} above {bound} x {o}"
                );
            }
        }
    };
    check(&p, robot, out.cost, out.bound);
    for chunk in events.chunks(3) {
        if p.path().len() > 2 {
            robot = p.path()[2];
        }
        if robot == goal_cell {
            break;
        }
        let mut changes = ChangeSet::default();
        for &(x, y, block) in chunk {
            let c = p.grid().cell(i64::from(x % w), i64::from(y % h)).unwrap();
            if c == robot || c == goal_cell {
                continue;
            }
            let (x, y) = p.grid().xy(c);
            if block {
                changes.block(x, y)
            } else {
                changes.free(x, y)
            }
        }
        // The robot may now stand inside the dilation of a new obstacle: the replanners
        // still start from it (it is the robot's real position) and step out.
        p.apply(&changes).unwrap();
        let out = p.update_at(robot).unwrap();
        check(&p, robot, out.cost, out.bound);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(12))]
    #[test]
    fn every_algorithm_holds_a_valid_path_checked_against_dijkstra_after_each_change(
        seed in any::<u64>(),
        radius in prop_oneof![Just(0.0), Just(1.2)],
        events in proptest::collection::vec((0u32..24, 0u32..16, any::<bool>()), 0..30),
    ) {
        for a in Algorithm::ALL {
            mission(a, radius, seed, &events);
        }
    }
}

#[test]
fn bad_input_is_a_typed_error() {
    let grid = GridMap::new(10, 10).unwrap();
    let opts = |f: fn(&mut PlannerOptions)| {
        let mut o = PlannerOptions::default();
        f(&mut o);
        o
    };
    for o in [
        opts(|o| o.frame.resolution = 0.0),
        opts(|o| o.frame.resolution = f64::NAN),
        opts(|o| o.body = Body::Disc(-1.0)),
        opts(|o| o.weight = 0.5),
    ] {
        let e = GridPlanner::new(grid.clone(), Algorithm::Astar, o).unwrap_err();
        assert!(matches!(e, PlannerError::InvalidParameter { .. }), "{e}");
    }
    let mut p = GridPlanner::new(grid.clone(), Algorithm::Da, PlannerOptions::default()).unwrap();
    assert_eq!(p.update((1, 1)), Err(PlannerError::NotPlanned));
    let e = p.plan((10, 0), (1, 1)).unwrap_err();
    assert!(
        e.to_string().contains("start (10, 0) is outside the map"),
        "{e}"
    );
    let mut walled = grid.clone();
    walled.set_free(5, 5, false).unwrap();
    let mut p = GridPlanner::new(
        walled,
        Algorithm::Astar,
        PlannerOptions {
            body: Body::Disc(1.5),
            ..PlannerOptions::default()
        },
    )
    .unwrap();
    let e = p.plan((1, 1), (5, 6)).unwrap_err();
    assert!(e.to_string().contains("goal (5, 6) is too close"), "{e}");
    let mut far = ChangeSet::default();
    far.block(40, 2);
    assert!(matches!(p.apply(&far), Err(PlannerError::Grid(_))));
}

#[test]
fn path_in_metres_follows_the_frame() {
    let grid = GridMap::new(8, 4).unwrap();
    let opts = PlannerOptions {
        frame: MapFrame {
            resolution: 0.5,
            x: 10.0,
            y: -2.0,
            yaw: 0.0,
        },
        ..PlannerOptions::default()
    };
    let mut p = GridPlanner::new(grid, Algorithm::Astar, opts).unwrap();
    p.plan((0, 3), (7, 3)).unwrap();
    let m = p.path_m();
    assert_eq!(m.len(), 8);
    assert_eq!(m[0], (10.25, -1.75));
    assert_eq!(m[7], (13.75, -1.75));
    assert!((p.path_length_m() - 3.5).abs() < 1e-12);
}
