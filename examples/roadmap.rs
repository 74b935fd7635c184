//! Planning a rectangular robot through a polygon map on a probabilistic roadmap, then adding
//! an obstacle and re-planning by splicing (DA*): the relay point is a geometric turning point
//! before the blockage.
//!
//! Run: `cargo run --example roadmap`

use adfa::core::replan::{Replanner, Splicing};
use adfa::core::{Engine, SearchParams, Target, path_cost};
use adfa::footprint::roadmap::{
    Bounds, DirectionChange, EuclideanTo, NodeId, Polygon, PrmConfig, Roadmap, RoadmapConfig,
    VisibilityConfig,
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
    // DA* on the roadmap: the splicing replanner with the straight-line heuristic, relay
    // candidates at the path's geometric turning points (direction change above 10°).
    let mut da = Splicing::da(EuclideanTo).with_turning_rule(DirectionChange {
        min_angle: 10f64.to_radians(),
    });
    let first = da.plan(&roadmap, start, goal)?;
    let path: Vec<NodeId> = da.path().to_vec();
    let first_cost = first.cost.ok_or("no path")?;
    println!(
        "path: {} nodes, {:.2} m, {} expansions, {} turning points",
        path.len(),
        first_cost,
        first.stats.expanded,
        roadmap.turning_points(&path, 10f64.to_radians()).len()
    );

    // The robot walks a quarter of the way; then a crate falls onto the path, halfway along.
    let walker = path[path.len() / 4];
    let mid = roadmap
        .position(path[path.len() / 2])
        .ok_or("unknown node")?;
    let crate_ = Polygon::rectangle([mid[0] - 0.8, mid[1] - 0.8], [mid[0] + 0.8, mid[1] + 0.8])?;
    let (crate_id, changes) = roadmap.add_obstacle(crate_)?;
    let ahead = &path[path.len() / 4..];
    println!(
        "crate: {} edges and {} nodes blocked; the path ahead stays valid for {} of {} nodes",
        changes.blocked_edges().count(),
        changes.blocked_nodes().count(),
        changes.valid_prefix(ahead),
        ahead.len()
    );
    assert!(changes.invalidates(ahead));
    assert!(path_cost(&roadmap, ahead).is_none());

    // Re-plan: keep the path up to a relay point before the crate, search from there, splice.
    let again = da.update(&roadmap, walker, &changes.touched_nodes())?;
    let spliced = da.path();
    let cost = again.cost.ok_or("no way around the crate")?;
    assert_eq!(spliced.first(), Some(&walker));
    assert_eq!(spliced.last(), Some(&goal));
    let walked = path_cost(&roadmap, spliced).ok_or("spliced path invalid")?;
    assert!((walked - cost).abs() <= 1e-9 * cost.max(1.0));
    let fresh = Engine::new().search(
        &roadmap,
        walker,
        &Target(goal),
        &roadmap.euclidean(goal),
        &SearchParams::astar(),
    )?;
    let optimal = fresh.solution().ok_or("no path from the robot")?.cost;
    println!(
        "{:?} from relay {:?}: {:.2} m ({} expansions; a fresh A* from the robot: {:.2} m, {} expansions)",
        again.action, again.relay, cost, again.stats.expanded, optimal, fresh.stats.expanded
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
    let r = Engine::new().search(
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
        first_cost
    );
    Ok(())
}

#[test]
fn example_runs() {
    main().expect("the example runs");
}
