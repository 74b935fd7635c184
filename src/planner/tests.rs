//! The planner against an independent reference: after every map change, the held path is
//! checked on a space built from scratch (fresh layer, fresh dilation) and its cost against
//! Dijkstra there.

use super::*;
use adfa_grid_maps::{Dilation, LevelParams, ObstacleLevel};
use adfa_search_core::{AnytimeConfig, AraStar, ReplanAction, costs_agree, dijkstra};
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
                g.set_free(x, y, false).unwrap();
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
                if let Some(c) = grid.offset((x, y), dx, dy) {
                    grid.set(c, true);
                }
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
            let c = p.grid().cell(x % w, y % h).unwrap();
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

/// The improvement list of one anytime plan: ARA* and ADFA* list what a standalone ARA* on
/// the same layer finds (same ε steps, costs and bounds), AD*'s `plan_anytime` runs the
/// whole schedule down to ε = 1 and ends at Dijkstra's optimum, and a non-anytime plan
/// lists nothing.
#[test]
fn anytime_plans_report_their_improvements() {
    use adfa_search_core::{AnytimeSearch, HeuristicFactory, SearchQuery, Target};
    let grid = random_grid(60, 40, 7, 22);
    let (start, goal) = ((1u32, 1u32), (58u32, 38u32));
    let mut grid = grid;
    for (x, y) in [start, goal] {
        grid.set_free(x, y, true).unwrap();
    }
    let (s, g) = (grid.cell(1, 1).unwrap(), grid.cell(58, 38).unwrap());
    // The reference: ARA* by hand over the paper's level (FA*'s layer, point robot).
    let level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(0.0)).unwrap();
    let space = Layered::new(GridSpace::eight(&grid), &level);
    let mut ara = AraStar::<Cell, f64>::new(AnytimeConfig::new(EpsList::paper()));
    let h = GridDistanceTo.toward(&space, g);
    let mut path = Vec::new();
    ara.search_anytime(
        &space,
        SearchQuery::new(s, &Target(g), &h),
        &mut path,
        |_, _| {},
    )
    .unwrap();
    let want: Vec<(f64, f64, f64)> = ara
        .improvements()
        .iter()
        .map(|i| (i.eps, i.cost, i.bound))
        .collect();
    assert!(!want.is_empty());
    let optimum = dijkstra(&space, s, g).unwrap().path.unwrap().cost;
    for a in [Algorithm::Adfa, Algorithm::Ara] {
        let options = PlannerOptions {
            layer_costs_always: true, // ARA* over the layer too
            ..PlannerOptions::default()
        };
        let mut p = GridPlanner::new(grid.clone(), a, options).unwrap();
        let out = p.plan(start, goal).unwrap();
        let got: Vec<(f64, f64, f64)> = p
            .improvements()
            .iter()
            .map(|i| (i.eps, i.cost, i.bound))
            .collect();
        assert_eq!(got, want, "{a}");
        assert_eq!(out.cost, Some(want.last().unwrap().1), "{a}");
        assert_eq!(out.bound, want.last().unwrap().2, "{a}");
        let exps: Vec<u64> = p.improvements().iter().map(|i| i.expansions).collect();
        assert!(exps.windows(2).all(|w| w[0] <= w[1]), "{a}: {exps:?}");
        assert!(*exps.last().unwrap() <= out.stats.expanded, "{a}");
    }
    let mut ad =
        GridPlanner::new(grid.clone(), Algorithm::AdstarFa, PlannerOptions::default()).unwrap();
    let one = ad.plan(start, goal).unwrap();
    assert!(one.bound <= 2.5 && ad.improvements().len() == 1, "{one:?}");
    let out = ad.plan_anytime(start, goal).unwrap();
    let eps: Vec<f64> = ad.improvements().iter().map(|i| i.eps).collect();
    assert_eq!(eps, [2.5, 1.5, 1.0]);
    assert!(ad.improvements().iter().all(|i| i.bound <= i.eps));
    assert_eq!(out.bound, 1.0);
    assert!(costs_agree(out.cost.unwrap(), optimum, 1e-9));
    assert!(out.stats.expanded >= ad.improvements()[2].expansions);
    // `plan` again: one iteration, as before.
    ad.plan(start, goal).unwrap();
    assert_eq!(ad.improvements().len(), 1);
    let mut astar = GridPlanner::new(grid, Algorithm::Astar, PlannerOptions::default()).unwrap();
    astar.plan(start, goal).unwrap();
    assert!(astar.improvements().is_empty());
}

