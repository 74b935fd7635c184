//! Obstacle edits: the change set is exactly the difference in usability, removal restores
//! the roadmap, and re-planning (a hand-made splice from a turning point, and the splicing
//! replanner with geometric turning points, splicing to the goal and back onto the old path)
//! gives valid paths.

use adfa_footprint::roadmap::{
    Bounds, DirectionChange, EuclideanTo, NodeId, Polygon, PrmConfig, Roadmap, RoadmapChange,
    RoadmapConfig, turning_points,
};
use adfa_search_core::replan::{ReplanAction, Replanner, SpliceTarget, Splicing};
use adfa_search_core::{
    DenseSpace, Engine, SearchParams, SearchSpace, Target, ZeroHeuristic, astar, costs_agree,
    path_cost,
};
use proptest::prelude::*;
use std::collections::BTreeSet;

fn snapshot(rm: &Roadmap) -> (Vec<bool>, Vec<bool>) {
    (
        rm.edges().map(|e| e.free).collect(),
        rm.nodes().map(|(n, _)| rm.is_node_free(n)).collect(),
    )
}

/// Successors (fast adjacency flags) agree with the edge records after every edit.
fn flags_agree(rm: &Roadmap) -> bool {
    let mut out = Vec::new();
    rm.edges().all(|e| {
        out.clear();
        rm.successors(e.a, &mut out);
        let fwd = out.iter().any(|&(m, _)| m == e.b);
        out.clear();
        rm.successors(e.b, &mut out);
        let back = out.iter().any(|&(m, _)| m == e.a);
        fwd == e.free && back == e.free
    })
}

fn base_roadmap(seed: u64) -> Roadmap {
    let cfg = RoadmapConfig::new(0.5, 0.3).unwrap();
    let walls = vec![
        Polygon::rectangle([6.0, 0.0], [7.0, 12.0]).unwrap(),
        Polygon::rectangle([13.0, 8.0], [14.0, 20.0]).unwrap(),
    ];
    let prm = PrmConfig::new(Bounds::new([0.0, 0.0], [20.0, 20.0]).unwrap(), 250, 8, seed);
    Roadmap::prm(cfg, walls, &prm).unwrap()
}

