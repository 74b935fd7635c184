//! Replanning on the footprint lattice with the obstacle level while the map changes: D* Lite
//! equals a fresh lattice Dijkstra after every update (given the poses `LatticeChanges`
//! lists); splicing and ARA* paths are valid (collision-free by the independent polygon
//! oracle, connected, correctly costed).

mod common;

use adfa_footprint::{
    EuclideanTo, Footprint, LatticeChanges, LatticeCosts, LatticePose, LatticeSpace, OnCell,
    PoseChecker, heading_angle,
};
use adfa_grid_maps::{CellLayer, ChangeSet, GridMap, LevelParams, ObstacleLevel};
use adfa_search_core::{
    AnytimeConfig, AraStar, DStarLite, EpsDecrement, FromScratch, Layered, NodeCost, Replanner,
    SearchSpace, Splicing,
};
use common::{Body, Rng};
use std::cmp::Ordering;
use std::collections::BinaryHeap;

type Space<'a> = Layered<LatticeSpace<'a, f64>, OnCell<&'a ObstacleLevel<f64>>>;

fn space<'a>(g: &'a GridMap, c: &'a PoseChecker, l: &'a ObstacleLevel<f64>) -> Space<'a> {
    Layered {
        inner: LatticeSpace::new(g, c, LatticeCosts::unit(0.25)).unwrap(),
        layer: OnCell(l),
    }
}

#[derive(PartialEq)]
struct Item(f64, LatticePose);
impl Eq for Item {}
impl PartialOrd for Item {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Item {
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then_with(|| o.1.cmp(&self.1))
    }
}

/// A plain Dijkstra over `successors` (hash map, binary heap): the reference.
fn dijkstra(s: &Space, from: LatticePose, goal: LatticePose) -> Option<f64> {
    if !s.is_valid_node(from) || !s.is_valid_node(goal) {
        return None;
    }
    let mut best = std::collections::HashMap::new();
    let mut heap = BinaryHeap::new();
    best.insert(from, 0.0);
    heap.push(Item(0.0, from));
    let mut out = Vec::new();
    while let Some(Item(d, n)) = heap.pop() {
        if n == goal {
            return Some(d);
        }
        if best.get(&n).is_some_and(|&b| d > b) {
            continue;
        }
        out.clear();
        s.successors(n, &mut out);
        for &(m, c) in &out {
            let nd = d + c;
            if best.get(&m).is_none_or(|&b| nd < b) {
                best.insert(m, nd);
                heap.push(Item(nd, m));
            }
        }
    }
    None
}

fn oracle_body(fp: &Footprint) -> Body {
    let (hl, hw) = fp.half_extents_cells();
    let (ox, oy) = fp.offset_cells();
    Body { hl, hw, ox, oy }
}

/// Checks `path` on the current map: connected by lattice moves, every pose and the sweep of
/// every move free by the oracle (forward moves sampled finely, turns sampled finely), and
/// the edge costs summing to `cost`.
fn check_path(s: &Space, grid: &GridMap, body: &Body, path: &[LatticePose], cost: f64) {
    let mut sum = 0.0;
    let mut out = Vec::new();
    let pose_free = |x: f64, y: f64, th: f64| {
        // The crate treats contacts within its tolerance as free: only certain collisions fail.
        common::verdict(grid, body, x, y, th) != Some(true)
    };
    for w in path.windows(2) {
        out.clear();
        s.successors(w[0], &mut out);
        let c = out.iter().find(|(m, _)| *m == w[1]).map(|&(_, c)| c);
        let c = c.unwrap_or_else(|| panic!("{:?} -> {:?} is not a lattice move", w[0], w[1]));
        sum += c;
        let (x0, y0) = grid.xy(w[0].cell);
        let (x1, y1) = grid.xy(w[1].cell);
        let (a0, a1) = (
            heading_angle(w[0].heading as usize),
            heading_angle(w[1].heading as usize),
        );
        let mut d = a1 - a0;
        while d > std::f64::consts::PI {
            d -= 2.0 * std::f64::consts::PI;
        }
        while d < -std::f64::consts::PI {
            d += 2.0 * std::f64::consts::PI;
        }
        for k in 0..=20 {
            let t = f64::from(k) / 20.0;
            let x = f64::from(x0) + t * (f64::from(x1) - f64::from(x0));
            let y = f64::from(y0) + t * (f64::from(y1) - f64::from(y0));
            assert!(
                pose_free(x, y, a0 + t * d),
                "{:?} -> {:?} collides at t = {t}",
                w[0],
                w[1]
            );
        }
    }
    if let Some(&p) = path.first() {
        let (x, y) = grid.xy(p.cell);
        assert!(pose_free(
            f64::from(x),
            f64::from(y),
            heading_angle(p.heading as usize)
        ));
    }
    assert!(
        (sum - cost).abs() <= 1e-6 * cost.max(1.0),
        "cost {cost} but edges sum to {sum}"
    );
}

