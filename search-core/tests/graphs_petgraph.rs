//! The petgraph adapter against petgraph's own algorithms on random graphs.

use adfa_search_core::replan::{Replanner, SpliceTarget, Splicing};
use adfa_search_core::{
    AnytimeConfig, AnytimeSearch, AraStar, DenseSpace, Engine, EpsList, Heuristic,
    HeuristicFactory, PathSearch, PetgraphSpace, Predecessors, RestartingWeighted, SearchError,
    SearchParams, SearchQuery, SearchSpace, Target, ZeroHeuristic, adapters, costs_agree,
    path_cost,
};
use petgraph::csr::Csr;
use petgraph::graph::{DiGraph, NodeIndex, UnGraph};
use petgraph::graphmap::UnGraphMap;
use petgraph::stable_graph::StableDiGraph;
use petgraph::visit::EdgeRef;
use proptest::prelude::*;

/// Random points in a 100 × 100 square and random edges whose cost is the Euclidean length
/// times a stretch ≥ 1 (so the Euclidean heuristic is consistent).
type Geometric = (Vec<(f64, f64)>, Vec<(usize, usize, f64)>);

fn geometric_graph() -> impl Strategy<Value = Geometric> {
    (2usize..30).prop_flat_map(|n| {
        (
            prop::collection::vec((0.0..100.0f64, 0.0..100.0f64), n),
            prop::collection::vec((0..n, 0..n, 1.0..3.0f64), 0..(4 * n)),
        )
    })
}

/// The undirected petgraph graph of a [`Geometric`] sample.
fn undirected(pts: &[(f64, f64)], raw: &[(usize, usize, f64)]) -> UnGraph<(f64, f64), f64> {
    let mut g = UnGraph::new_undirected();
    for &p in pts {
        g.add_node(p);
    }
    for (a, b, c) in weighted_edges(pts, raw) {
        g.add_edge(a.into(), b.into(), c);
    }
    g
}

fn dist(a: (f64, f64), b: (f64, f64)) -> f64 {
    ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt()
}

