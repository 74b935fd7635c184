//! The grid planner's exact body models (`BodyModel::Exact`, `BodyModel::Lattice`) against
//! independent references: every plan and every update's cost against a hand-written
//! Dijkstra over a lattice built from scratch on the changed map (fresh checker, fresh
//! layer), and every pose path against the footprint crate's polygon oracle (polygon
//! clipping, sharing no code with the crate).

#[path = "../footprint/tests/common/mod.rs"]
mod common;

use adfa::footprint::{
    Footprint, LatticeCosts, LatticePose, LatticeSpace, OnCell, PoseChecker, heading_angle,
};
use adfa::grid::{ChangeSet, Connectivity, GridMap, LevelParams, ObstacleLevel};
use adfa::planner::{
    Algorithm, Body, BodyModel, GridPlanner, LayerChoice, MapFrame, PlannerError, PlannerOptions,
};
use adfa_search_core::{DenseSpace, Layered, SearchSpace, costs_agree};
use common::Rng;
use proptest::prelude::*;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

const RES: f64 = 0.1;

fn footprint() -> Footprint {
    Footprint::new(0.4, 0.2, RES).unwrap() // 4 × 2 cells
}

fn options(model: BodyModel) -> PlannerOptions {
    PlannerOptions {
        body: Body::Footprint(footprint()),
        body_model: model,
        frame: MapFrame::with_resolution(RES),
        ..PlannerOptions::default()
    }
}

/// Dijkstra's optimum from `from` to `goal` over `s` (its own heap of (cost bits, dense
/// index): non-negative costs order as their bits; nothing shared with the library's
/// engine).
fn dijkstra<S: DenseSpace<Node = LatticePose, Cost = f64>>(
    s: &S,
    from: LatticePose,
    goal: LatticePose,
) -> Option<f64> {
    if !s.is_valid_node(from) || !s.is_valid_node(goal) {
        return None;
    }
    let mut dist = vec![f64::INFINITY; s.node_bound()];
    let mut heap = BinaryHeap::from([Reverse((0u64, s.index(from)))]);
    dist[s.index(from)] = 0.0;
    let mut out = Vec::new();
    while let Some(Reverse((bits, i))) = heap.pop() {
        let d = f64::from_bits(bits);
        if d > dist[i] {
            continue;
        }
        if s.node(i) == goal {
            return Some(d);
        }
        out.clear();
        s.successors(s.node(i), &mut out);
        for &(m, c) in &out {
            let (j, nd) = (s.index(m), d + c);
            if nd < dist[j] {
                dist[j] = nd;
                heap.push(Reverse((nd.to_bits(), j)));
            }
        }
    }
    None
}

/// The optimum on a lattice built from scratch for `grid` (the "F" algorithms under a fresh
/// obstacle level dilated by the body's inscribed radius, as the planner's default layer).
fn reference(
    grid: &GridMap,
    model: BodyModel,
    algorithm: Algorithm,
    from: LatticePose,
    goal: LatticePose,
    path: &[LatticePose],
) -> (Option<f64>, Option<f64>) {
    let fp = footprint();
    let checker = PoseChecker::new(grid, &fp).unwrap();
    let costs = LatticeCosts::unit(0.25);
    let lattice = match model {
        BodyModel::Exact => LatticeSpace::eight_headings(grid, &checker, costs)
            .unwrap()
            .with_unheaded_starts(),
        _ => LatticeSpace::new(grid, &checker, costs).unwrap(),
    };
    let r = if algorithm.uses_layer() {
        fp.inscribed_cells()
    } else {
        0.0
    };
    let level = ObstacleLevel::<f64>::new(grid, LevelParams::unit(r)).unwrap();
    let none = |_: adfa::grid::Cell| Some(0.0);
    if algorithm.uses_layer() {
        let s = Layered::new(lattice, OnCell(&level));
        (dijkstra(&s, from, goal), walk(&s, path))
    } else {
        let s = Layered::new(lattice, OnCell(none));
        (dijkstra(&s, from, goal), walk(&s, path))
    }
}

/// The cost of `path` as a walk of edges of `s` (`None`: some step is not an edge).
fn walk<S: SearchSpace<Node = LatticePose, Cost = f64>>(
    s: &S,
    path: &[LatticePose],
) -> Option<f64> {
    let mut sum = 0.0;
    let mut out = Vec::new();
    if !s.is_valid_node(*path.first()?) {
        return None;
    }
    for w in path.windows(2) {
        out.clear();
        s.successors(w[0], &mut out);
        sum += out.iter().find(|(m, _)| *m == w[1])?.1;
    }
    Some(sum)
}

