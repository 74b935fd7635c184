//! The obstacle-aware lattice heuristic: admissible (never above the true lattice cost),
//! same optimal costs as the Euclidean heuristic, fewer expansions, kept between queries to
//! the same goal and reset after map changes.

mod common;

use adfa_footprint::{
    CellGoal, Footprint, LatticeCostToGo, LatticeCosts, LatticePose, LatticeSpace, NoLayer, OnCell,
    PoseChecker,
};
use adfa_grid_maps::{Cell, ChangeSet, GridMap, ObstacleLevel};
use adfa_search_core::{
    Cost, Engine, Heuristic, Layered, NodeCost, SearchParams, SearchSpace, ZeroHeuristic,
};
use common::{Rng, free_poses, random_grid};

/// Walls with gaps, so the straight line is a poor guide.
fn walled(rng: &mut Rng, w: u32, h: u32) -> GridMap {
    let mut g = random_grid(rng, w, h, 2);
    for k in 1..4 {
        let x = k * w / 4;
        let gap = rng.below(u64::from(h - 12)) as u32 + 2;
        for y in 0..h {
            if y < gap || y > gap + 9 {
                g.set_free(x, y, false).unwrap();
            }
        }
    }
    g
}

/// Runs the same queries with the Euclidean heuristic and with the cost-to-go (kept in one
/// `LatticeCostToGo` across queries); returns (expansions Euclidean, expansions cost-to-go,
/// paths found).
fn compare<C, L>(
    grid: &GridMap,
    space: &LatticeSpace<'_, C>,
    layer: L,
    rng: &mut Rng,
    queries: usize,
) -> (u64, u64, usize)
where
    C: Cost,
    L: NodeCost<Cell, C> + NodeCost<LatticePose, C> + Copy,
{
    let ps = free_poses(space, grid);
    if ps.len() < 2 {
        return (0, 0, 0);
    }
    let layered = Layered::new(*space, layer);
    let ctg = LatticeCostToGo::new(grid);
    let (mut e_old, mut e_new, mut found) = (0, 0, 0);
    let mut engine = Engine::new();
    for _ in 0..queries {
        let s = ps[rng.below(ps.len() as u64) as usize];
        let g = ps[rng.below(ps.len() as u64) as usize].cell;
        let old = engine
            .search(
                &layered,
                s,
                &CellGoal(g),
                &space.euclidean(g),
                &SearchParams::astar(),
            )
            .unwrap();
        let h = ctg.heuristic(space, layer, g, s.cell);
        let new = Engine::new()
            .search(&layered, s, &CellGoal(g), &h, &SearchParams::astar())
            .unwrap();
        let (oc, nc) = (
            old.path.as_ref().map(|p| p.cost.to_f64()),
            new.path.as_ref().map(|p| p.cost.to_f64()),
        );
        match (oc, nc) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 1e-9, "costs differ: {a} vs {b}"),
            (None, None) => {}
            _ => panic!("reachability differs: {oc:?} vs {nc:?}"),
        }
        if oc.is_some() {
            found += 1;
        }
        e_old += old.stats.expanded;
        e_new += new.stats.expanded;
        // A second query to the same goal from another start reuses the backward search.
        let before = ctg.searches();
        let s2 = ps[rng.below(ps.len() as u64) as usize];
        let h2 = ctg.heuristic(space, layer, g, s2.cell);
        let again = Engine::new()
            .search(&layered, s2, &CellGoal(g), &h2, &SearchParams::astar())
            .unwrap();
        let want = engine
            .search(
                &layered,
                s2,
                &CellGoal(g),
                &space.euclidean(g),
                &SearchParams::astar(),
            )
            .unwrap();
        assert_eq!(ctg.searches(), before, "goal kept: no new backward search");
        assert_eq!(
            again.path.map(|p| p.cost.to_f64()),
            want.path.map(|p| p.cost.to_f64())
        );
    }
    (e_old, e_new, found)
}

