//! Searching roadmaps: A* with the Euclidean heuristic is optimal, weighted A* keeps its bound,
//! builders are deterministic, bad input gives errors.

use adfa_footprint::roadmap::{
    Bounds, NodeId, Polygon, PrmConfig, Roadmap, RoadmapConfig, RoadmapError, VisibilityConfig,
    distance,
};
use adfa_search_core::{
    DenseSpace, Engine, Heuristic, Predecessors, SearchParams, SearchSpace, Target, ZeroHeuristic,
    astar, costs_agree, path_cost,
};
use proptest::prelude::*;

fn forest(seed: u64) -> Vec<Polygon> {
    // Deterministic scattered triangles and boxes.
    let mut v = Vec::new();
    let mut x = seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1;
    let mut next = || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    for i in 0..8 {
        let (cx, cy) = (2.0 + 26.0 * next(), 2.0 + 26.0 * next());
        let r = 0.5 + 1.5 * next();
        let p = if i % 2 == 0 {
            Polygon::rectangle([cx - r, cy - r / 2.0], [cx + r, cy + r / 2.0])
        } else {
            Polygon::regular([cx, cy], r, 3)
        };
        v.push(p.unwrap());
    }
    v
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(16))]

    #[test]
    fn astar_matches_dijkstra_and_weighted_bound_holds(seed in 0u64..200, eps in 1.0..3.0f64, visibility in prop::bool::ANY) {
        let cfg = RoadmapConfig::new(0.6, 0.4).unwrap();
        let bounds = Bounds::new([0.0, 0.0], [30.0, 30.0]).unwrap();
        let mut rm = if visibility {
            Roadmap::visibility(cfg, forest(seed), &VisibilityConfig { bounds: Some(bounds), ..Default::default() }).unwrap()
        } else {
            Roadmap::prm(cfg, forest(seed), &PrmConfig::new(bounds, 200, 7, seed)).unwrap()
        };
        let (sp, gp) = ([0.5, 0.5], [29.5, 29.5]);
        let (s, g) = if visibility {
            let s = rm.add_node(sp).unwrap();
            let g = rm.add_node(gp).unwrap();
            rm.connect_visible(s).unwrap();
            rm.connect_visible(g).unwrap();
            (s, g)
        } else {
            (rm.nearest_free_node(sp).unwrap(), rm.nearest_free_node(gp).unwrap())
        };
        if !rm.is_node_free(s) || !rm.is_node_free(g) {
            return Ok(());
        }
        let h = rm.euclidean(g);
        // Consistency of the heuristic on every usable edge.
        let mut succ = Vec::new();
        for (n, _) in rm.nodes() {
            succ.clear();
            rm.successors(n, &mut succ);
            for &(m, c) in &succ {
                prop_assert!(h.estimate(n) <= c + h.estimate(m) + 1e-9);
            }
        }
        let mut engine = Engine::new();
        let a = engine.search(&rm, s, &Target(g), &h, &SearchParams::astar()).unwrap();
        let d = engine.search(&rm, s, &Target(g), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        let w = engine.search(&rm, s, &Target(g), &h, &SearchParams::weighted(eps)).unwrap();
        prop_assert_eq!(a.solution().is_some(), d.solution().is_some());
        prop_assert_eq!(w.solution().is_some(), d.solution().is_some());
        if let (Some(pa), Some(pd), Some(pw)) = (a.solution(), d.solution(), w.solution()) {
            prop_assert!(costs_agree(pa.cost, pd.cost, 1e-9));
            prop_assert!(pw.cost <= eps * pd.cost + 1e-9);
            prop_assert!(a.stats.expanded <= d.stats.expanded);
            for p in [pa, pw] {
                prop_assert!(costs_agree(path_cost(&rm, &p.nodes).unwrap(), p.cost, 1e-9));
                // Path cost is the polyline length.
                let pts = rm.path_points(&p.nodes);
                let len: f64 = pts.windows(2).map(|w| distance(w[0], w[1])).sum();
                prop_assert!(costs_agree(len, p.cost, 1e-9));
                // No path is shorter than the straight line between its end nodes (PRM snaps
                // start and goal to nearby nodes, so compare with those, not sp/gp).
                let (ps, pg) = (rm.position(s).unwrap(), rm.position(g).unwrap());
                prop_assert!(p.cost + 1e-9 >= distance(ps, pg));
            }
        }
    }
}

#[test]
fn prm_is_deterministic_per_seed() {
    let cfg = RoadmapConfig::new(0.5, 0.5).unwrap();
    let prm = PrmConfig::new(Bounds::new([0.0, 0.0], [30.0, 30.0]).unwrap(), 300, 6, 11);
    let a = Roadmap::prm(cfg, forest(3), &prm).unwrap();
    let b = Roadmap::prm(cfg, forest(3), &prm).unwrap();
    assert_eq!(a.node_count(), 300);
    assert_eq!(a.nodes().collect::<Vec<_>>(), b.nodes().collect::<Vec<_>>());
    assert_eq!(a.edges().collect::<Vec<_>>(), b.edges().collect::<Vec<_>>());
    let c = Roadmap::prm(cfg, forest(3), &PrmConfig { seed: 12, ..prm }).unwrap();
    assert_ne!(a.nodes().collect::<Vec<_>>(), c.nodes().collect::<Vec<_>>());
    // Every sampled node is usable and inside the bounds; every node has ≤ k own candidates
    // (plus those of others choosing it).
    assert!(
        a.nodes()
            .all(|(n, p)| a.is_node_free(n) && prm.bounds.contains(p))
    );
    // Without kept blocked edges, every stored edge is usable.
    let d = Roadmap::prm(
        cfg,
        forest(3),
        &PrmConfig {
            keep_blocked_edges: false,
            ..prm
        },
    )
    .unwrap();
    assert!(d.edges().all(|e| e.free));
    assert!(d.edge_count() <= a.edge_count());
    assert_eq!(
        d.edge_count(),
        a.edges().filter(|e| e.free).count(),
        "same usable edges either way"
    );
}