/// Every pose of `path` and 20 samples of every move and turn between them free by the
/// polygon oracle (contacts within the crate's tolerance count as free).
fn assert_collision_free(grid: &GridMap, path: &[LatticePose]) {
    let fp = footprint();
    let (hl, hw) = fp.half_extents_cells();
    let (ox, oy) = fp.offset_cells();
    let body = common::Body { hl, hw, ox, oy };
    // An unheaded start stands at the heading of its first move.
    let heading = |i: usize| {
        let p: LatticePose = path[i];
        let h = if p.is_unheaded() {
            path.get(i + 1).map_or(0, |n| n.heading)
        } else {
            p.heading
        };
        heading_angle(usize::from(h))
    };
    for i in 0..path.len() {
        let (x0, y0) = grid.xy(path[i].cell);
        let (x1, y1) = grid.xy(path.get(i + 1).unwrap_or(&path[i]).cell);
        let a0 = heading(i);
        let a1 = heading((i + 1).min(path.len() - 1));
        let mut d = a1 - a0;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        for k in 0..=20 {
            let t = f64::from(k) / 20.0;
            let x = f64::from(x0) + t * (f64::from(x1) - f64::from(x0));
            let y = f64::from(y0) + t * (f64::from(y1) - f64::from(y0));
            assert_ne!(
                common::verdict(grid, &body, x, y, a0 + t * d),
                Some(true),
                "step {i} of {path:?} collides at t = {t}"
            );
        }
    }
}

/// Optimal after every call (no time limit; ARA* runs its schedule down to ε = 1).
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

fn room(seed: u64) -> GridMap {
    let (w, h) = (32u32, 22u32);
    let mut rng = Rng(seed);
    let mut g = common::random_grid(&mut rng, w, h, 4);
    // A wall with two gaps, and clear areas at the corners for the start and the goal.
    for y in (1..8).chain(13..20) {
        for x in 12..=20 {
            g.set_free(x, y, true).unwrap();
        }
    }
    for y in 0..h {
        if !(2..7).contains(&y) && !(14..19).contains(&y) {
            g.set_free(16, y, false).unwrap();
        }
    }
    for (cx, cy) in [(4, 11), (27, 11)] {
        for y in cy - 3..=cy + 3 {
            for x in cx - 3..=cx + 3 {
                g.set_free(x, y, true).unwrap();
            }
        }
    }
    g
}