#[test]
fn same_costs_as_euclidean_on_random_maps_fewer_expansions() {
    let mut rng = Rng(21);
    let fps = [
        Footprint::new(0.5, 0.3, 0.1).unwrap(),
        Footprint::new(0.6, 0.2, 0.1)
            .unwrap()
            .with_offset(0.15, 0.0)
            .unwrap(),
        Footprint::new(0.15, 0.1, 0.1).unwrap(),
    ];
    let (mut old, mut new, mut found) = (0, 0, 0);
    for fp in &fps {
        for k in 0..3 {
            let grid = if k == 0 {
                random_grid(&mut rng, 36, 28, 5)
            } else {
                walled(&mut rng, 44, 30)
            };
            let pc = PoseChecker::new(&grid, fp).unwrap();
            // f64 unit costs, no layer.
            let space = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.3)).unwrap();
            let r = compare(&grid, &space, OnCellNo, &mut rng, 4);
            (old, new, found) = (old + r.0, new + r.1, found + r.2);
            // The paper's integer costs with the FA* level as the cost layer.
            let level = ObstacleLevel::<u32>::paper(&grid, fp.inscribed_cells()).unwrap();
            let space = LatticeSpace::new(&grid, &pc, LatticeCosts::paper(3)).unwrap();
            let r = compare(&grid, &space, LevelRef(&level), &mut rng, 4);
            (old, new, found) = (old + r.0, new + r.1, found + r.2);
        }
    }
    assert!(found >= 20, "only {found} paths");
    assert!(new < old, "cost-to-go expanded {new}, Euclidean {old}");
    eprintln!("expansions: Euclidean {old}, cost-to-go {new} ({found} paths)");
}

/// `NoLayer` for both the lattice (as `OnCell`) and the 2D search.
#[derive(Copy, Clone)]
struct OnCellNo;
impl<C: Cost> NodeCost<Cell, C> for OnCellNo {
    fn entry_cost(&self, c: Cell) -> Option<C> {
        NodeCost::<Cell, C>::entry_cost(&NoLayer, c)
    }
}
impl<C: Cost> NodeCost<LatticePose, C> for OnCellNo {
    fn entry_cost(&self, p: LatticePose) -> Option<C> {
        OnCell(NoLayer).entry_cost(p)
    }
}

#[derive(Copy, Clone)]
struct LevelRef<'a>(&'a ObstacleLevel<u32>);
impl NodeCost<Cell, u32> for LevelRef<'_> {
    fn entry_cost(&self, c: Cell) -> Option<u32> {
        self.0.entry_cost(c)
    }
}
impl NodeCost<LatticePose, u32> for LevelRef<'_> {
    fn entry_cost(&self, p: LatticePose) -> Option<u32> {
        OnCell(self.0).entry_cost(p)
    }
}

#[test]
fn never_above_the_true_lattice_cost() {
    // h(pose) ≤ the exact lattice cost from the pose (Dijkstra), at every sampled pose,
    // including headings that must turn first, with and without a cost layer.
    let mut rng = Rng(33);
    let mut checked = 0;
    for fp in [
        Footprint::new(0.5, 0.3, 0.1).unwrap(),
        Footprint::new(0.3, 0.2, 0.1)
            .unwrap()
            .with_offset(-0.05, 0.03)
            .unwrap(),
    ] {
        for _ in 0..3 {
            let grid = walled(&mut rng, 36, 26);
            let pc = PoseChecker::new(&grid, &fp).unwrap();
            let level = ObstacleLevel::<u32>::paper(&grid, fp.inscribed_cells()).unwrap();
            let space = LatticeSpace::new(&grid, &pc, LatticeCosts::paper(2)).unwrap();
            let layered = Layered::new(space, LevelRef(&level));
            let ps = free_poses(&space, &grid);
            let g = ps[rng.below(ps.len() as u64) as usize].cell;
            let ctg = LatticeCostToGo::new(&grid);
            let h = ctg.heuristic(&space, LevelRef(&level), g, ps[0].cell);
            let mut engine = Engine::new();
            for _ in 0..25 {
                let p = ps[rng.below(ps.len() as u64) as usize];
                let truth = engine
                    .search(
                        &layered,
                        p,
                        &CellGoal(g),
                        &ZeroHeuristic,
                        &SearchParams::astar(),
                    )
                    .unwrap();
                let est = h.estimate(p);
                // Unreachable: any estimate is admissible.
                if let Some(path) = truth.path {
                    assert!(est <= path.cost, "h {est} > cost {} at {p:?}", path.cost);
                    assert!(est >= space.euclidean(g).estimate(p));
                    checked += 1;
                }
            }
        }
    }
    assert!(checked >= 40, "{checked}");
}

