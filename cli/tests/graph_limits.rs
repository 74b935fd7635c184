//! JSON graph files at the edges of what is representable: size caps, costs whose sum would
//! overflow, coordinates so large that straight-line distances would (findings of the CLI
//! bad-input sweep; see `tests/cli_bad_input.rs`).

use adfa::grid::Limits;
use adfa_cli::graph_file::{GraphFileError, GraphQuery, JsonGraph, MAX_MAGNITUDE};

fn graph(nodes: &[(u64, f64, f64)], edges: &[(u64, u64, f64)]) -> String {
    let n: Vec<String> = nodes
        .iter()
        .map(|(id, x, y)| format!(r#"{{"id": {id}, "x": {x:e}, "y": {y:e}}}"#))
        .collect();
    let e: Vec<String> = edges
        .iter()
        .map(|(a, b, c)| format!(r#"{{"from": {a}, "to": {b}, "cost": {c:e}}}"#))
        .collect();
    format!(
        r#"{{"nodes": [{}], "edges": [{}]}}"#,
        n.join(","),
        e.join(",")
    )
}

#[test]
fn node_and_edge_counts_are_capped_while_parsing() {
    let text = graph(
        &[(1, 0.0, 0.0), (2, 1.0, 0.0), (3, 2.0, 0.0)],
        &[(1, 2, 1.0), (2, 3, 1.0)],
    );
    // 5 items at 4 cells each.
    assert!(JsonGraph::from_json_str_with(&text, &Limits::new(20)).is_ok());
    let e = JsonGraph::from_json_str_with(&text, &Limits::new(19)).unwrap_err();
    assert!(
        matches!(e, GraphFileError::OverLimit { max_items: 4 }),
        "{e}"
    );
    // Over the cap in the node list already.
    let e = JsonGraph::from_json_str_with(&text, &Limits::new(8)).unwrap_err();
    assert!(
        matches!(e, GraphFileError::OverLimit { max_items: 2 }),
        "{e}"
    );
    // Malformed JSON under the cap is still reported as JSON.
    let e = JsonGraph::from_json_str_with("{\"nodes\": [", &Limits::new(8)).unwrap_err();
    assert!(matches!(e, GraphFileError::Json(_)), "{e}");
}

#[test]
fn costs_that_would_overflow_a_path_are_refused() {
    let text = graph(
        &[(1, 0.0, 0.0), (2, 1.0, 0.0), (3, 2.0, 0.0)],
        &[(1, 2, 1e308), (2, 3, 1e308)],
    );
    // Each cost is finite, their sum is not: before the check, plan reported "found: cost inf".
    let e = JsonGraph::from_json_str(&text).unwrap_err();
    assert!(matches!(e, GraphFileError::CostOverflow), "{e}");
    let ok = graph(
        &[(1, 0.0, 0.0), (2, 1.0, 0.0), (3, 2.0, 0.0)],
        &[(1, 2, 4e289), (2, 3, 4e289)],
    );
    let g = JsonGraph::from_json_str(&ok).unwrap();
    assert_eq!(
        g.plan(1, 3, &GraphQuery::astar()).unwrap().cost,
        Some(8e289)
    );
}

#[test]
fn huge_coordinates_keep_the_heuristic_finite_and_admissible() {
    use adfa::core::Heuristic;
    let m = MAX_MAGNITUDE;
    let e = JsonGraph::from_json_str(&graph(&[(1, -m * 1.01, 0.0)], &[])).unwrap_err();
    assert!(
        matches!(e, GraphFileError::InvalidCoordinates { id: 1, .. }),
        "{e}"
    );
    // One expensive unit-length edge makes the straight-line scale 1e280; an isolated goal
    // 1e290 away would then get h = 1e570 = inf without the cap on the scale.
    let text = graph(
        &[(1, 0.0, 0.0), (2, 1.0, 0.0), (3, m, 0.0)],
        &[(1, 2, 1e280)],
    );
    let g = JsonGraph::from_json_str(&text).unwrap();
    // Capped at MAX_MAGNITUDE / bounding diagonal = 1 (still admissible: a smaller scale).
    assert!(g.heuristic_scale() > 0.99 && g.heuristic_scale() <= 1.0);
    let far = g.node_of(3).unwrap();
    let h = g.heuristic(far).estimate(g.node_of(1).unwrap());
    assert!(h.is_finite() && h <= m, "{h}");
    for (s, t) in [(1, 2), (2, 1), (1, 3), (3, 1)] {
        let a = g.plan(s, t, &GraphQuery::astar()).unwrap();
        let d = g.plan(s, t, &GraphQuery::dijkstra()).unwrap();
        assert_eq!(a.cost, d.cost, "{s} -> {t}");
        assert_eq!(a.status, d.status, "{s} -> {t}");
    }
    assert_eq!(
        g.plan(1, 2, &GraphQuery::astar()).unwrap().cost,
        Some(1e280)
    );
}
