//! The closure adapters against the engine on an explicit space and against pathfinding-style
//! expectations.

use adfa_search_core::{
    DenseSpace, Engine, FillSpace, FnSpace, HashIndexed, SearchError, SearchParams, SearchSpace,
    Target, ZeroHeuristic, astar_fn, dijkstra_fn, path_cost,
};
use proptest::prelude::*;

/// An explicit adjacency list, dense by construction: the oracle space.
struct Adjacency(Vec<Vec<(usize, u32)>>);

impl SearchSpace for Adjacency {
    type Node = usize;
    type Cost = u32;
    fn successors(&self, n: usize, out: &mut Vec<(usize, u32)>) {
        out.extend_from_slice(&self.0[n]);
    }
}

impl DenseSpace for Adjacency {
    fn node_bound(&self) -> usize {
        self.0.len()
    }
    fn index(&self, n: usize) -> usize {
        n
    }
    fn node(&self, i: usize) -> usize {
        i
    }
}

fn random_adjacency() -> impl Strategy<Value = Vec<Vec<(usize, u32)>>> {
    (1usize..25)
        .prop_flat_map(|n| prop::collection::vec(prop::collection::vec((0..n, 0u32..20), 0..5), n))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn closure_spaces_agree_with_the_dense_oracle(adj in random_adjacency(), s in 0usize..25, t in 0usize..25) {
        let n = adj.len();
        let (s, t) = (s % n, t % n);
        let oracle = Adjacency(adj.clone());
        let want = Engine::new()
            .search(&oracle, s, &Target(t), &ZeroHeuristic, &SearchParams::astar())
            .unwrap();
        let want = want.solution().map(|p| p.cost);

        // Iterator closure borrowing the adjacency: `iter().copied()` allocates nothing.
        let got = dijkstra_fn(s, |m: usize| adj[m].iter().copied(), |m| m == t).unwrap();
        prop_assert_eq!(got.as_ref().map(|(_, c)| *c), want);
        if let Some((path, c)) = &got {
            prop_assert_eq!(path_cost(&oracle, path), Some(*c));
            prop_assert_eq!(path.first(), Some(&s));
            prop_assert_eq!(path.last(), Some(&t));
        }

        // Buffer-filling closure through HashIndexed and a kept engine.
        let fill = HashIndexed::new(FillSpace::new(|m: usize, out: &mut Vec<(usize, u32)>| {
            out.extend_from_slice(&adj[m]);
        }));
        let r = Engine::new()
            .search(&fill, s, &Target(t), &ZeroHeuristic, &SearchParams::astar())
            .unwrap();
        prop_assert_eq!(r.solution().map(|p| p.cost), want);
        prop_assert!(fill.numbered() <= n);

        // FnSpace edge_cost is the cheapest parallel edge.
        let fs = FnSpace::new(|m: usize| adj[m].clone());
        for (a, list) in adj.iter().enumerate() {
            for &(b, _) in list {
                let cheapest = list.iter().filter(|e| e.0 == b).map(|e| e.1).min();
                prop_assert_eq!(fs.edge_cost(a, b), cheapest);
            }
        }
    }
}

#[test]
fn astar_fn_on_an_implicit_infinite_grid() {
    // 4-connected infinite grid with a wall x = 3 for |y| < 5: go around it.
    let blocked = |(x, y): (i32, i32)| x == 3 && y.abs() < 5;
    let succ = |(x, y): (i32, i32)| {
        [(1, 0), (-1, 0), (0, 1), (0, -1)]
            .into_iter()
            .map(move |(dx, dy)| (x + dx, y + dy))
            .filter(move |&p| !blocked(p))
            .map(|p| (p, 1u32))
    };
    let goal = (6, 0);
    let h = move |(x, y): (i32, i32)| (goal.0 - x).unsigned_abs() + (goal.1 - y).unsigned_abs();
    let (path, cost) = astar_fn((0, 0), succ, h, |p| p == goal).unwrap().unwrap();
    // Up to y = 5 (or down to -5), across, back: 6 + 5 + 5 = 16.
    assert_eq!(cost, 16);
    assert_eq!(path.len(), 17);
    assert!(path.iter().all(|&p| !blocked(p)));
    assert!(
        path.windows(2)
            .all(|w| { (w[0].0 - w[1].0).abs() + (w[0].1 - w[1].1).abs() == 1 })
    );
}

#[test]
fn unreachable_goal_and_bad_costs() {
    let none = dijkstra_fn(0u8, |n: u8| (n < 10).then_some((n + 1, 1u32)), |n| n == 20).unwrap();
    assert!(none.is_none());
    let err = dijkstra_fn(0u8, |n: u8| [(n.wrapping_add(1), -1.0f64)], |n| n == 3).unwrap_err();
    assert!(matches!(err, SearchError::InvalidEdgeCost { .. }));
    let err = astar_fn(0i64, |n: i64| [(n + 1, f64::NAN)], |_| 0.0, |n| n == 3).unwrap_err();
    assert!(matches!(err, SearchError::InvalidEdgeCost { .. }));
}