/// One mission: plan, then walk 3 poses per round with up to 3 changes a round, checking
/// every path against the references.
fn mission(
    model: BodyModel,
    cost_to_go: bool,
    algorithm: Algorithm,
    seed: u64,
    events: &[(u32, u32, bool)],
) {
    let grid = room(seed);
    let o = PlannerOptions {
        cost_to_go,
        ..options(model)
    };
    let mut p = GridPlanner::new(grid, algorithm, o).unwrap();
    let out = p.plan((4, 11), (27, 11)).unwrap();
    let goal = p.goal_pose().unwrap();
    let mut robot = *p
        .poses()
        .first()
        .unwrap_or(&LatticePose::unheaded(p.grid().cell(4, 11).unwrap()));
    if model == BodyModel::Exact {
        assert!(robot.is_unheaded(), "the exact model starts unheaded");
    }
    let check = |p: &GridPlanner, robot: LatticePose, cost: Option<f64>, bound: f64| {
        let (opt, walked) = reference(p.grid(), model, algorithm, robot, goal, p.poses());
        let Some(o) = opt else {
            assert!(
                cost.is_none() || p.poses().is_empty(),
                "{algorithm}: path to an unreachable goal"
            );
            return;
        };
        let c = cost.unwrap_or_else(|| panic!("{model:?} {algorithm}: no path, optimum {o}"));
        let path = p.poses();
        assert_eq!(path.first(), Some(&robot), "{algorithm}");
        assert_eq!(path.last(), Some(&goal), "{algorithm}");
        let walked = walked.expect("the path is a walk on the lattice built from scratch");
        assert!(
            costs_agree(walked, c, 1e-9),
            "{algorithm}: reported {c}, walked {walked}"
        );
        assert!(p.path_cost().is_some_and(|pc| costs_agree(pc, c, 1e-9)));
        if is_optimal(algorithm) {
            assert!(
                costs_agree(c, o, 1e-9),
                "{model:?} {algorithm}: cost {c}, optimum {o}"
            );
        } else {
            assert!(c >= o - 1e-9, "{algorithm}: {c} below the optimum {o}");
        }
        assert!(
            c <= bound * o * (1.0 + 1e-9) + 1e-9,
            "{algorithm}: {c} above {bound} x {o}"
        );
        assert_collision_free(p.grid(), path);
        // The cells and the metres follow the poses.
        assert_eq!(p.path().first(), Some(&robot.cell));
        assert_eq!(p.pose_path_m().len(), path.len());
    };
    check(&p, robot, out.cost, out.bound);
    let reach = footprint().circumscribed_cells().ceil() as i64 + 1;
    for (round, chunk) in events.chunks(3).enumerate() {
        // The first update is at the start (the exact model's robot still unheaded).
        if round > 0 && p.poses().len() > 3 {
            robot = p.poses()[3];
        }
        if robot == goal {
            break;
        }
        let (rx, ry) = p.grid().xy(robot.cell);
        let (gx, gy) = p.grid().xy(goal.cell);
        let apart = |x: u32, y: u32, (cx, cy): (u32, u32)| {
            (i64::from(x) - i64::from(cx)).abs() > reach
                || (i64::from(y) - i64::from(cy)).abs() > reach
        };
        // Never under the robot's body or at the goal.
        let changes = chunk
            .iter()
            .filter(|&&(x, y, _)| apart(x, y, (rx, ry)) && apart(x, y, (gx, gy)))
            .fold(ChangeSet::default(), |mut set, &(x, y, block)| {
                match block {
                    true => set.block(x, y),
                    false => set.free(x, y),
                }
                set
            });
        p.apply(&changes).unwrap();
        let out = p.update_pose(robot).unwrap();
        check(&p, robot, out.cost, out.bound);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(6))]
    #[test]
    fn exact_models_match_dijkstra_on_the_changed_map_and_the_oracle(
        seed in any::<u64>(),
        events in proptest::collection::vec((0u32..32, 0u32..22, any::<bool>()), 0..24),
    ) {
        for model in [BodyModel::Exact, BodyModel::Lattice] {
            for cost_to_go in [true, false] {
                for a in Algorithm::ALL {
                    mission(model, cost_to_go, a, seed, &events);
                }
            }
        }
    }
}

/// `update` by cell takes the robot's pose on the path; the dilated model is unchanged by
/// the new options (same path and cost as with the defaults spelt out).
#[test]
fn update_by_cell_follows_the_path_and_dilated_is_unchanged() {
    let grid = room(3);
    let mut p = GridPlanner::new(
        grid.clone(),
        Algorithm::DstarLite,
        options(BodyModel::Lattice),
    )
    .unwrap();
    p.plan((4, 11), (27, 11)).unwrap();
    let pose = p.poses()[4];
    let out = p.update_at(pose.cell).unwrap();
    assert!(out.cost.is_some());
    assert_eq!(p.poses().first().map(|q| q.cell), Some(pose.cell));
    let dilated = |o: PlannerOptions| {
        let mut d = GridPlanner::new(grid.clone(), Algorithm::Dfa, o).unwrap();
        let c = d.plan((4, 11), (27, 11)).unwrap().cost;
        (c, d.path().to_vec(), d.poses().is_empty(), d.body_model())
    };
    let base = PlannerOptions {
        body: Body::Footprint(footprint()),
        frame: MapFrame::with_resolution(RES),
        ..PlannerOptions::default()
    };
    let spelt = PlannerOptions {
        body_model: BodyModel::Dilated,
        layer_radius: Some(7.0), // ignored by the dilated model
        turn_cost: 3.0,
        ..base.clone()
    };
    assert_eq!(dilated(base), dilated(spelt));
}