#[test]
fn unreachable_goal_and_reset_after_map_change() {
    // A wall cuts the map: the far side is unreachable (estimate = max), and after the wall
    // opens, a reset cost-to-go finds the path with the Euclidean search's cost.
    let mut grid = GridMap::new(40, 24).unwrap();
    for y in 0..24 {
        grid.set_free(20, y, false).unwrap();
        grid.set_free(21, y, false).unwrap();
    }
    let fp = Footprint::new(0.4, 0.2, 0.1).unwrap();
    let start = LatticePose {
        cell: grid.cell(5, 12).unwrap(),
        heading: 0,
    };
    let goal = grid.cell(34, 12).unwrap();
    let mut pc = PoseChecker::new(&grid, &fp).unwrap();
    let mut ctg = LatticeCostToGo::<f64>::new(&grid);
    {
        let space = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
        let h = ctg.heuristic(&space, NoLayer, goal, start.cell);
        assert_eq!(h.cost_to_go(start.cell), None);
        assert_eq!(h.estimate(start), f64::MAX);
        assert_eq!(
            h.estimate(LatticePose {
                cell: goal,
                heading: 3
            }),
            0.0
        );
        let r = Engine::new()
            .search(&space, start, &CellGoal(goal), &h, &SearchParams::astar())
            .unwrap();
        assert!(r.path.is_none());
    }
    let mut cs = ChangeSet::default();
    for y in 8..16 {
        cs.free(20, y);
        cs.free(21, y);
    }
    let changes = cs.apply(&mut grid).unwrap();
    pc.update(&grid, &changes).unwrap();
    let space = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
    ctg.reset();
    let h = ctg.heuristic(&space, NoLayer, goal, start.cell);
    let r = Engine::new()
        .search(&space, start, &CellGoal(goal), &h, &SearchParams::astar())
        .unwrap();
    let want = Engine::new()
        .search(
            &space,
            start,
            &CellGoal(goal),
            &space.euclidean(goal),
            &SearchParams::astar(),
        )
        .unwrap();
    assert!(want.path.is_some());
    assert_eq!(r.path.map(|p| p.cost), want.path.map(|p| p.cost));
    assert!(space.is_valid_node(start));
}

#[test]
fn heading_aware_is_admissible_and_consistent_in_both_lattice_models() {
    // The heading-aware bound (turns to the exit heading, then the 2D cost-to-go) against the
    // exact lattice cost (Dijkstra) at sampled poses, and h(n) ≤ c(n, m) + h(m) on every edge
    // out of them, with the FA* level as the cost layer: on the 16-heading lattice and on the
    // 8-heading model with checked turns and unheaded starts (whose turn action is two steps
    // of 22.5° paying the cell's entry cost once).
    let mut rng = Rng(57);
    let (mut checked, mut edges) = (0, 0);
    for fp in [
        Footprint::new(0.5, 0.3, 0.1).unwrap(),
        Footprint::new(0.3, 0.2, 0.1)
            .unwrap()
            .with_offset(-0.05, 0.03)
            .unwrap(),
    ] {
        for eight in [false, true] {
            for _ in 0..3 {
                let grid = walled(&mut rng, 36, 26);
                let pc = PoseChecker::new(&grid, &fp).unwrap();
                let level = ObstacleLevel::<u32>::paper(&grid, fp.inscribed_cells()).unwrap();
                let space = if eight {
                    LatticeSpace::eight_headings(&grid, &pc, LatticeCosts::paper(2))
                        .unwrap()
                        .with_unheaded_starts()
                } else {
                    LatticeSpace::new(&grid, &pc, LatticeCosts::paper(2)).unwrap()
                };
                let layered = Layered::new(space, LevelRef(&level));
                let mut ps = free_poses(&space, &grid);
                if ps.len() < 2 {
                    continue;
                }
                if eight {
                    let cells: Vec<Cell> = ps.iter().map(|p| p.cell).collect();
                    ps.extend(cells.into_iter().map(LatticePose::unheaded));
                }
                let g = ps[rng.below(ps.len() as u64) as usize].cell;
                let ctg = LatticeCostToGo::new(&grid);
                let h = ctg
                    .heuristic(&space, LevelRef(&level), g, ps[0].cell)
                    .heading_aware();
                let plain_ctg = LatticeCostToGo::new(&grid);
                let plain = plain_ctg.heuristic(&space, LevelRef(&level), g, ps[0].cell);
                let mut engine = Engine::new();
                let mut succ = Vec::new();
                for _ in 0..25 {
                    let p = ps[rng.below(ps.len() as u64) as usize];
                    let truth = engine
                        .search(
                            &layered,
                            p,
                            &CellGoal(g),
                            &ZeroHeuristic,
                            &SearchParams::astar(),
                        )
                        .unwrap();
                    let est = h.estimate(p);
                    let Some(path) = truth.path else { continue };
                    assert!(est <= path.cost, "h {est} > cost {} at {p:?}", path.cost);
                    assert!(est >= plain.estimate(p), "below the plain bound at {p:?}");
                    checked += 1;
                    succ.clear();
                    layered.successors(p, &mut succ);
                    for &(m, c) in &succ {
                        let hm = h.estimate(m);
                        assert!(
                            est <= c.saturating_add(hm),
                            "inconsistent: h({p:?}) = {est} > {c} + h({m:?}) = {hm}"
                        );
                        edges += 1;
                    }
                }
            }
        }
    }
    assert!(
        checked >= 80 && edges >= 150,
        "{checked} poses, {edges} edges"
    );
}