fn weighted_edges(pts: &[(f64, f64)], raw: &[(usize, usize, f64)]) -> Vec<(u32, u32, f64)> {
    raw.iter()
        .map(|&(a, b, s)| (a as u32, b as u32, dist(pts[a], pts[b]) * s))
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn astar_and_dijkstra_match_petgraph_on_digraphs((pts, raw) in geometric_graph(), s in 0usize..30, t in 0usize..30) {
        let n = pts.len();
        let (s, t) = (NodeIndex::new(s % n), NodeIndex::new(t % n));
        let mut g = DiGraph::<(f64, f64), f64>::new();
        for &p in &pts { g.add_node(p); }
        for (a, b, c) in weighted_edges(&pts, &raw) { g.add_edge(a.into(), b.into(), c); }
        let space = PetgraphSpace::weights(&g);
        let h = |m: NodeIndex| dist(g[m], g[t]);
        let mut engine = Engine::new();

        let ours = engine.search(&space, s, &Target(t), &h, &SearchParams::astar()).unwrap();
        let theirs = petgraph::algo::astar(&g, s, |m| m == t, |e| *e.weight(), h);
        match (ours.solution(), theirs) {
            (Some(p), Some((c, _))) => {
                prop_assert!(costs_agree(p.cost, c, 1e-9), "ours {} petgraph {}", p.cost, c);
                prop_assert_eq!(p.nodes.first(), Some(&s));
                prop_assert_eq!(p.nodes.last(), Some(&t));
                let walked = path_cost(&space, &p.nodes).unwrap();
                prop_assert!(costs_agree(walked, p.cost, 1e-9));
            }
            (None, None) => {}
            (a, b) => prop_assert!(false, "ours {:?} petgraph {:?}", a, b),
        }

        // Dijkstra to every node against petgraph's single-source map.
        let all = petgraph::algo::dijkstra(&g, s, None, |e| *e.weight());
        for m in g.node_indices() {
            let r = engine.search(&space, s, &Target(m), &ZeroHeuristic, &SearchParams::astar()).unwrap();
            match (r.solution(), all.get(&m)) {
                (Some(p), Some(&c)) => prop_assert!(costs_agree(p.cost, c, 1e-9)),
                (None, None) => {}
                (a, b) => prop_assert!(false, "to {:?}: ours {:?} petgraph {:?}", m, a, b),
            }
        }
    }

    #[test]
    fn undirected_graphs_and_graphmaps_agree((pts, raw) in geometric_graph(), s in 0usize..30) {
        let n = pts.len();
        let s = s % n;
        let edges = weighted_edges(&pts, &raw);
        let mut ug = UnGraph::<(), f64>::with_capacity(n, edges.len());
        for _ in 0..n { ug.add_node(()); }
        let mut gm = UnGraphMap::<u32, f64>::new();
        for i in 0..n as u32 { gm.add_node(i); }
        for &(a, b, c) in &edges {
            ug.add_edge(a.into(), b.into(), c);
            // GraphMap keeps one edge per pair: keep the cheaper, as a multigraph search would.
            let w = gm.edge_weight(a, b).copied().map_or(c, |o: f64| o.min(c));
            gm.add_edge(a, b, w);
        }
        let us = PetgraphSpace::weights(&ug);
        let ms = PetgraphSpace::weights(&gm);
        let reference = petgraph::algo::dijkstra(&ug, NodeIndex::new(s), None, |e| *e.weight());
        let mut e1 = Engine::new();
        let mut e2 = Engine::new();
        for t in 0..n {
            let r1 = e1.search(&us, NodeIndex::new(s), &Target(NodeIndex::new(t)), &ZeroHeuristic, &SearchParams::astar()).unwrap();
            let r2 = e2.search(&ms, s as u32, &Target(t as u32), &ZeroHeuristic, &SearchParams::astar()).unwrap();
            let want = reference.get(&NodeIndex::new(t)).copied();
            let got1 = r1.solution().map(|p| p.cost);
            let got2 = r2.solution().map(|p| p.cost);
            prop_assert_eq!(got1.is_some(), want.is_some());
            prop_assert_eq!(got2.is_some(), want.is_some());
            if let (Some(a), Some(b), Some(w)) = (got1, got2, want) {
                prop_assert!(costs_agree(a, w, 1e-9) && costs_agree(b, w, 1e-9), "{a} {b} {w}");
            }
        }
    }

    #[test]
    fn stable_graph_with_holes_and_csr_agree((pts, raw) in geometric_graph(), s in 0usize..30, t in 0usize..30) {
        let n = pts.len();
        let (s, t) = (s % n, t % n);
        let edges = weighted_edges(&pts, &raw);
        // StableGraph with every third node (other than s and t) removed: indices keep holes.
        let mut sg = StableDiGraph::<(), f64>::new();
        for _ in 0..n { sg.add_node(()); }
        for &(a, b, c) in &edges { sg.add_edge(a.into(), b.into(), c); }
        for i in (0..n).filter(|&i| i % 3 == 2 && i != s && i != t) {
            sg.remove_node(NodeIndex::new(i));
        }
        let space = PetgraphSpace::weights(&sg);
        prop_assert!(space.node_bound() <= n); // holes kept, trailing removals trimmed
        let r = Engine::new().search(&space, NodeIndex::new(s), &Target(NodeIndex::new(t)), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        let want = petgraph::algo::dijkstra(&sg, NodeIndex::new(s), Some(NodeIndex::new(t)), |e| *e.weight());
        let want = want.get(&NodeIndex::new(t)).copied();
        prop_assert_eq!(r.solution().map(|p| p.cost).is_some(), want.is_some());
        if let (Some(p), Some(w)) = (r.solution(), want) {
            prop_assert!(costs_agree(p.cost, w, 1e-9));
            prop_assert!(p.nodes.iter().all(|&m| sg.contains_node(m)));
        }

        // Csr needs sorted edges.
        let mut sorted = edges.clone();
        sorted.sort_by_key(|x| (x.0, x.1));
        let mut csr = Csr::<(), f64>::with_nodes(n);
        for &(a, b, c) in &sorted { csr.add_edge(a, b, c); }
        let cs = PetgraphSpace::weights(&csr);
        let r = Engine::new().search(&cs, s as u32, &Target(t as u32), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        let want = petgraph::algo::dijkstra(&csr, s as u32, Some(t as u32), |e| *e.weight());
        let want = want.get(&(t as u32)).copied();
        prop_assert_eq!(r.solution().is_some(), want.is_some());
        if let (Some(p), Some(w)) = (r.solution(), want) {
            prop_assert!(costs_agree(p.cost, w, 1e-9));
        }
    }

    /// The weighted-A* bound on graphs: cost ≤ ε · optimal, and the engine reports ε.
    #[test]
    fn weighted_astar_bound_holds((pts, raw) in geometric_graph(), s in 0usize..30, t in 0usize..30, eps in 1.0..4.0f64) {
        let n = pts.len();
        let (s, t) = (NodeIndex::new(s % n), NodeIndex::new(t % n));
        let g = undirected(&pts, &raw);
        let space = PetgraphSpace::weights(&g);
        let h = |m: NodeIndex| dist(g[m], g[t]);
        let mut search = adfa_search_core::BestFirst::weighted(eps);
        let mut path = Vec::new();
        let o = search.search_path(&space, SearchQuery::new(s, &Target(t), &h), &mut path).unwrap();
        let opt = Engine::new().search(&space, s, &Target(t), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        match (o.cost, opt.solution()) {
            (Some(c), Some(p)) => {
                prop_assert!(c <= eps * p.cost + 1e-9, "{c} > {eps} x {}", p.cost);
                prop_assert_eq!(o.bound, eps);
                prop_assert!(costs_agree(path_cost(&space, &path).unwrap(), c, 1e-9));
            }
            (None, None) => {}
            (a, b) => prop_assert!(false, "{:?} vs {:?}", a, b),
        }
    }

    /// The anytime drivers on graphs, as on grids: every improvement costs at most ε × the
    /// optimum (Dijkstra), its reported bound is never below the true ratio nor above ε, each
    /// one lowers the cost or the bound, and the last one (ε = 1) is optimal.
    #[test]
    fn anytime_bounds_hold((pts, raw) in geometric_graph(), s in 0usize..30, t in 0usize..30, fine in any::<bool>()) {
        let n = pts.len();
        let (s, t) = (NodeIndex::new(s % n), NodeIndex::new(t % n));
        let g = undirected(&pts, &raw);
        let space = PetgraphSpace::weights(&g);
        let h = |m: NodeIndex| dist(g[m], g[t]);
        let opt = Engine::new().search(&space, s, &Target(t), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        let schedule = if fine { "3,2.5,2,1.5,1.25,1.1,1" } else { "2.5,1.5,1" };
        let cfg = AnytimeConfig::new(schedule.parse::<EpsList>().unwrap());
        let runs = [
            AraStar::new(cfg.clone()).run(&space, SearchQuery::new(s, &Target(t), &h)).unwrap(),
            RestartingWeighted::new(cfg).run(&space, SearchQuery::new(s, &Target(t), &h)).unwrap(),
        ];
        for r in runs {
            let Some(best) = opt.solution() else {
                prop_assert!(r.solution().is_none() && r.improvements.is_empty());
                continue;
            };
            prop_assert!(!r.improvements.is_empty());
            let (mut last, mut last_bound) = (f64::INFINITY, f64::INFINITY);
            for imp in &r.improvements {
                let ratio = if best.cost > 0.0 { imp.cost / best.cost } else { 1.0 };
                prop_assert!(imp.cost <= imp.eps * best.cost + 1e-9, "{imp:?} vs optimum {}", best.cost);
                prop_assert!(imp.bound + 1e-9 >= ratio, "bound {} below the true ratio {ratio}", imp.bound);
                prop_assert!(imp.bound <= imp.eps + 1e-12 && imp.bound >= 1.0);
                prop_assert!(imp.cost < last || (imp.cost == last && imp.bound < last_bound), "{imp:?} improves nothing");
                (last, last_bound) = (imp.cost, imp.bound);
            }
            let p = r.solution().unwrap();
            prop_assert!(costs_agree(p.cost, best.cost, 1e-9), "{} vs optimum {}", p.cost, best.cost);
            prop_assert!(costs_agree(path_cost(&space, &p.nodes).unwrap(), p.cost, 1e-9));
        }
    }

    /// Splicing on a petgraph graph whose edges disappear between calls (a new adapter over
    /// the edited graph each time; node indices stay stable in a `StableGraph`): every path
    /// is valid on the current graph, starts at the robot, ends at the goal and costs no less
    /// than the optimum, for both splice targets.
    #[test]
    fn splicing_holds_on_changing_graphs((pts, raw) in geometric_graph(), s in 0usize..30, t in 0usize..30, cuts in prop::collection::vec(any::<prop::sample::Index>(), 1..4)) {
        let n = pts.len();
        let (s, t) = (NodeIndex::new(s % n), NodeIndex::new(t % n));
        let mut g = Stable::default();
        for &p in &pts { g.add_node(p); }
        for (a, b, c) in weighted_edges(&pts, &raw) { g.add_edge(a.into(), b.into(), c); }
        for target in [SpliceTarget::Goal, SpliceTarget::Rejoin] {
            let mut g = g.clone();
            let mut da = Splicing::da(EuclidToNode).with_target(target);
            let first = da.plan(&PetgraphSpace::weights(&g), s, t).unwrap();
            if first.cost.is_none() { continue; }
            for cut in &cuts {
                // Remove an edge of the current path (if it still has one).
                let path = da.path().to_vec();
                if path.len() < 2 { break; }
                let i = cut.index(path.len() - 1);
                if let Some(e) = g.find_edge(path[i], path[i + 1]) { g.remove_edge(e); }
                let space = PetgraphSpace::weights(&g);
                let out = da.update(&space, path[0], &[path[i], path[i + 1]]).unwrap();
                let fresh = Engine::new().search(&space, path[0], &Target(t), &ZeroHeuristic, &SearchParams::astar()).unwrap();
                match (out.cost, fresh.solution()) {
                    (Some(c), Some(p)) => {
                        let now = da.path();
                        prop_assert_eq!(now.first(), Some(&path[0]));
                        prop_assert_eq!(now.last(), Some(&t));
                        let walked = path_cost(&space, now);
                        prop_assert!(walked.is_some(), "spliced path invalid");
                        prop_assert!(costs_agree(walked.unwrap(), c, 1e-9));
                        prop_assert!(c + 1e-9 >= p.cost);
                    }
                    (None, None) => break,
                    (a, b) => prop_assert!(false, "{:?} vs {:?}", a, b.map(|p| p.cost)),
                }
            }
        }
    }
}

type Stable = petgraph::stable_graph::StableUnGraph<(f64, f64), f64>;
type StableSpace<'g> = PetgraphSpace<&'g Stable, adapters::Weight, f64>;

/// Straight-line distance to a node, reading positions from the graph the replanner is
/// given: a heuristic that borrows the space.
struct EuclidToNode;

struct EuclidTo<'g> {
    graph: &'g Stable,
    goal: (f64, f64),
}

impl Heuristic<NodeIndex, f64> for EuclidTo<'_> {
    fn estimate(&self, m: NodeIndex) -> f64 {
        dist(self.graph[m], self.goal)
    }
}

impl<'g> HeuristicFactory<StableSpace<'g>> for EuclidToNode {
    type Heuristic<'s>
        = EuclidTo<'g>
    where
        'g: 's;
    fn toward<'s>(&self, space: &'s StableSpace<'g>, goal: NodeIndex) -> EuclidTo<'g> {
        let graph = space.graph();
        EuclidTo {
            graph,
            goal: graph[goal],
        }
    }
}

#[test]
fn negative_and_nan_weights_are_errors_not_panics() {
    for bad in [-1.0, f64::NAN] {
        let g = DiGraph::<(), f64>::from_edges([(0, 1, 1.0), (1, 2, bad), (2, 3, 1.0)]);
        let space = PetgraphSpace::weights(&g);
        let err = Engine::new()
            .search(
                &space,
                0.into(),
                &Target(3.into()),
                &ZeroHeuristic,
                &SearchParams::astar(),
            )
            .unwrap_err();
        assert!(
            matches!(err, SearchError::InvalidEdgeCost { .. }),
            "{err:?}"
        );
    }
    // Integer weights through a signed map.
    let g = UnGraph::<(), i32>::from_edges([(0, 1, 3), (1, 2, -2)]);
    let space = PetgraphSpace::map_weights(&g, |w: &i32| i64::from(*w));
    let err = adfa_search_core::dijkstra(&space, 0.into(), 2.into()).unwrap_err();
    assert!(matches!(err, SearchError::InvalidEdgeCost { .. }));
}

#[test]
fn cost_from_edge_reference_and_predecessors() {
    // Directed: 0 → 1 → 2, 0 → 2; cost depends on the endpoints through the edge reference.
    let g = DiGraph::<u32, ()>::from_edges([(0, 1), (1, 2), (0, 2)]);
    let space = PetgraphSpace::new(&g, |e: petgraph::graph::EdgeReference<()>| {
        (e.source().index() + 2 * e.target().index()) as u32
    });
    // 0→1: 2, 1→2: 5, 0→2: 4.
    let r = adfa_search_core::dijkstra(&space, 0.into(), 2.into()).unwrap();
    assert_eq!(r.solution().unwrap().cost, 4);
    assert_eq!(space.edge_cost(1.into(), 2.into()), Some(5));
    assert_eq!(space.edge_cost(2.into(), 1.into()), None);
    let mut preds = Vec::new();
    space.predecessors(2.into(), &mut preds);
    preds.sort_by_key(|&(n, _)| n);
    assert_eq!(preds, vec![(0.into(), 4), (1.into(), 5)]);
    let mut succ = Vec::new();
    space.successors(0.into(), &mut succ);
    succ.sort_by_key(|&(n, _)| n);
    assert_eq!(succ, vec![(1.into(), 2), (2.into(), 4)]);

    // Undirected: successors and predecessors are the same neighbours.
    let u = UnGraph::<(), f64>::from_edges([(0, 1, 1.0), (2, 0, 2.0), (3, 3, 0.5)]);
    let us = PetgraphSpace::weights(&u);
    let (mut a, mut b) = (Vec::new(), Vec::new());
    us.successors(0.into(), &mut a);
    us.predecessors(0.into(), &mut b);
    a.sort_by_key(|&(n, _)| n);
    b.sort_by_key(|&(n, _)| n);
    assert_eq!(a, vec![(1.into(), 1.0), (2.into(), 2.0)]);
    assert_eq!(a, b);
    let mut loops = Vec::new();
    us.successors(3.into(), &mut loops);
    assert!(loops.iter().all(|&(n, _)| n == 3.into()));
    assert!(us.is_valid_node(3.into()));
    assert!(!us.is_valid_node(9.into()));
}

#[test]
fn out_of_range_start_is_an_error() {
    let g = DiGraph::<(), f64>::from_edges([(0, 1, 1.0)]);
    let space = PetgraphSpace::weights(&g);
    let err = Engine::new()
        .search(
            &space,
            NodeIndex::new(7),
            &Target(1.into()),
            &ZeroHeuristic,
            &SearchParams::astar(),
        )
        .unwrap_err();
    assert!(matches!(err, SearchError::InvalidStart(_)), "{err:?}");
}
