//! Cost layers: the paper's rule on hand-drawn maps, FA* never entering dilated cells, and
//! incremental updates agreeing with rebuilds.

use adfa_grid_maps::layers::{
    Boundary, CellLayer, Dilation, DistanceField, Inflation, InflationParams, LevelKind,
    LevelParams, ObstacleLevel, min_clearance,
};
use adfa_grid_maps::{Cell, ChangeSet, GridMap, GridSpace, MoveCosts, Octile};
use adfa_search_core::{Layered, NodeCost, SearchSpace, astar, dijkstra, path_cost};
use proptest::prelude::*;

fn parse(rows: &[&str]) -> GridMap {
    let mut g = GridMap::new(rows[0].len() as u32, rows.len() as u32).unwrap();
    for (y, r) in rows.iter().enumerate() {
        for (x, ch) in r.chars().enumerate() {
            if ch == '#' {
                g.set_free(x as u32, y as u32, false).unwrap();
            }
        }
    }
    g
}

/// One character per cell: O obstacle, D dilated, I inside, E/C edge/corner on ring 1, e/c on
/// ring 2, `.` free.
fn kinds<C: adfa_search_core::Cost>(grid: &GridMap, level: &ObstacleLevel<C>) -> Vec<String> {
    (0..grid.height())
        .map(|y| {
            (0..grid.width())
                .map(|x| match level.kind(grid.cell(x, y).unwrap()) {
                    LevelKind::Free => '.',
                    LevelKind::Obstacle => 'O',
                    LevelKind::Dilated => 'D',
                    LevelKind::Inside => 'I',
                    LevelKind::Edge { ring: 1 } => 'E',
                    LevelKind::Corner { ring: 1 } => 'C',
                    LevelKind::Edge { .. } => 'e',
                    LevelKind::Corner { .. } => 'c',
                })
                .collect()
        })
        .collect()
}

fn params(radius: f64, rings: u32) -> LevelParams {
    LevelParams {
        rings,
        boundary: Boundary::Free,
        ..LevelParams::paper(radius)
    }
}

#[test]
fn block_has_edges_along_its_sides_and_corners_at_its_corners() {
    let g = parse(&["......", "......", "..##..", "..##..", "......", "......"]);
    let level = ObstacleLevel::<u32>::new(&g, params(0.0, 1)).unwrap();
    assert_eq!(
        kinds(&g, &level),
        ["......", ".CEEC.", ".EOOE.", ".EOOE.", ".CEEC.", "......"]
    );
    let at = |x, y| g.cell(x, y).unwrap();
    assert_eq!(level.entry_cost(at(2, 1)), Some(15)); // edge: F0
    assert_eq!(level.entry_cost(at(1, 1)), Some(5)); // corner: F1
    assert_eq!(level.entry_cost(at(0, 0)), Some(0));
    assert_eq!(level.entry_cost(at(2, 2)), None);
}

#[test]
fn second_ring_decays_and_follows_the_same_rule() {
    let g = parse(&[
        "........", "........", "...##...", "...##...", "........", "........", "........",
    ]);
    let level = ObstacleLevel::<u32>::new(&g, params(0.0, 2)).unwrap();
    assert_eq!(
        kinds(&g, &level),
        [
            ".ceeeec.", ".eCEECe.", ".eEOOEe.", ".eEOOEe.", ".eCEECe.", ".ceeeec.", "........"
        ]
    );
    let at = |x, y| g.cell(x, y).unwrap();
    assert_eq!(level.entry_cost(at(3, 0)), Some(8)); // ring 2 edge: round(15 / 2)
    assert_eq!(level.entry_cost(at(1, 0)), Some(3)); // ring 2 corner: round(5 / 2)
    let unit = ObstacleLevel::<f64>::new(
        &g,
        LevelParams {
            boundary: Boundary::Free,
            ..LevelParams::unit(0.0)
        },
    )
    .unwrap();
    assert_eq!(unit.entry_cost(at(3, 1)), Some(1.5));
    assert_eq!(unit.entry_cost(at(3, 0)), Some(0.75));
    assert_eq!(unit.entry_cost(at(2, 1)), Some(0.5));
}