fn obstacle() -> impl Strategy<Value = Polygon> {
    (1.0..19.0f64, 1.0..19.0f64, 0.3..2.5f64, 3usize..7)
        .prop_map(|(x, y, r, k)| Polygon::regular([x, y], r, k).unwrap())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn change_sets_are_exact_and_removal_restores(seed in 0u64..50, extra in prop::collection::vec(obstacle(), 1..4)) {
        let mut rm = base_roadmap(seed);
        let original = snapshot(&rm);
        let mut ids = Vec::new();
        for poly in extra {
            let (before_e, before_n) = snapshot(&rm);
            let (id, changes) = rm.add_obstacle(poly).unwrap();
            ids.push(id);
            let (after_e, after_n) = snapshot(&rm);
            let want_e: BTreeSet<u32> = (0..before_e.len()).filter(|&i| before_e[i] && !after_e[i]).map(|i| i as u32).collect();
            let want_n: BTreeSet<u32> = (0..before_n.len()).filter(|&i| before_n[i] && !after_n[i]).map(|i| i as u32).collect();
            let got_e: BTreeSet<u32> = changes.blocked_edges().map(|(e, _, _)| e.0).collect();
            let got_n: BTreeSet<u32> = changes.blocked_nodes().map(|n| n.0).collect();
            prop_assert_eq!(got_e, want_e);
            prop_assert_eq!(got_n, want_n);
            prop_assert_eq!(changes.freed_edges().count() + changes.freed_nodes().count(), 0);
            prop_assert!(flags_agree(&rm));
            // Adding never frees anything.
            prop_assert!((0..before_e.len()).all(|i| before_e[i] || !after_e[i]));
        }
        // Remove in another order; each removal reports exactly what it freed.
        ids.reverse();
        let k = 1 % ids.len();
        ids.rotate_left(k);
        for id in ids {
            let (before_e, _) = snapshot(&rm);
            let changes = rm.remove_obstacle(id).unwrap();
            let (after_e, _) = snapshot(&rm);
            let want: BTreeSet<u32> = (0..before_e.len()).filter(|&i| !before_e[i] && after_e[i]).map(|i| i as u32).collect();
            let got: BTreeSet<u32> = changes.freed_edges().map(|(e, _, _)| e.0).collect();
            prop_assert_eq!(got, want);
            prop_assert!(rm.remove_obstacle(id).is_err());
            prop_assert!(flags_agree(&rm));
        }
        prop_assert_eq!(snapshot(&rm), original);
    }

    /// Plan, add an obstacle, re-plan: the old path is kept exactly when the change set says
    /// it is unaffected; any new path is valid on the current roadmap and optimal. A splice
    /// from the last turning point inside the valid prefix is valid too, and so is every path
    /// of the splicing replanner (both splice targets), which keeps the old path exactly when
    /// it is unaffected.
    #[test]
    fn replanning_after_an_obstacle_gives_valid_paths(seed in 0u64..50, poly in obstacle()) {
        let mut rm = base_roadmap(seed);
        let Some(s) = rm.nearest_free_node([1.0, 1.0]) else { return Ok(()) };
        let Some(g) = rm.nearest_free_node([19.0, 19.0]) else { return Ok(()) };
        let r = astar(&rm, s, g, rm.euclidean(g)).unwrap();
        let Some(old) = r.solution().cloned() else { return Ok(()) };
        let turning = DirectionChange { min_angle: 5f64.to_radians() };
        let mut to_goal = Splicing::da(EuclideanTo).with_turning_rule(turning);
        let mut rejoin = Splicing::da(EuclideanTo)
            .with_turning_rule(turning)
            .with_target(SpliceTarget::Rejoin);
        for da in [&mut to_goal, &mut rejoin] {
            let first = da.plan(&rm, s, g).unwrap();
            prop_assert!(costs_agree(first.cost.unwrap(), old.cost, 1e-9));
        }
        let (_, changes) = rm.add_obstacle(poly).unwrap();
        let touched = changes.touched_nodes();
        for da in [&mut to_goal, &mut rejoin] {
            if !rm.is_node_free(s) {
                prop_assert!(da.update(&rm, s, &touched).is_err(), "a blocked robot node is refused");
                continue;
            }
            let out = da.update(&rm, s, &touched).unwrap();
            let kept = out.action == ReplanAction::Kept;
            prop_assert_eq!(kept, !changes.invalidates(&old.nodes), "{:?}", out.action);
            let fresh = astar(&rm, s, g, rm.euclidean(g)).unwrap();
            match (out.cost, fresh.solution()) {
                (Some(c), Some(p)) => {
                    let path = da.path();
                    prop_assert_eq!(path.first(), Some(&s));
                    prop_assert_eq!(path.last(), Some(&g));
                    let walked = path_cost(&rm, path);
                    prop_assert!(walked.is_some(), "replanned path invalid");
                    prop_assert!(costs_agree(walked.unwrap(), c, 1e-9));
                    prop_assert!(c + 1e-9 >= p.cost, "cheaper than the optimum");
                }
                (None, None) => prop_assert!(da.path().is_empty()),
                (got, want) => prop_assert!(false, "replanner {:?}, fresh A* {:?}", got, want.map(|p| p.cost)),
            }
        }
        let walked = path_cost(&rm, &old.nodes);
        if changes.invalidates(&old.nodes) {
            prop_assert!(walked.is_none(), "an invalidated path still walks");
        } else {
            prop_assert!(costs_agree(walked.unwrap(), old.cost, 1e-9));
        }
        if !rm.is_node_free(s) || !rm.is_node_free(g) {
            return Ok(());
        }
        let fresh = astar(&rm, s, g, rm.euclidean(g)).unwrap();
        let dijkstra = Engine::new().search(&rm, s, &Target(g), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        prop_assert_eq!(fresh.solution().is_some(), dijkstra.solution().is_some());
        if let Some(p) = fresh.solution() {
            prop_assert!(costs_agree(path_cost(&rm, &p.nodes).unwrap(), p.cost, 1e-9));
            prop_assert!(costs_agree(p.cost, dijkstra.solution().unwrap().cost, 1e-9));
            prop_assert!(p.cost + 1e-9 >= old.cost, "blocking cannot shorten the optimum");
        }

        // Hand-made splice: keep the old path up to a relay (the last turning point strictly
        // inside the valid prefix, else the start), re-search from there, concatenate.
        let keep = changes.valid_prefix(&old.nodes);
        let turns = rm.turning_points(&old.nodes, 5f64.to_radians());
        let relay = turns.into_iter().filter(|&i| i + 1 < keep).max().unwrap_or(0);
        let tail = astar(&rm, old.nodes[relay], g, rm.euclidean(g)).unwrap();
        if let Some(t) = tail.solution() {
            let mut spliced = old.nodes[..relay].to_vec();
            spliced.extend_from_slice(&t.nodes);
            let c = path_cost(&rm, &spliced);
            prop_assert!(c.is_some(), "spliced path invalid");
            prop_assert_eq!(spliced.first(), Some(&s));
            prop_assert_eq!(spliced.last(), Some(&g));
            prop_assert!(c.unwrap() + 1e-9 >= fresh.solution().unwrap().cost);
        }
    }
}

#[test]
fn blocking_a_node_reports_its_edges() {
    let cfg = RoadmapConfig::new(0.4, 0.4).unwrap();
    let mut rm = Roadmap::new(cfg).unwrap();
    let a = rm.add_node([0.0, 0.0]).unwrap();
    let b = rm.add_node([3.0, 0.0]).unwrap();
    let c = rm.add_node([3.0, 3.0]).unwrap();
    rm.connect(a, b).unwrap();
    rm.connect(b, c).unwrap();
    // A small box right on b: b and both its edges go.
    let (id, ch) = rm
        .add_obstacle(Polygon::rectangle([2.95, -0.05], [3.05, 0.05]).unwrap())
        .unwrap();
    assert_eq!(ch.blocked_nodes().collect::<Vec<_>>(), vec![b]);
    assert_eq!(ch.blocked_edges().count(), 2, "{ch:?}");
    assert_eq!(ch.touched_nodes(), vec![a, b, c]);
    assert_eq!(ch.valid_prefix(&[a, b, c]), 1);
    let mut out = Vec::new();
    rm.successors(a, &mut out);
    assert!(out.is_empty());
    assert_eq!(rm.edge_cost(a, b), None);
    let freed = rm.remove_obstacle(id).unwrap();
    assert!(freed.changes.contains(&RoadmapChange::NodeFreed(b)));
    assert_eq!(freed.freed_edges().count(), 2);
    assert_eq!(rm.edge_cost(a, b), Some(3.0));
    // An obstacle far away changes nothing.
    let (_, none) = rm
        .add_obstacle(Polygon::rectangle([50.0, 50.0], [51.0, 51.0]).unwrap())
        .unwrap();
    assert!(none.is_empty());
}

#[test]
fn turning_points_of_a_roadmap_path() {
    let mut rm = Roadmap::new(RoadmapConfig::new(0.2, 0.2).unwrap()).unwrap();
    let pts = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [2.0, 1.0], [3.0, 2.0]];
    let ids: Vec<NodeId> = pts.iter().map(|&p| rm.add_node(p).unwrap()).collect();
    assert_eq!(rm.turning_points(&ids, 0.1), vec![2, 3]);
    assert_eq!(rm.turning_points(&ids, 1.0), vec![2]); // 90° > 1 rad > 45°
    assert_eq!(turning_points(&pts, 0.1), vec![2, 3]);
    assert!(turning_points(&pts[..2], 0.0).is_empty());
    assert_eq!(rm.node_bound(), 5);
}
