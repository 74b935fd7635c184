//! Moving AI `.map` parser, then what `adfa plan` does with a map: A* (checked against
//! Dijkstra), the paper's obstacle-level layer and an exact-footprint search on small maps.
#![no_main]

use adfa_footprint::{Footprint, FootprintGrid, PoseChecker};
use adfa_grid_maps::movingai::{parse_map_with, write_map};
use adfa_grid_maps::{GridSpace, LevelParams, Limits, MoveCosts, ObstacleLevel, Octile};
use adfa_search_core::{
    Engine, Layered, SearchParams, SearchSpace, Target, ZeroHeuristic, costs_agree,
};
use libfuzzer_sys::fuzz_target;

/// Keeps every map small enough for a search per input.
const LIMITS: Limits = Limits::new(1 << 14);

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(grid) = parse_map_with(text, &LIMITS) else {
        return;
    };
    let again = parse_map_with(&write_map(&grid), &LIMITS).expect("write_map output parses");
    assert_eq!(again, grid);

    let mut free = grid.cells().filter(|&c| grid.is_free(c));
    let Some(start) = free.next() else {
        return;
    };
    let goal = free.last().unwrap_or(start);
    let space = GridSpace::eight(&grid);
    let mut engine = Engine::new();
    let astar = SearchParams::astar();
    let a = engine
        .search(
            &space,
            start,
            &Target(goal),
            &Octile::new(&space, goal),
            &astar,
        )
        .expect("A* on a parsed map");
    let d = engine
        .search(&space, start, &Target(goal), &ZeroHeuristic, &astar)
        .expect("Dijkstra on a parsed map");
    assert_eq!(a.path.is_some(), d.path.is_some());
    if let (Some(p), Some(q)) = (&a.path, &d.path) {
        assert!(
            costs_agree(p.cost, q.cost, 1e-9),
            "{} vs {}",
            p.cost,
            q.cost
        );
    }

    if grid.width() > 40 || grid.height() > 40 {
        return;
    }
    let level = ObstacleLevel::new(&grid, LevelParams::unit(1.0)).expect("level layer");
    let dilated = level.dilated_map(&grid);
    let inner = GridSpace::eight(&dilated);
    let layered = Layered::new(inner, &level);
    if layered.is_valid_node(start) {
        engine
            .search(
                &layered,
                start,
                &Target(goal),
                &Octile::new(&inner, goal),
                &astar,
            )
            .expect("FA* on a parsed map");
    }
    let fp = Footprint::new(2.5, 1.2, 1.0).expect("footprint");
    if fp.check_fits(&grid).is_ok() {
        let checker = PoseChecker::new(&grid, &fp).expect("pose checker");
        let fgrid = FootprintGrid::new(&grid, &checker, MoveCosts::unit()).expect("footprint grid");
        if fgrid.is_valid_node(start) {
            engine
                .search(&fgrid, start, &Target(goal), &fgrid.octile(goal), &astar)
                .expect("footprint A*");
        }
    }
});