#[test]
fn enclosed_pocket_is_inside_and_impassable() {
    let g = parse(&[".....", "..#..", ".#.#.", "..#..", "....."]);
    let level = ObstacleLevel::<u32>::new(&g, params(0.0, 1)).unwrap();
    let at = |x, y| g.cell(x, y).unwrap();
    assert_eq!(level.kind(at(2, 2)), LevelKind::Inside);
    assert_eq!(level.entry_cost(at(2, 2)), None);
    // A cell with two obstacle and two ring neighbours is an edge, not inside.
    assert_eq!(level.kind(at(1, 1)), LevelKind::Edge { ring: 1 });
}

#[test]
fn channel_left_open_by_dilation_stays_passable_at_a_cost() {
    // Three free rows between walls; radius 1 dilates the outer two, one row is left.
    let g = parse(&[
        "##########",
        "..........",
        "..........",
        "..........",
        "##########",
    ]);
    let level = ObstacleLevel::<u32>::new(&g, params(1.0, 2)).unwrap();
    let at = |x, y| g.cell(x, y).unwrap();
    for x in 0..10 {
        assert_eq!(level.kind(at(x, 1)), LevelKind::Dilated);
        assert_eq!(level.kind(at(x, 3)), LevelKind::Dilated);
        // Barrier above and below, channel cells beside: l = 4 but not enclosed → edge.
        assert_eq!(level.kind(at(x, 2)), LevelKind::Edge { ring: 1 }, "x = {x}");
    }
    let dilated = level.dilated_map(&g);
    let space = Layered::new(
        GridSpace::new(&dilated, Default::default(), MoveCosts::paper()),
        &level,
    );
    let r = astar(
        &space,
        at(0, 2),
        at(9, 2),
        Octile::new(&space.inner, at(9, 2)),
    )
    .unwrap();
    let path = r.path.expect("the channel must stay open");
    assert_eq!(path.nodes.len(), 10);
    assert_eq!(path.cost, 9 * (10 + 15)); // every entered cell pays F0
}

#[test]
fn paths_move_off_walls() {
    // A wall along row 0; start and goal beside it.
    let mut rows = vec!["#".repeat(20)];
    rows.extend((0..6).map(|_| ".".repeat(20)));
    let rows: Vec<&str> = rows.iter().map(|s| s.as_str()).collect();
    let g = parse(&rows);
    let level = ObstacleLevel::<u32>::new(&g, params(0.0, 2)).unwrap();
    let space = Layered::new(
        GridSpace::new(&g, Default::default(), MoveCosts::paper()),
        &level,
    );
    let (s, t) = (g.cell(0, 1).unwrap(), g.cell(19, 1).unwrap());
    let path = astar(&space, s, t, Octile::new(&space.inner, t))
        .unwrap()
        .path
        .unwrap();
    let oracle = dijkstra(&space, s, t).unwrap().path.unwrap();
    assert_eq!(path.cost, oracle.cost);
    assert_eq!(path_cost(&space, &path.nodes), Some(path.cost));
    let on_ring1 = path.nodes.iter().filter(|&&c| g.xy(c).1 == 1).count();
    assert_eq!(on_ring1, 2, "only start and goal beside the wall");
    assert!(path.nodes.iter().any(|&c| g.xy(c).1 == 3));
    assert!(path.cost < 19 * (10 + 15));
}