fn first_free(s: &Space, grid: &GridMap, rng: &mut Rng) -> Option<LatticePose> {
    for _ in 0..200 {
        let cell = grid.cell(
            rng.below(u64::from(grid.width())) as u32,
            rng.below(u64::from(grid.height())) as u32,
        )?;
        let p = LatticePose {
            cell,
            heading: (rng.below(16)) as u8,
        };
        if s.is_valid_node(p) {
            return Some(p);
        }
    }
    None
}

#[test]
fn replanners_on_the_lattice_follow_map_changes() {
    follow(Rng(17), 2.6, 1.4, (24, 20), 6);
}

/// A long body on larger maps: the region a change affects is smaller than the map.
#[test]
fn replanners_follow_map_changes_with_a_long_body() {
    follow(Rng(5), 6.0, 2.4, (40, 30), 1);
}

fn follow(mut rng: Rng, length: f64, width: f64, (w0, h0): (u32, u32), percent: u64) {
    let mut cases = 0;
    let mut compared = 0;
    for _case in 0..16 {
        let (w, h) = (w0 + rng.below(16) as u32, h0 + rng.below(12) as u32);
        let mut grid = common::random_grid(&mut rng, w, h, percent);
        let fp = Footprint::new(length, width, 1.0).unwrap();
        let body = oracle_body(&fp);
        let mut checker = PoseChecker::new(&grid, &fp).unwrap();
        let params = LevelParams::unit(0.0);
        let mut level = ObstacleLevel::<f64>::new(&grid, params).unwrap();
        let (start, goal) = {
            let s = space(&grid, &checker, &level);
            let (Some(a), Some(b)) = (
                first_free(&s, &grid, &mut rng),
                first_free(&s, &grid, &mut rng),
            ) else {
                continue;
            };
            if a.cell == b.cell {
                continue;
            }
            (a, b)
        };
        cases += 1;
        let mut dstar = DStarLite::new(EuclideanTo);
        let mut da = Splicing::da(EuclideanTo);
        let ara_cfg = AnytimeConfig::new(EpsDecrement::new(2.5, 0.5, 1.0).unwrap())
            .with_at_least_one_solution(true);
        let mut ara = FromScratch::new(AraStar::new(ara_cfg.clone()), EuclideanTo);
        let mut adfa = Splicing::new(
            AraStar::new(ara_cfg),
            adfa_search_core::replan::RelayRule::default(),
            EuclideanTo,
        );
        let mut robot = start;
        {
            let s = space(&grid, &checker, &level);
            let want = dijkstra(&s, start, goal);
            let o = dstar.plan(&s, start, goal).unwrap();
            assert_eq!(o.solution().is_some(), want.is_some());
            da.plan(&s, start, goal).unwrap();
            ara.plan(&s, start, goal).unwrap();
            adfa.plan(&s, start, goal).unwrap();
        }
        let mut lc = LatticeChanges::new(1);
        for _step in 0..12 {
            // Move the robot along D* Lite's path (a step or two).
            let p = Replanner::<Space>::path(&dstar);
            if p.len() > 2 {
                robot = p[1 + rng.below(2) as usize];
            }
            // A few random cells flip; keep the robot's and the goal's poses valid.
            let mut set = ChangeSet::default();
            for _ in 0..(1 + rng.below(6)) {
                // Mostly near D* Lite's path, where changes matter.
                let near = Replanner::<Space>::path(&dstar).to_vec();
                let (x, y) = if near.is_empty() || rng.below(4) == 0 {
                    (
                        rng.below(u64::from(w)) as u32,
                        rng.below(u64::from(h)) as u32,
                    )
                } else {
                    let (px, py) = grid.xy(near[rng.below(near.len() as u64) as usize].cell);
                    let dx = rng.below(9) as i64 - 4;
                    let dy = rng.below(9) as i64 - 4;
                    (
                        (i64::from(px) + dx).clamp(0, i64::from(w) - 1) as u32,
                        (i64::from(py) + dy).clamp(0, i64::from(h) - 1) as u32,
                    )
                };
                if grid.is_free_xy(x, y) {
                    set.block(x, y);
                } else {
                    set.free(x, y);
                }
            }
            let mut applied = set.apply(&mut grid).unwrap();
            lc.clear();
            lc.apply(&grid, &mut checker, &applied).unwrap();
            let mut up = level.update(&grid, &applied).unwrap();
            {
                let s = space(&grid, &checker, &level);
                if !s.is_valid_node(robot) || !s.is_valid_node(goal) {
                    // Undo: the net change is none, but both batches are reported.
                    let mut undo = ChangeSet::default();
                    for c in &applied {
                        if c.free {
                            undo.block(c.x, c.y);
                        } else {
                            undo.free(c.x, c.y);
                        }
                    }
                    applied = undo.apply(&mut grid).unwrap();
                    lc.apply(&grid, &mut checker, &applied).unwrap();
                    let more = level.update(&grid, &applied).unwrap();
                    up.changed.extend(more.changed);
                }
            }
            lc.add_cells(&up.changed);
            let changed = lc.poses_for(&grid).to_vec();
            let s = space(&grid, &checker, &level);
            assert!(s.is_valid_node(robot) && s.is_valid_node(goal));
            let want = dijkstra(&s, robot, goal);
            let o = dstar.update(&s, robot, &changed).unwrap();
            match (want, o.solution()) {
                (Some(a), Some(b)) => {
                    assert!(
                        (a - b).abs() <= 1e-9 * a.max(1.0),
                        "D* Lite {b}, Dijkstra {a}"
                    );
                    check_path(&s, &grid, &body, Replanner::<Space>::path(&dstar), b);
                    compared += 1;
                }
                (None, None) => {}
                (a, b) => panic!("Dijkstra {a:?}, D* Lite {b:?}"),
            }
            // The others may follow another path; each must be valid, and none beats optimal.
            let outs = [
                (
                    "da",
                    da.update(&s, robot, &changed).unwrap(),
                    Replanner::<Space>::path(&da).to_vec(),
                ),
                (
                    "ara",
                    ara.update(&s, robot, &changed).unwrap(),
                    Replanner::<Space>::path(&ara).to_vec(),
                ),
                (
                    "adfa",
                    adfa.update(&s, robot, &changed).unwrap(),
                    Replanner::<Space>::path(&adfa).to_vec(),
                ),
            ];
            for (name, o, path) in outs {
                assert_eq!(o.solution().is_some(), want.is_some(), "{name}");
                if let Some(c) = o.solution() {
                    assert_eq!(path.first(), Some(&robot), "{name}");
                    assert_eq!(path.last(), Some(&goal), "{name}");
                    check_path(&s, &grid, &body, &path, c);
                    assert!(c >= want.unwrap() - 1e-9, "{name} {c} below optimal");
                }
            }
        }
    }
    assert!(cases >= 6, "only {cases} cases");
    assert!(compared >= 20, "only {compared} comparisons");
}