/// `layer_costs_always` makes A* search the layer (the same optimum as FA*); `at_least_one:
/// false` lets a zero time limit end an anytime plan without a path.
#[test]
fn layer_costs_and_first_solution_options() {
    let grid = random_grid(40, 30, 3, 20);
    let mut grid = grid;
    grid.set_free(1, 1, true).unwrap();
    grid.set_free(38, 28, true).unwrap();
    let plan = |a: Algorithm, o: PlannerOptions| {
        let mut p = GridPlanner::new(grid.clone(), a, o).unwrap();
        p.plan((1, 1), (38, 28)).unwrap()
    };
    let fa = plan(Algorithm::Fa, PlannerOptions::default()).cost.unwrap();
    let plain = plan(Algorithm::Astar, PlannerOptions::default())
        .cost
        .unwrap();
    let layered = plan(
        Algorithm::Astar,
        PlannerOptions {
            layer_costs_always: true,
            ..PlannerOptions::default()
        },
    )
    .cost
    .unwrap();
    assert!(costs_agree(layered, fa, 1e-9), "{layered} vs {fa}");
    assert!(plain < fa, "the layer adds cost here: {plain} vs {fa}");
    let zero = |at_least_one| PlannerOptions {
        time_limit: Some(Duration::ZERO),
        at_least_one,
        ..PlannerOptions::default()
    };
    for a in [Algorithm::Ara, Algorithm::Adfa, Algorithm::Adstar] {
        assert!(plan(a, zero(true)).solution().is_some(), "{a}");
        let out = plan(a, zero(false));
        assert_eq!(out.solution(), None, "{a}");
        assert!(
            matches!(
                out.status,
                adfa_search_core::SearchStatus::BudgetExhausted(_)
            ),
            "{a}"
        );
    }
}

/// A cell of another (larger) map handed to `update_at` is named by its index and this
/// map's size, not as a made-up position.
#[test]
fn a_cell_of_another_map_is_a_foreign_cell() {
    let small = GridMap::new(10, 10).unwrap();
    let big = GridMap::new(100, 100).unwrap();
    let far = big.cell(90, 90).unwrap();
    assert!(!small.contains(far));
    let mut p = GridPlanner::new(small, Algorithm::Da, PlannerOptions::default()).unwrap();
    p.plan((1, 1), (8, 8)).unwrap();
    let e = p.update_at(far).unwrap_err();
    assert_eq!(
        e,
        PlannerError::ForeignCell {
            what: "robot",
            index: far.index(),
            width: 10,
            height: 10,
        }
    );
    assert_eq!(
        e.to_string(),
        format!("robot cell index {} is outside this 10x10 map", far.index())
    );
    // The planner is unharmed: an update from one of its own cells still works.
    let own = p.path()[1];
    assert!(p.update_at(own).unwrap().solution().is_some());
}

/// AD* on a 4-connected grid, run down its whole schedule: the optimum Dijkstra finds, on a
/// valid path; and the planner shows the level it searches (for drawing) only when it has one.
#[test]
fn adstar_four_connected_plan_anytime_is_optimal() {
    let mut grid = random_grid(50, 30, 11, 15);
    grid.set_free(1, 1, true).unwrap();
    grid.set_free(48, 28, true).unwrap();
    let options = PlannerOptions {
        connectivity: Connectivity::Four,
        ..PlannerOptions::default()
    };
    let mut p = GridPlanner::new(grid.clone(), Algorithm::Adstar, options).unwrap();
    let out = p.plan_anytime((1, 1), (48, 28)).unwrap();
    let space = GridSpace::new(&grid, Connectivity::Four, MoveCosts::unit());
    let (s, g) = (grid.cell(1, 1).unwrap(), grid.cell(48, 28).unwrap());
    let opt = dijkstra(&space, s, g)
        .unwrap()
        .path
        .expect("this map has a path");
    assert_eq!(out.bound, 1.0);
    assert!(costs_agree(out.cost.unwrap(), opt.cost, 1e-9));
    let walked = path_cost(&space, p.path()).unwrap();
    assert!(costs_agree(walked, opt.cost, 1e-9));
    assert_eq!((p.path()[0], *p.path().last().unwrap()), (s, g));
    assert!(out.stats.expanded >= p.improvements()[2].expansions);
    assert!(p.level().is_none());
    let fa = GridPlanner::new(grid, Algorithm::Fa, PlannerOptions::default()).unwrap();
    assert!(fa.level().is_some());
}

/// `adstar_fresh_fallback` reaches AD*: a wall across the whole straight path costs more to
/// repair than the open map's first iteration did, so AD* plans afresh with the fallback and
/// repairs without it; both paths avoid the wall and the ε = 1 results equal Dijkstra's.
#[test]
fn adstar_fresh_fallback_option_reaches_the_replanner() {
    let mut wall = ChangeSet::default();
    for y in 0..29 {
        wall.block(20, y);
    }
    for fallback in [true, false] {
        let options = PlannerOptions {
            adstar_fresh_fallback: fallback,
            ..PlannerOptions::default()
        };
        let grid = GridMap::new(40, 30).unwrap();
        let mut p = GridPlanner::new(grid, Algorithm::Adstar, options).unwrap();
        p.plan((1, 15), (38, 15)).unwrap();
        assert_eq!(p.apply(&wall).unwrap(), 29);
        let out = p.update((1, 15)).unwrap();
        let want = if fallback {
            ReplanAction::Full
        } else {
            ReplanAction::Repaired
        };
        assert_eq!(out.action, want, "fallback {fallback}");
        let mut last = out;
        while last.bound > 1.0 {
            last = p.update((1, 15)).unwrap();
        }
        let space = GridSpace::eight(p.grid());
        let (s, g) = (
            p.grid().cell(1, 15).unwrap(),
            p.grid().cell(38, 15).unwrap(),
        );
        let opt = dijkstra(&space, s, g).unwrap().path.unwrap();
        assert!(costs_agree(last.cost.unwrap(), opt.cost, 1e-9));
        assert!(costs_agree(
            path_cost(&space, p.path()).unwrap(),
            opt.cost,
            1e-9
        ));
    }
}
