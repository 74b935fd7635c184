//! JSON graph files (`adfa plan --graph`): parser and validation, then A* from the first to
//! the last node checked against Dijkstra (the scaled Euclidean heuristic must stay
//! admissible whatever the coordinates and costs).
#![no_main]

use adfa_cli::graph_file::{GraphQuery, JsonGraph};
use adfa_grid_maps::Limits;
use adfa_search_core::costs_agree;
use libfuzzer_sys::fuzz_target;

const LIMITS: Limits = Limits::new(1 << 14);

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(g) = JsonGraph::from_json_str_with(text, &LIMITS) else {
        return;
    };
    let n = g.node_count();
    if n == 0 {
        return;
    }
    let ids: Vec<u64> = (0..n as u32)
        .map(|i| g.id(adfa_cli::graph_file::GraphNode(i)).expect("dense ids"))
        .collect();
    let (s, t) = (ids[0], ids[n - 1]);
    let a = g
        .plan(s, t, &GraphQuery::astar())
        .expect("A* on a valid graph");
    let d = g
        .plan(s, t, &GraphQuery::dijkstra())
        .expect("Dijkstra on a valid graph");
    assert_eq!(a.cost.is_some(), d.cost.is_some());
    if let (Some(ca), Some(cd)) = (a.cost, d.cost) {
        assert!(costs_agree(ca, cd, 1e-9), "A* {ca} vs Dijkstra {cd}");
        assert_eq!(a.path.first(), Some(&s));
        assert_eq!(a.path.last(), Some(&t));
    }
    let w = g
        .plan(s, t, &GraphQuery::weighted(2.0))
        .expect("weighted A*");
    if let (Some(cw), Some(cd)) = (w.cost, d.cost) {
        assert!(
            cw <= 2.0 * cd + 1e-9 * cd.abs().max(1.0),
            "wA* {cw} vs 2 x {cd}"
        );
    }
});