/// Leaving out the poses `LatticeChanges` lists makes D* Lite go wrong on some change: the
/// list is what keeps it exact (the test above would not notice a list too large).
#[test]
fn dstar_lite_needs_the_listed_poses() {
    let mut grid = common::parse(&[
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
        "....................",
    ]);
    let fp = Footprint::new(2.6, 1.4, 1.0).unwrap();
    let mut checker = PoseChecker::new(&grid, &fp).unwrap();
    let level = ObstacleLevel::<f64>::new(&grid, LevelParams::unit(0.0)).unwrap();
    let start = LatticePose {
        cell: grid.cell(3, 5).unwrap(),
        heading: 0,
    };
    let goal = LatticePose {
        cell: grid.cell(16, 5).unwrap(),
        heading: 0,
    };
    let mut dstar = DStarLite::new(EuclideanTo);
    let before = dstar
        .plan(&space(&grid, &checker, &level), start, goal)
        .unwrap()
        .solution()
        .unwrap();
    // A wall on row 5 beside the path's cells, cells (9, 4..=6): the straight path collides.
    let mut set = ChangeSet::default();
    for y in 4..=6 {
        set.block(9, y);
    }
    let applied = set.apply(&mut grid).unwrap();
    let mut lc = LatticeChanges::new(1);
    lc.apply(&grid, &mut checker, &applied).unwrap();
    let listed = lc.poses_for(&grid).to_vec();
    // Only the poses at the blocked cells themselves: not enough.
    let only_cells: Vec<LatticePose> = listed
        .iter()
        .copied()
        .filter(|p| grid.xy(p.cell).0 == 9 && (4..=6).contains(&grid.xy(p.cell).1))
        .collect();
    let s = space(&grid, &checker, &level);
    let want = dijkstra(&s, start, goal).unwrap();
    assert!(want > before + 1.0);
    let mut short = DStarLite::new(EuclideanTo);
    {
        let empty = GridMap::new(20, 10).unwrap();
        let c0 = PoseChecker::new(&empty, &fp).unwrap();
        short
            .plan(&space(&empty, &c0, &level), start, goal)
            .unwrap();
    }
    let wrong = short.update(&s, start, &only_cells).unwrap().solution();
    assert_ne!(wrong, Some(want), "the short list happened to suffice");
    let right = dstar.update(&s, start, &listed).unwrap().solution();
    assert_eq!(right, Some(want));
    let _ = level.entry_cost(start.cell);
}