#[test]
fn bad_input_is_a_typed_error() {
    let grid = room(1);
    for body in [Body::Point, Body::Disc(0.2)] {
        for model in [BodyModel::Exact, BodyModel::Lattice] {
            let o = PlannerOptions {
                body,
                ..options(model)
            };
            let e = GridPlanner::new(grid.clone(), Algorithm::Astar, o).unwrap_err();
            assert_eq!(e, PlannerError::NeedsFootprint(model));
        }
    }
    let bad = |f: fn(&mut PlannerOptions)| {
        let mut o = options(BodyModel::Lattice);
        f(&mut o);
        GridPlanner::new(grid.clone(), Algorithm::Astar, o).unwrap_err()
    };
    for e in [
        bad(|o| o.connectivity = Connectivity::Four),
        bad(|o| o.turn_cost = f64::NAN),
        bad(|o| o.turn_cost = -1.0),
        bad(|o| o.frame = MapFrame::with_resolution(0.05)),
        bad(|o| o.layer_radius = Some(-2.0)),
    ] {
        assert!(matches!(e, PlannerError::InvalidParameter { .. }), "{e}");
    }
    // A body larger than the map.
    let tiny = GridMap::new(3, 3).unwrap();
    let e = GridPlanner::new(tiny, Algorithm::Astar, options(BodyModel::Exact)).unwrap_err();
    assert!(matches!(e, PlannerError::Footprint(_)), "{e}");

    let mut exact =
        GridPlanner::new(grid.clone(), Algorithm::Da, options(BodyModel::Exact)).unwrap();
    let cell = |x, y| grid.cell(x, y).unwrap();
    let pose = |x, y, heading| LatticePose {
        cell: cell(x, y),
        heading,
    };
    assert_eq!(exact.update((4, 11)), Err(PlannerError::NotPlanned));
    assert_eq!(
        exact.update_pose(pose(4, 11, 0)),
        Err(PlannerError::NotPlanned)
    );
    let invalid = |r: Result<_, PlannerError>| matches!(r, Err(PlannerError::InvalidPose { .. }));
    // Odd headings are not the exact model's; an unheaded goal is no goal; off the map.
    assert!(invalid(exact.plan_poses(pose(4, 11, 1), pose(27, 11, 0))));
    assert!(invalid(exact.plan_poses(
        pose(4, 11, 0),
        LatticePose::unheaded(cell(27, 11))
    )));
    assert!(invalid(exact.plan_poses(pose(4, 11, 17), pose(27, 11, 0))));
    // The body collides next to the wall at every heading.
    let e = exact.plan((15, 0), (27, 11)).unwrap_err();
    assert!(
        e.to_string()
            .contains("start (15, 0) is no place for the body"),
        "{e}"
    );
    assert!(matches!(
        exact.plan((40, 0), (27, 11)),
        Err(PlannerError::InvalidCell { .. })
    ));
    exact
        .plan_poses(LatticePose::unheaded(cell(4, 11)), pose(27, 11, 0))
        .unwrap();
    assert!(invalid(exact.update_pose(pose(15, 0, 0))));

    let mut lat =
        GridPlanner::new(grid.clone(), Algorithm::Astar, options(BodyModel::Lattice)).unwrap();
    assert!(invalid(lat.plan_poses(
        LatticePose::unheaded(cell(4, 11)),
        pose(27, 11, 0)
    )));
    lat.plan_poses(pose(4, 11, 1), pose(27, 11, 3)).unwrap();
    assert_eq!(lat.poses().first(), Some(&pose(4, 11, 1)));
    assert_eq!(lat.poses().last(), Some(&pose(27, 11, 3)));

    let mut dilated = GridPlanner::new(
        grid.clone(),
        Algorithm::Astar,
        PlannerOptions {
            layer: LayerChoice::None,
            ..options(BodyModel::Dilated)
        },
    )
    .unwrap();
    assert_eq!(
        dilated.plan_poses(pose(4, 11, 0), pose(27, 11, 0)),
        Err(PlannerError::NotExact)
    );
    assert_eq!(
        dilated.update_pose(pose(4, 11, 0)),
        Err(PlannerError::NotExact)
    );
    assert!(dilated.poses().is_empty() && dilated.lattice_space().is_none());
}