fn random_grid(seed: u64, w: u32, h: u32, density: u64) -> GridMap {
    let mut s = seed.wrapping_mul(0x9E3779B97F4A7C15) | 1;
    let mut g = GridMap::new(w, h).unwrap();
    for y in 0..h {
        for x in 0..w {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            if s % 100 < density {
                g.set_free(x, y, false).unwrap();
            }
        }
    }
    g
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    #[test]
    fn fa_star_never_enters_dilated_cells(seed in 0u64..10_000, radius in 0.0f64..2.6) {
        let g = random_grid(seed, 24, 18, 10);
        let level = ObstacleLevel::<f64>::unit(&g, radius).unwrap();
        let dilated = level.dilated_map(&g);
        let space = Layered::new(GridSpace::eight(&dilated), &level);
        let free: Vec<Cell> = g.cells().filter(|&c| !level.is_blocked(c)).collect();
        prop_assume!(free.len() >= 2);
        let (s, t) = (free[seed as usize % free.len()], free[(seed as usize * 7 + 3) % free.len()]);
        let r = astar(&space, s, t, Octile::new(&space.inner, t)).unwrap();
        let d = dijkstra(&space, s, t).unwrap();
        prop_assert_eq!(r.path.is_some(), d.path.is_some());
        if let (Some(p), Some(q)) = (r.path, d.path) {
            prop_assert!((p.cost - q.cost).abs() < 1e-9);
            for &c in &p.nodes {
                prop_assert!(!level.is_dilated(c) && !level.is_blocked(c));
                prop_assert!(level.field().distance(c) >= radius as f32);
            }
            prop_assert!(path_cost(&space, &p.nodes).is_some());
        }
    }

    /// FA*'s space as the engine reads it: the padded list keeps its length, and without its
    /// self-loops it is the layered successor list (impassable cells dropped, level costs
    /// added), move for move.
    #[test]
    fn layered_padded_successors_are_the_successors_plus_self_loops(seed in 0u64..10_000, radius in 0.0f64..2.6) {
        let g = random_grid(seed, 24, 18, 20);
        let level = ObstacleLevel::<u32>::new(&g, LevelParams::paper(radius)).unwrap();
        let space = Layered::new(GridSpace::new(&g, adfa_grid_maps::Connectivity::Eight, MoveCosts::paper()), &level);
        let (mut plain, mut padded) = (Vec::new(), Vec::new());
        for c in g.cells() {
            plain.clear();
            padded.clear();
            space.successors(c, &mut plain);
            space.successors_padded(c, &mut padded);
            prop_assert_eq!(padded.len(), 8);
            let real: Vec<(Cell, u32)> = padded.iter().copied().filter(|&(m, _)| m != c).collect();
            prop_assert_eq!(&real, &plain);
        }
    }

    #[test]
    fn incremental_updates_equal_rebuilds(seed in 0u64..10_000, radius in 0.0f64..3.0, rings in 0u32..4) {
        let mut g = random_grid(seed, 40, 32, 7);
        let lp = LevelParams { rings, ..LevelParams::paper(radius) };
        let mut level = ObstacleLevel::<u32>::new(&g, lp).unwrap();
        let ip = InflationParams::new(radius, radius + 3.0, 1.5);
        let mut infl = Inflation::<f64>::new(&g, ip).unwrap();
        let mut dil = Dilation::new(&g, radius).unwrap();
        let mut s = seed;
        for _ in 0..3 {
            let mut cs = ChangeSet::default();
            for _ in 0..(1 + s % 3) {
                s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
                let (x, y) = ((s >> 33) as u32 % 40, (s >> 17) as u32 % 32);
                if (s >> 5) % 2 == 0 { cs.block(x, y) } else { cs.free(x, y) }
            }
            let before: Vec<Option<u32>> = g.cells().map(|c| level.entry_cost(c)).collect();
            let applied = cs.apply(&mut g).unwrap();
            let up = level.update(&g, &applied).unwrap();
            infl.update(&g, &applied).unwrap();
            dil.update(&g, &applied).unwrap();
            let fresh = ObstacleLevel::<u32>::new(&g, lp).unwrap();
            let fresh_infl = Inflation::<f64>::new(&g, ip).unwrap();
            let fresh_dil = Dilation::new(&g, radius).unwrap();
            for (k, c) in g.cells().enumerate() {
                prop_assert_eq!(level.kind(c), fresh.kind(c));
                prop_assert_eq!(infl.level(c), fresh_infl.level(c));
                prop_assert_eq!(dil.is_blocked(c), fresh_dil.is_blocked(c));
                if before[k] != level.entry_cost(c) {
                    prop_assert!(up.changed.contains(&c), "changed cell not reported");
                    let (x, y) = g.xy(c);
                    prop_assert!(up.regions.iter().any(|r| r.contains(x, y)));
                }
            }
        }
    }
}

