//! Planning on a petgraph graph with the adfa engine.
//!
//! A small road network as a `petgraph::Graph` with node positions and edge lengths: A* with a
//! straight-line heuristic through `PetgraphSpace`, checked against `petgraph::algo::astar`;
//! then the same graph with costs from a function of the edge weight (a toll), and a
//! `StableGraph` with a closed junction.
//!
//! Run: `cargo run --example petgraph_graph`

use adfa::core::{
    DStarLite, Engine, EuclideanBy, PetgraphSpace, Replanner, SearchParams, Target, ZeroHeuristic,
};
use petgraph::graph::{NodeIndex, UnGraph};
use petgraph::stable_graph::StableUnGraph;

#[derive(Copy, Clone, Debug)]
struct Road {
    km: f64,
    toll: f64,
}

fn main() {
    // Towns with positions (km) and roads between them.
    let towns = [
        ("Ash", 0.0, 0.0),
        ("Birch", 4.0, 1.0),
        ("Cedar", 8.0, 0.0),
        ("Dale", 2.0, 5.0),
        ("Elm", 6.0, 5.0),
        ("Fir", 10.0, 4.0),
    ];
    let roads = [
        (0, 1, 0.0),
        (1, 2, 3.0), // a toll bridge
        (0, 3, 0.0),
        (3, 4, 0.0),
        (4, 5, 0.0),
        (1, 4, 0.0),
        (2, 5, 0.0),
    ];
    let mut g = UnGraph::<(&str, [f64; 2]), Road>::new_undirected();
    let ids: Vec<NodeIndex> = towns
        .iter()
        .map(|&(name, x, y)| g.add_node((name, [x, y])))
        .collect();
    let dist = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).hypot(a[1] - b[1]);
    for &(a, b, toll) in &roads {
        let km = dist(g[ids[a]].1, g[ids[b]].1);
        g.add_edge(ids[a], ids[b], Road { km, toll });
    }
    let (start, goal) = (ids[0], ids[5]);
    let name = |n: NodeIndex| g[n].0;
    let h = |n: NodeIndex| dist(g[n].1, g[goal].1);

    // 1. Shortest distance: cost = km.
    let space = PetgraphSpace::map_weights(&g, |r: &Road| r.km);
    let mut engine = Engine::new();
    let r = engine
        .search(&space, start, &Target(goal), &h, &SearchParams::astar())
        .expect("valid costs");
    let p = r.solution().expect("connected");
    let theirs =
        petgraph::algo::astar(&g, start, |n| n == goal, |e| e.weight().km, h).expect("connected");
    println!(
        "shortest: {} ({:.2} km, {} expansions); petgraph::algo::astar: {:.2} km",
        p.nodes
            .iter()
            .map(|&n| name(n))
            .collect::<Vec<_>>()
            .join(" -> "),
        p.cost,
        r.stats.expanded,
        theirs.0
    );
    assert!((p.cost - theirs.0).abs() < 1e-9);

    // The replanners take a heuristic factory: straight-line from the node positions, one line.
    let mut dstar = DStarLite::new(EuclideanBy::new(|n: NodeIndex| g[n].1));
    let planned = dstar.plan(&space, start, goal).expect("valid costs");
    assert!((planned.cost.unwrap() - p.cost).abs() < 1e-9);

    // 2. Cheapest trip: 1 km costs 0.2, plus tolls (the heuristic scales along: 0.2 per km).
    let money = PetgraphSpace::map_weights(&g, |r: &Road| 0.2 * r.km + r.toll);
    let r = engine
        .search(
            &money,
            start,
            &Target(goal),
            &|n| 0.2 * h(n),
            &SearchParams::astar(),
        )
        .expect("valid costs");
    let p = r.solution().expect("connected");
    println!(
        "cheapest: {} ({:.2} money)",
        p.nodes
            .iter()
            .map(|&n| name(n))
            .collect::<Vec<_>>()
            .join(" -> "),
        p.cost
    );
    assert!(!p.nodes.contains(&ids[2]), "the toll bridge is avoided");

    // 3. A StableGraph keeps indices when a junction closes.
    let mut sg = StableUnGraph::<[f64; 2], f64>::default();
    let sids: Vec<NodeIndex> = towns.iter().map(|&(_, x, y)| sg.add_node([x, y])).collect();
    for &(a, b, _) in &roads {
        sg.add_edge(sids[a], sids[b], dist(sg[sids[a]], sg[sids[b]]));
    }
    sg.remove_node(sids[4]); // Elm closes
    let stable = PetgraphSpace::weights(&sg);
    let r = engine
        .search(
            &stable,
            sids[0],
            &Target(sids[5]),
            &ZeroHeuristic,
            &SearchParams::astar(),
        )
        .expect("valid costs");
    let p = r.solution().expect("still connected through Cedar");
    println!(
        "with Elm closed: {} ({:.2} km)",
        p.nodes
            .iter()
            .map(|&n| towns[n.index()].0)
            .collect::<Vec<_>>()
            .join(" -> "),
        p.cost
    );
    assert!(!p.nodes.contains(&sids[4]));
}

#[test]
fn example_runs() {
    main();
}