/// The cost-to-go heuristic: the same optimal costs as the Euclidean with fewer expansions,
/// and forgotten when the map changes (a wall that opens makes the goal reachable from cells
/// the old cost-to-go knew as cut off).
#[test]
fn cost_to_go_saves_expansions_and_follows_map_changes() {
    let mut grid = GridMap::new(40, 24).unwrap();
    for y in 0..24 {
        grid.set_free(20, y, false).unwrap();
    }
    let start = LatticePose {
        cell: grid.cell(5, 18).unwrap(),
        heading: 0,
    };
    let goal = LatticePose {
        cell: grid.cell(35, 18).unwrap(),
        heading: 0,
    };
    for a in [Algorithm::Astar, Algorithm::Da, Algorithm::Ara] {
        let planner = |ctg| {
            let o = PlannerOptions {
                cost_to_go: ctg,
                ..options(BodyModel::Lattice)
            };
            GridPlanner::new(grid.clone(), a, o).unwrap()
        };
        let (mut with, mut without) = (planner(true), planner(false));
        for p in [&mut with, &mut without] {
            assert_eq!(
                p.plan_poses(start, goal).unwrap().cost,
                None,
                "{a}: walled off"
            );
        }
        let mut gap = ChangeSet::default();
        for y in 2..9 {
            gap.free(20, y);
        }
        let mut outs = Vec::new();
        for p in [&mut with, &mut without] {
            p.apply(&gap).unwrap();
            let out = p.update_pose(start).unwrap();
            let (opt, _) = reference(p.grid(), BodyModel::Lattice, a, start, goal, &[]);
            assert!(opt.is_some());
            assert!(
                costs_agree(out.cost.unwrap(), opt.unwrap(), 1e-9),
                "{a}: {out:?} vs {opt:?}"
            );
            assert_collision_free(p.grid(), p.poses());
            outs.push(out);
        }
        assert!(
            outs[0].stats.expanded < outs[1].stats.expanded,
            "{a}: {} expansions with the cost-to-go, {} without",
            outs[0].stats.expanded,
            outs[1].stats.expanded
        );
    }
}

/// A refused robot pose loses none of the changes: the next update hands them over.
#[test]
fn a_refused_update_keeps_the_changes_for_the_next() {
    let grid = GridMap::new(40, 24).unwrap();
    let pose = |x, y| LatticePose {
        cell: grid.cell(x, y).unwrap(),
        heading: 0,
    };
    let (start, goal) = (pose(5, 12), pose(35, 12));
    let mut p = GridPlanner::new(
        grid.clone(),
        Algorithm::DstarLite,
        options(BodyModel::Lattice),
    )
    .unwrap();
    assert!(p.plan_poses(start, goal).unwrap().cost.is_some());
    let mut wall = ChangeSet::default();
    for y in 4..20 {
        wall.block(20, y);
    }
    p.apply(&wall).unwrap();
    let refused = p.update_pose(pose(0, 0));
    assert!(
        matches!(refused, Err(PlannerError::InvalidPose { .. })),
        "{refused:?}"
    );
    let out = p.update_pose(start).unwrap();
    let (opt, walked) = reference(
        p.grid(),
        BodyModel::Lattice,
        Algorithm::DstarLite,
        start,
        goal,
        p.poses(),
    );
    assert!(
        costs_agree(out.cost.unwrap(), opt.unwrap(), 1e-9),
        "{out:?} vs {opt:?}"
    );
    assert!(costs_agree(walked.unwrap(), opt.unwrap(), 1e-9));
}

/// Poses in metres: the cell centres of the frame, headings turned into the frame (rows run
/// down the map, so a move down the rows faces −y in metres); an unheaded start takes the
/// heading of its first move.
#[test]
fn pose_path_in_metres_follows_the_frame() {
    let grid = GridMap::new(24, 30).unwrap();
    let o = PlannerOptions {
        frame: MapFrame {
            resolution: RES,
            x: 2.0,
            y: -1.0,
            yaw: 0.0,
        },
        ..options(BodyModel::Exact)
    };
    let mut p = GridPlanner::new(grid, Algorithm::Astar, o).unwrap();
    p.plan((5, 12), (5, 20)).unwrap();
    assert!(p.poses()[0].is_unheaded());
    let m = p.pose_path_m();
    let cells = p.path_m();
    assert_eq!(m.len(), p.poses().len());
    assert_eq!(cells.len(), 9, "straight down 8 cells: {:?}", p.poses());
    for ((x, y, theta), (cx, cy)) in m.iter().zip(&cells) {
        assert!((x - cx).abs() < 1e-12 && (y - cy).abs() < 1e-12);
        assert!(
            (theta + std::f64::consts::FRAC_PI_2).abs() < 1e-12,
            "{theta}"
        );
    }
    // Row 12 of 30 rows, column 5: 17.5 cells up from the lower-left corner, 5.5 across.
    assert!((m[0].0 - (2.0 + 0.55)).abs() < 1e-12 && (m[0].1 - (-1.0 + 1.75)).abs() < 1e-12);
}
