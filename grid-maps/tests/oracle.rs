//! Oracle tests: the engine's A*, weighted A* and Dijkstra against an independent reference
//! Dijkstra written here on (x, y) coordinates, on random grids.

use adfa_grid_maps::{
    Cell, Connectivity, CornerPolicy, GridMap, GridSpace, Manhattan, MoveCosts, Octile,
};
use adfa_search_core::{
    Cost, Engine, SearchParams, SearchSpace, SearchStatus, Target, ZeroHeuristic, costs_agree,
    path_cost,
};
use proptest::prelude::*;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// f64 ordered by `total_cmp`, for the reference's heap.
#[derive(Copy, Clone, PartialEq)]
struct Ord64(f64);
impl Eq for Ord64 {}
impl PartialOrd for Ord64 {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Ord64 {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// Reference Dijkstra over coordinates with its own move rules (no corner cutting).
/// Whether `(x, y)` is a free cell; anything outside the map (negative too) is blocked: the
/// reference searches below walk signed coordinates.
fn free_xy(grid: &GridMap, x: i64, y: i64) -> bool {
    grid.is_free_offset((0, 0), x, y)
}

fn reference_cost(
    grid: &GridMap,
    eight: bool,
    st: f64,
    dg: f64,
    s: (i64, i64),
    t: (i64, i64),
) -> Option<f64> {
    let (w, h) = (i64::from(grid.width()), i64::from(grid.height()));
    let mut dist = vec![f64::INFINITY; (w * h) as usize];
    let idx = |x: i64, y: i64| (y * w + x) as usize;
    let mut heap = BinaryHeap::new();
    dist[idx(s.0, s.1)] = 0.0;
    heap.push(Reverse((Ord64(0.0), s.0, s.1)));
    while let Some(Reverse((Ord64(d), x, y))) = heap.pop() {
        if (x, y) == t {
            return Some(d);
        }
        if d > dist[idx(x, y)] {
            continue;
        }
        for dx in -1i64..=1 {
            for dy in -1i64..=1 {
                if (dx, dy) == (0, 0) || (!eight && dx != 0 && dy != 0) {
                    continue;
                }
                let (nx, ny) = (x + dx, y + dy);
                if !free_xy(grid, nx, ny) {
                    continue;
                }
                let diagonal = dx != 0 && dy != 0;
                if diagonal && !(free_xy(grid, x + dx, y) && free_xy(grid, x, y + dy)) {
                    continue;
                }
                let nd = d + if diagonal { dg } else { st };
                if nd < dist[idx(nx, ny)] {
                    dist[idx(nx, ny)] = nd;
                    heap.push(Reverse((Ord64(nd), nx, ny)));
                }
            }
        }
    }
    None
}

fn grid_strategy() -> impl Strategy<Value = (GridMap, (i64, i64), (i64, i64))> {
    (2u32..24, 2u32..24, 0.0f64..0.45, any::<u64>()).prop_map(|(w, h, density, seed)| {
        let mut g = GridMap::new(w, h).unwrap();
        let mut state = seed | 1;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for y in 0..h {
            for x in 0..w {
                if (next() % 1000) as f64 / 1000.0 < density {
                    g.set_free(x, y, false).unwrap();
                }
            }
        }
        let s = (
            (next() % u64::from(w)) as i64,
            (next() % u64::from(h)) as i64,
        );
        let t = (
            (next() % u64::from(w)) as i64,
            (next() % u64::from(h)) as i64,
        );
        g.set_free(s.0 as u32, s.1 as u32, true).unwrap();
        g.set_free(t.0 as u32, t.1 as u32, true).unwrap();
        (g, s, t)
    })
}

fn check_path<C: Cost>(space: &GridSpace<'_, C>, nodes: &[Cell], s: Cell, t: Cell, cost: C) {
    assert_eq!(nodes.first(), Some(&s));
    assert_eq!(nodes.last(), Some(&t));
    let walked = path_cost(space, nodes).expect("path is connected and obstacle-free");
    assert!(
        costs_agree(walked, cost, 1e-12),
        "reported {cost:?}, walked {walked:?}"
    );
}

/// The moves out of (x, y) by the rules written out on coordinates: (dx, dy, diagonal).
fn reference_moves(
    grid: &GridMap,
    eight: bool,
    corners: CornerPolicy,
    x: i64,
    y: i64,
) -> Vec<(i64, i64, bool)> {
    let mut out = Vec::new();
    for dy in -1i64..=1 {
        for dx in -1i64..=1 {
            let diagonal = dx != 0 && dy != 0;
            if (dx, dy) == (0, 0) || (diagonal && !eight) || !free_xy(grid, x + dx, y + dy) {
                continue;
            }
            if diagonal {
                let (a, b) = (free_xy(grid, x + dx, y), free_xy(grid, x, y + dy));
                let ok = match corners {
                    CornerPolicy::Never => a && b,
                    CornerPolicy::IfOneFree => a || b,
                    CornerPolicy::Always => true,
                };
                if !ok {
                    continue;
                }
            }
            out.push((x + dx, y + dy, diagonal));
        }
    }
    out.sort_unstable();
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// Successor generation (neighbour masks and move tables) against the rules written out
    /// on coordinates, for every cell, both connectivities and every corner policy, on grids
    /// edited after construction (the masks must follow every change).
    #[test]
    fn successors_match_the_rules((grid, _, _) in grid_strategy(), edits in prop::collection::vec((0u32..24, 0u32..24, any::<bool>()), 0..40)) {
        let mut grid = grid;
        for (x, y, free) in edits {
            let _ = grid.set_free(x, y, free);
        }
        let mut out = Vec::new();
        let mut padded = Vec::new();
        for corners in [CornerPolicy::Never, CornerPolicy::IfOneFree, CornerPolicy::Always] {
            for connectivity in [Connectivity::Four, Connectivity::Eight] {
                let space = GridSpace::new(&grid, connectivity, MoveCosts::paper()).with_corners(corners);
                for c in grid.cells() {
                    let (x, y) = grid.xy(c);
                    let (x, y) = (i64::from(x), i64::from(y));
                    out.clear();
                    space.successors(c, &mut out);
                    let mut got: Vec<(i64, i64, bool)> = out
                        .iter()
                        .map(|&(m, cost)| {
                            let (mx, my) = grid.xy(m);
                            (i64::from(mx), i64::from(my), cost == 14)
                        })
                        .collect();
                    got.sort_unstable();
                    let want = reference_moves(&grid, connectivity == Connectivity::Eight, corners, x, y);
                    prop_assert_eq!(got, want, "cell ({}, {}), {:?}, {:?}", x, y, connectivity, corners);
                    // The engine's padded list: a fixed length, the same moves in the same
                    // order once its self-loops are left out.
                    padded.clear();
                    space.successors_padded(c, &mut padded);
                    let moves = if connectivity == Connectivity::Eight { 8 } else { 4 };
                    prop_assert_eq!(padded.len(), moves);
                    let real: Vec<(Cell, u32)> = padded.iter().copied().filter(|&(m, _)| m != c).collect();
                    prop_assert_eq!(&real, &out);
                }
            }
        }
    }


    #[test]
    fn astar_and_dijkstra_match_reference_eight_paper_units((grid, s, t) in grid_strategy()) {
        let space = GridSpace::new(&grid, Connectivity::Eight, MoveCosts::paper());
        let (sc, tc) = (grid.offset((0, 0), s.0, s.1).unwrap(), grid.offset((0, 0), t.0, t.1).unwrap());
        let expected = reference_cost(&grid, true, 10.0, 14.0, s, t);
        let mut engine = Engine::new();
        let a = engine.search(&space, sc, &Target(tc), &Octile::new(&space, tc), &SearchParams::astar()).unwrap();
        let d = engine.search(&space, sc, &Target(tc), &ZeroHeuristic, &SearchParams::astar()).unwrap();
        prop_assert_eq!(a.solution().map(|p| f64::from(p.cost)), expected);
        prop_assert_eq!(d.solution().map(|p| f64::from(p.cost)), expected);
        if let Some(p) = a.solution() {
            check_path(&space, &p.nodes, sc, tc, p.cost);
        } else {
            prop_assert_eq!(a.status, SearchStatus::NoPath);
        }
    }

    #[test]
    fn astar_matches_reference_four((grid, s, t) in grid_strategy()) {
        let space = GridSpace::new(&grid, Connectivity::Four, MoveCosts { straight: 1u32, diagonal: 1 });
        let (sc, tc) = (grid.offset((0, 0), s.0, s.1).unwrap(), grid.offset((0, 0), t.0, t.1).unwrap());
        let expected = reference_cost(&grid, false, 1.0, 1.0, s, t);
        let a = adfa_search_core::astar(&space, sc, tc, Manhattan::new(&space, tc)).unwrap();
        prop_assert_eq!(a.solution().map(|p| f64::from(p.cost)), expected);
        if let Some(p) = a.solution() {
            check_path(&space, &p.nodes, sc, tc, p.cost);
        }
    }

    #[test]
    fn float_costs_match_reference((grid, s, t) in grid_strategy()) {
        let space = GridSpace::eight(&grid);
        let (sc, tc) = (grid.offset((0, 0), s.0, s.1).unwrap(), grid.offset((0, 0), t.0, t.1).unwrap());
        let a = adfa_search_core::astar(&space, sc, tc, Octile::new(&space, tc)).unwrap();
        let d = adfa_search_core::dijkstra(&space, sc, tc).unwrap();
        let expected = reference_cost(&grid, true, 1.0, std::f64::consts::SQRT_2, s, t);
        prop_assert_eq!(a.solution().is_some(), expected.is_some());
        prop_assert_eq!(d.solution().is_some(), expected.is_some());
        if let (Some(pa), Some(pd), Some(e)) = (a.solution(), d.solution(), expected) {
            prop_assert!(costs_agree(pa.cost, e, 1e-12), "A* {} vs reference {}", pa.cost, e);
            prop_assert!(costs_agree(pd.cost, e, 1e-12), "Dijkstra {} vs reference {}", pd.cost, e);
            check_path(&space, &pa.nodes, sc, tc, pa.cost);
        }
    }

    #[test]
    fn weighted_astar_within_bound((grid, s, t) in grid_strategy(), eps in 1.0f64..4.0) {
        let space = GridSpace::eight(&grid);
        let (sc, tc) = (grid.offset((0, 0), s.0, s.1).unwrap(), grid.offset((0, 0), t.0, t.1).unwrap());
        let opt = adfa_search_core::dijkstra(&space, sc, tc).unwrap();
        let w = adfa_search_core::weighted_astar(&space, sc, tc, Octile::new(&space, tc), eps).unwrap();
        prop_assert_eq!(opt.solution().is_some(), w.solution().is_some());
        if let (Some(po), Some(pw)) = (opt.solution(), w.solution()) {
            prop_assert!(pw.cost <= eps * po.cost + 1e-9, "{} > {} * {}", pw.cost, eps, po.cost);
            prop_assert_eq!(w.bound, eps);
            check_path(&space, &pw.nodes, sc, tc, pw.cost);
        }
    }
}

#[test]
fn engine_reuse_across_grids_of_different_sizes() {
    let mut engine = Engine::new();
    for size in [30u32, 5, 50, 3] {
        let grid = GridMap::new(size, size).unwrap();
        let space = GridSpace::eight(&grid);
        let s = grid.cell(0, 0).unwrap();
        let t = grid.cell(size - 1, size - 1).unwrap();
        let r = engine
            .search(
                &space,
                s,
                &Target(t),
                &Octile::new(&space, t),
                &SearchParams::astar(),
            )
            .unwrap();
        let p = r.solution().unwrap();
        assert!((p.cost - f64::from(size - 1) * 2f64.sqrt()).abs() < 1e-9);
        // On an empty grid with ties toward larger g, A* expands only the diagonal.
        assert_eq!(r.stats.expanded, u64::from(size));
    }
}

#[test]
fn budget_exhaustion_reports_best_so_far() {
    let grid = GridMap::new(200, 200).unwrap();
    let space = GridSpace::four(&grid);
    let s = grid.cell(0, 0).unwrap();
    let t = grid.cell(199, 199).unwrap();
    let params = SearchParams::astar()
        .with_budget(adfa_search_core::Budget::unlimited().with_max_expansions(50));
    let r = Engine::new()
        .search(&space, s, &Target(t), &ZeroHeuristic, &params)
        .unwrap();
    assert_eq!(
        r.status,
        SearchStatus::BudgetExhausted(adfa_search_core::BudgetLimit::Expansions)
    );
    assert_eq!(r.stats.expanded, 50);
    let p = r.path.unwrap();
    assert_eq!(p.nodes[0], s);
    assert!(path_cost(&space, &p.nodes).is_some());
    // A zero deadline is valid input: nothing is expanded, no panic.
    let params = SearchParams::astar().with_budget(
        adfa_search_core::Budget::unlimited().with_time_limit(std::time::Duration::ZERO),
    );
    let r = Engine::new()
        .search(&space, s, &Target(t), &ZeroHeuristic, &params)
        .unwrap();
    assert_eq!(
        r.status,
        SearchStatus::BudgetExhausted(adfa_search_core::BudgetLimit::Deadline)
    );
    assert_eq!(r.stats.expanded, 0);
}

#[test]
fn invalid_weights_and_starts_are_errors() {
    let mut grid = GridMap::new(4, 4).unwrap();
    grid.set_free(1, 1, false).unwrap();
    let space = GridSpace::eight(&grid);
    let s = grid.cell(0, 0).unwrap();
    for eps in [f64::NAN, 0.5, -1.0, f64::INFINITY] {
        assert!(adfa_search_core::weighted_astar(&space, s, s, ZeroHeuristic, eps).is_err());
    }
    let blocked = grid.cell(1, 1).unwrap();
    assert!(adfa_search_core::astar(&space, blocked, s, ZeroHeuristic).is_err());
}