#[test]
fn full_map_gives_fewer_nodes_not_a_hang() {
    let cfg = RoadmapConfig::new(0.5, 0.5).unwrap();
    let all = Polygon::rectangle([-1.0, -1.0], [11.0, 11.0]).unwrap();
    let prm = PrmConfig::new(Bounds::new([0.0, 0.0], [10.0, 10.0]).unwrap(), 100, 5, 1);
    let rm = Roadmap::prm(cfg, vec![all], &prm).unwrap();
    assert_eq!(rm.node_count(), 0);
    assert_eq!(rm.nearest_free_node([5.0, 5.0]), None);
    assert!(
        astar(&rm, NodeId(0), NodeId(0), |_: NodeId| 0.0).is_err(),
        "no such start"
    );
}

#[test]
fn snapping_skips_blocked_nodes_and_predecessors_mirror_successors() {
    let mut rm = Roadmap::new(RoadmapConfig::new(0.4, 0.4).unwrap()).unwrap();
    let a = rm.add_node([0.0, 0.0]).unwrap();
    let b = rm.add_node([1.0, 0.0]).unwrap();
    let c = rm.add_node([5.0, 0.0]).unwrap();
    rm.add_obstacle(Polygon::regular([0.0, 0.0], 0.1, 5).unwrap())
        .unwrap();
    assert!(!rm.is_node_free(a));
    assert_eq!(rm.nearest_free_node([0.0, 0.1]), Some(b));
    assert_eq!(rm.nearest_free_node([f64::NAN, 0.0]), None);
    assert_eq!(rm.connect_nearest(b, 5, 10.0, true).unwrap(), 1); // only c: a is blocked
    assert!(rm.find_edge(b, c).is_some() && rm.find_edge(a, b).is_none());
    let (mut s, mut p) = (Vec::new(), Vec::new());
    rm.successors(b, &mut s);
    rm.predecessors(b, &mut p);
    assert_eq!(s, p);
    assert_eq!(s, vec![(c, 4.0)]);
    assert_eq!(rm.node(2), c);
    assert_eq!(rm.index(c), 2);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    assert!(matches!(
        RoadmapConfig::new(0.0, 1.0),
        Err(RoadmapError::InvalidFootprint { .. })
    ));
    assert!(RoadmapConfig::new(f64::NAN, 1.0).is_err());
    assert!(RoadmapConfig::new(1.0, f64::INFINITY).is_err());
    let neg = RoadmapConfig {
        clearance: -1.0,
        ..RoadmapConfig::new(1.0, 1.0).unwrap()
    };
    assert!(matches!(
        Roadmap::new(neg),
        Err(RoadmapError::InvalidClearance(_))
    ));
    assert!(Bounds::new([0.0, 0.0], [0.0, 1.0]).is_err());
    assert!(Bounds::new([0.0, f64::NAN], [1.0, 1.0]).is_err());
    let mut rm = Roadmap::new(RoadmapConfig::new(1.0, 0.5).unwrap()).unwrap();
    assert!(matches!(
        rm.add_node([f64::INFINITY, 0.0]),
        Err(RoadmapError::InvalidPoint(..))
    ));
    let a = rm.add_node([0.0, 0.0]).unwrap();
    let b = rm.add_node([0.0, 0.0]).unwrap();
    assert!(matches!(
        rm.connect(a, b),
        Err(RoadmapError::ZeroLengthEdge(..))
    ));
    assert!(matches!(
        rm.connect(a, a),
        Err(RoadmapError::ZeroLengthEdge(..))
    ));
    assert!(matches!(
        rm.connect(a, NodeId(99)),
        Err(RoadmapError::UnknownNode(99))
    ));
    assert!(rm.connect_nearest(NodeId(7), 3, 1.0, false).is_err());
    assert!(rm.connect_visible(NodeId(7)).is_err());
    assert!(
        rm.remove_obstacle(adfa_footprint::roadmap::ObstacleId(3))
            .is_err()
    );
    let bounds = Bounds::new([0.0, 0.0], [1.0, 1.0]).unwrap();
    let bad = PrmConfig {
        max_edge_length: f64::NAN,
        ..PrmConfig::new(bounds, 10, 3, 0)
    };
    assert!(rm.add_prm_samples(&bad).is_err());
    let bad_vis = VisibilityConfig {
        margin: -1.0,
        ..Default::default()
    };
    assert!(rm.add_visibility_nodes(&bad_vis).is_err());
    assert!(rm.position(NodeId(99)).is_none());
    assert!(!rm.segment_is_free([0.0, 0.0], [0.0, 0.0]));
    assert!(rm.segment_is_free([0.0, 0.0], [3.0, 0.0]));
    // A heuristic towards an unknown goal is zero, not NaN.
    assert_eq!(rm.euclidean(NodeId(99)).estimate(a), 0.0);
}
