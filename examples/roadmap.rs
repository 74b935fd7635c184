//! Planning a rectangular robot through a polygon map on a probabilistic roadmap, then adding
//! an obstacle and re-planning from a relay point (a turning point before the blockage).
//!
//! Run: `cargo run --example roadmap`

use adfa::core::{Engine, SearchParams, Target, path_cost};
use adfa::footprint::roadmap::{
    Bounds, NodeId, Polygon, PrmConfig, Roadmap, RoadmapConfig, VisibilityConfig,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    // A 0.7 m × 0.45 m quadruped with 5 cm clearance, in a 30 m × 20 m hall.
    let robot = RoadmapConfig::new(0.7, 0.45)?.with_clearance(0.05);
    let walls = vec![
        Polygon::rectangle([8.0, 0.0], [9.0, 14.0])?,
        Polygon::rectangle([18.0, 6.0], [19.0, 20.0])?,
        // A non-convex L-shaped shelf.
        Polygon::new(vec![
            [23.0, 2.0],
            [28.0, 2.0],
            [28.0, 3.0],
            [24.0, 3.0],
            [24.0, 6.0],
            [23.0, 6.0],
        ])?,
        Polygon::regular([13.0, 16.0], 1.5, 6)?,
    ];
    let hall = Bounds::new([0.0, 0.0], [30.0, 20.0])?;
    let mut roadmap = Roadmap::prm(robot, walls.clone(), &PrmConfig::new(hall, 1500, 10, 42))?;
    println!(
        "PRM: {} nodes, {} edges ({} usable)",
        roadmap.node_count(),
        roadmap.edge_count(),
        roadmap.edges().filter(|e| e.free).count()
    );

    // Snap start and goal to the nearest usable nodes.
    let start = roadmap
        .nearest_free_node([1.0, 1.0])
        .ok_or("no start node")?;
    let goal = roadmap
        .nearest_free_node([29.0, 1.0])
        .ok_or("no goal node")?;
    let mut engine = Engine::new();
    let r = engine.search(
        &roadmap,
        start,
        &Target(goal),
        &roadmap.euclidean(goal),
        &SearchParams::astar(),
    )?;
    let path = r.solution().ok_or("no path")?.clone();
    let turns = roadmap.turning_points(&path.nodes, 10f64.to_radians());
    println!(
        "path: {} nodes, {:.2} m, {} expansions, {} turning points",
        path.nodes.len(),
        path.cost,
        r.stats.expanded,
        turns.len()
    );

    // A crate falls onto the path, halfway along.
    let mid = roadmap
        .position(path.nodes[path.nodes.len() / 2])
        .ok_or("unknown node")?;
    let crate_ = Polygon::rectangle([mid[0] - 0.8, mid[1] - 0.8], [mid[0] + 0.8, mid[1] + 0.8])?;
    let (crate_id, changes) = roadmap.add_obstacle(crate_)?;
    let keep = changes.valid_prefix(&path.nodes);
    println!(
        "crate: {} edges and {} nodes blocked; the old path stays valid for {} of {} nodes",
        changes.blocked_edges().count(),
        changes.blocked_nodes().count(),
        keep,
        path.nodes.len()
    );
    assert!(changes.invalidates(&path.nodes));
    assert!(path_cost(&roadmap, &path.nodes).is_none());

    // Re-plan from a relay: the last turning point strictly inside the valid prefix (or the
    // start), keep the old path up to it, search the rest, splice.
    // TODO(lead): switch to SplicingReplanner once merged.
    let relay = turns
        .iter()
        .copied()
        .filter(|&i| i + 1 < keep)
        .max()
        .unwrap_or(0);
    let r = engine.search(
        &roadmap,
        path.nodes[relay],
        &Target(goal),
        &roadmap.euclidean(goal),
        &SearchParams::astar(),
    )?;
    let tail = r.solution().ok_or("no way around the crate")?;
    let mut spliced: Vec<NodeId> = path.nodes[..relay].to_vec();
    spliced.extend_from_slice(&tail.nodes);
    let cost = path_cost(&roadmap, &spliced).ok_or("spliced path invalid")?;
    println!(
        "re-planned from node {relay} of the old path: {:.2} m ({} expansions)",
        cost, r.stats.expanded
    );

    // Removing the crate frees exactly what it blocked.
    let freed = roadmap.remove_obstacle(crate_id)?;
    assert_eq!(freed.freed_edges().count(), changes.blocked_edges().count());

    // The same map as a visibility graph over the inflated corners.
    let mut vis = Roadmap::visibility(
        robot,
        walls,
        &VisibilityConfig {
            bounds: Some(hall),
            ..VisibilityConfig::default()
        },
    )?;
    let (s, g) = (vis.add_node([1.0, 1.0])?, vis.add_node([29.0, 1.0])?);
    vis.connect_visible(s)?;
    vis.connect_visible(g)?;
    let r = engine.search(
        &vis,
        s,
        &Target(g),
        &vis.euclidean(g),
        &SearchParams::astar(),
    )?;
    let p = r.solution().ok_or("no visibility path")?;
    println!(
        "visibility graph: {} nodes, {} edges; path {:.2} m (PRM: {:.2} m)",
        vis.node_count(),
        vis.edge_count(),
        p.cost,
        path.cost
    );
    Ok(())
}

#[test]
fn example_runs() {
    main().expect("the example runs");
}