#[test]
fn updates_are_local() {
    let mut g = GridMap::new(256, 256).unwrap();
    let mut level = ObstacleLevel::<u32>::paper(&g, 3.0).unwrap();
    let mut cs = ChangeSet::default();
    cs.block(100, 100);
    let applied = cs.apply(&mut g).unwrap();
    let up = level.update(&g, &applied).unwrap();
    // Reach: ⌈3 + ½⌉ for the distances, + 2 rings + 1 for l → a 25 × 25 window at most.
    assert!(level.reach() <= 8);
    assert!(up.recomputed() <= 17 * 17, "{}", up.recomputed());
    assert!(!up.changed.is_empty());
    assert!(
        level.is_blocked(g.cell(103, 100).unwrap()) || level.is_dilated(g.cell(102, 100).unwrap())
    );
}

#[test]
fn inflation_falls_with_distance() {
    let mut g = GridMap::new(30, 30).unwrap();
    g.set_free(15, 15, false).unwrap();
    let p = InflationParams {
        boundary: Boundary::Free,
        ..InflationParams::new(2.0, 8.0, 15.0)
    };
    let inf = Inflation::<u32>::new(&g, p).unwrap();
    let field = DistanceField::new(&g, Boundary::Free);
    let mut cells: Vec<Cell> = g.cells().filter(|&c| g.is_free(c)).collect();
    cells.sort_by(|a, b| field.distance(*a).total_cmp(&field.distance(*b)));
    let mut last = u32::MAX;
    for c in cells {
        let d = field.distance(c);
        match inf.entry_cost(c) {
            None => assert!(d < 2.0),
            Some(v) => {
                assert!(d >= 2.0);
                assert!(v <= last, "cost rises with distance at {d}");
                last = v;
                if d >= 8.0 {
                    assert_eq!(v, 0);
                }
                let want = p.cost_at(f64::from(d)).unwrap();
                assert!((f64::from(v) - want).abs() <= 0.5 + 15.0 / 254.0);
            }
        }
    }
    assert!(Inflation::<u32>::new(&g, InflationParams::new(3.0, 1.0, 1.0)).is_err());
    assert!(Inflation::<u32>::new(&g, InflationParams::new(f64::NAN, 1.0, 1.0)).is_err());
}

#[test]
fn invalid_parameters_are_errors() {
    let g = GridMap::new(5, 5).unwrap();
    assert!(ObstacleLevel::<u32>::paper(&g, -1.0).is_err());
    assert!(ObstacleLevel::<u32>::paper(&g, f64::NAN).is_err());
    assert!(
        ObstacleLevel::<u32>::new(
            &g,
            LevelParams {
                f0: -3.0,
                ..LevelParams::paper(1.0)
            }
        )
        .is_err()
    );
    assert!(
        ObstacleLevel::<u32>::new(
            &g,
            LevelParams {
                rings: 1000,
                ..LevelParams::paper(1.0)
            }
        )
        .is_err()
    );
    assert!(
        ObstacleLevel::<u32>::new(
            &g,
            LevelParams {
                f0: 1e12,
                ..LevelParams::paper(1.0)
            }
        )
        .is_err()
    );
    assert!(Dilation::new(&g, f64::INFINITY).is_err());
    let mut level = ObstacleLevel::<u32>::paper(&g, 1.0).unwrap();
    let other = GridMap::new(6, 5).unwrap();
    assert!(level.update(&other, &[]).is_err());
}

#[test]
fn min_clearance_matches_brute_force() {
    let g = random_grid(77, 20, 20, 12);
    let path: Vec<Cell> = g.cells().filter(|&c| g.is_free(c)).take(40).collect();
    let mut best = f64::INFINITY;
    for &c in &path {
        let (x, y) = g.xy(c);
        for o in g.cells().filter(|&o| !g.is_free(o)) {
            let (ox, oy) = g.xy(o);
            let hx = (f64::from(x.abs_diff(ox)) - 0.5).max(0.0);
            let hy = (f64::from(y.abs_diff(oy)) - 0.5).max(0.0);
            best = best.min(hx.hypot(hy));
        }
    }
    let got = min_clearance(&g, &path, 0.1);
    assert!((got - best * 0.1).abs() < 1e-6, "{got} vs {}", best * 0.1);
    assert_eq!(min_clearance(&g, &[], 0.1), f64::INFINITY);
}
