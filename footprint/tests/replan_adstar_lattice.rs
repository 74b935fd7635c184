//! AD* on the footprint lattice under a changing cell layer: every path within its proven
//! bound of a fresh Dijkstra, equal to it once ε reaches 1.

mod common;

use adfa_footprint::{Footprint, LatticeCosts, LatticePose, LatticeSpace, OnCell, PoseChecker};
use adfa_grid_maps::Cell;
use adfa_search_core::{
    AdStar, Layered, Predecessors, Replanner, SearchStatus, costs_agree, dijkstra, path_cost,
};
use common::{Rng, random_grid};
use proptest::prelude::*;

type Layer<'a> = &'a dyn Fn(Cell) -> Option<f64>;
type Space<'a> = Layered<LatticeSpace<'a, f64>, OnCell<Layer<'a>>>;

/// Runs one scenario; returns (updates, paths found at ε = 1).
fn case(seed: u64) -> Result<(usize, usize), TestCaseError> {
    let mut rng = Rng(seed);
    let grid = random_grid(&mut rng, 18, 14, 3);
    let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let lat = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.3)).unwrap();
    let cells: Vec<Cell> = (0..18u32)
        .flat_map(|x| (0..14u32).map(move |y| (x, y)))
        .filter_map(|(x, y)| grid.cell(x, y))
        .filter(|&c| lat.poses_at(c).next().is_some())
        .collect();
    if cells.len() < 2 {
        return Ok((0, 0));
    }
    let (mut updates, mut exact) = (0, 0);
    let start = lat
        .poses_at(cells[rng.below(cells.len() as u64) as usize])
        .next()
        .unwrap();
    let goal = lat
        .poses_at(cells[rng.below(cells.len() as u64) as usize])
        .last()
        .unwrap();
    let size = grid.stride() * (grid.height() as usize + 2);
    let mut layer: Vec<Option<f64>> = vec![Some(0.0); size];
    let factory = |s: &Space<'_>, t: LatticePose| s.inner.euclidean(t.cell);
    let mut d = AdStar::new(factory).with_significant_change(usize::MAX);
    let mut robot = start;
    for round in 0..10 {
        let l = |c: Cell| layer[c.index()];
        let space: Space<'_> = Layered::new(lat, OnCell(&l as Layer<'_>));
        let mut changed = Vec::new();
        let out = if round == 0 {
            d.plan(&space, start, goal).unwrap()
        } else {
            let path = d.path().to_vec();
            if path.len() > 1 {
                robot = path[1];
            }
            if robot == goal {
                break;
            }
            for _ in 0..1 + rng.below(3) {
                let cell = if path.len() > 2 && rng.below(10) < 7 {
                    path[1 + rng.below(path.len() as u64 - 1) as usize].cell
                } else {
                    cells[rng.below(cells.len() as u64) as usize]
                };
                if cell != robot.cell {
                    changed.push(cell);
                }
            }
            for &c in &changed {
                layer[c.index()] = match rng.below(8) {
                    0 => None,
                    k => Some(0.25 * (k - 1) as f64),
                };
            }
            let l = |c: Cell| layer[c.index()];
            let space: Space<'_> = Layered::new(lat, OnCell(&l as Layer<'_>));
            // The poses on the changed cells, and their predecessors on the unlayered
            // lattice: `Layered` has no edges into a cell made impassable, and lattice
            // edges are not symmetric, so the replanner cannot find those on the new space.
            let mut nodes: Vec<LatticePose> = changed
                .iter()
                .flat_map(|&cell| (0..16u8).map(move |heading| LatticePose { cell, heading }))
                .collect();
            let mut preds = Vec::new();
            for &n in &nodes {
                lat.predecessors(n, &mut preds);
            }
            nodes.extend(preds.iter().map(|&(p, _)| p));
            let out = d.update(&space, robot, &nodes).unwrap();
            updates += 1;
            exact += usize::from(out.bound == 1.0 && out.cost.is_some());
            check(&space, Replanner::<Space<'_>>::path(&d), &out, robot, goal)?;
            continue;
        };
        check(&space, Replanner::<Space<'_>>::path(&d), &out, robot, goal)?;
    }
    Ok((updates, exact))
}

fn check(
    space: &Space<'_>,
    p: &[LatticePose],
    out: &adfa_search_core::ReplanOutcome<LatticePose, f64>,
    robot: LatticePose,
    goal: LatticePose,
) -> Result<(), TestCaseError> {
    let opt = dijkstra(space, robot, goal)
        .unwrap()
        .solution()
        .map(|p| p.cost);
    prop_assert_eq!(
        out.cost.is_some(),
        opt.is_some(),
        "{:?} vs {:?}",
        out.cost,
        opt
    );
    if let (Some(c), Some(o)) = (out.cost, opt) {
        prop_assert_eq!(out.status, SearchStatus::Found);
        prop_assert!(
            c <= out.bound * o * (1.0 + 1e-9) + 1e-9,
            "{} > {} x {}",
            c,
            out.bound,
            o
        );
        if out.bound == 1.0 {
            prop_assert!(costs_agree(c, o, 1e-9), "AD* {} vs Dijkstra {}", c, o);
        }
        prop_assert_eq!(p.first(), Some(&robot));
        prop_assert_eq!(p.last(), Some(&goal));
        prop_assert!(path_cost(space, p).is_some_and(|w| costs_agree(w, c, 1e-9)));
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    #[test]
    fn adstar_on_the_lattice_within_bound_and_exact_at_one(seed in any::<u64>()) {
        case(seed)?;
    }
}

#[test]
fn lattice_scenarios_do_real_work() {
    let (mut updates, mut exact) = (0, 0);
    for seed in 0..12 {
        let (u, e) = case(seed).unwrap();
        updates += u;
        exact += e;
    }
    println!("{updates} updates, {exact} optimal paths at epsilon 1");
    assert!(
        updates >= 60 && exact >= 12,
        "{updates} updates, {exact} at epsilon 1"
    );
}
