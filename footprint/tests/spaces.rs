//! Footprint-aware spaces: paths never collide (oracle), corridors, predecessors, layers.

mod common;

use adfa_footprint::{
    CellGoal, Footprint, FootprintGrid, LatticeCosts, LatticePose, LatticeSpace, OnCell,
    PoseChecker, heading_angle, turn_span,
};
use adfa_grid_maps::{Cell, GridMap, MoveCosts, ObstacleLevel};
use adfa_search_core::{
    DenseSpace, Engine, Layered, Predecessors, SearchParams, SearchSpace, Target, ZeroHeuristic,
    astar, dijkstra, path_cost,
};
use common::{Body, Rng, TOL, collides, free_poses, parse, random_grid};

fn body_of(f: &Footprint) -> Body {
    let (hl, hw) = f.half_extents_cells();
    let (ox, oy) = f.offset_cells();
    Body { hl, hw, ox, oy }
}

/// Asserts that the body never collides (oracle, shrunk by 2·TOL) at poses sampled every
/// 1/50 cell along a straight move at a fixed heading.
fn assert_move_free(grid: &GridMap, b: &Body, a: (u32, u32), z: (u32, u32), th: f64) {
    let (ax, ay, zx, zy) = (
        f64::from(a.0),
        f64::from(a.1),
        f64::from(z.0),
        f64::from(z.1),
    );
    let n = 100;
    for j in 0..=n {
        let t = f64::from(j) / f64::from(n);
        let (x, y) = (ax + t * (zx - ax), ay + t * (zy - ay));
        assert!(
            !collides(grid, b, x, y, th, 2.0 * TOL),
            "collision at ({x}, {y}, {th}) on {a:?} → {z:?}"
        );
    }
}

fn free_cells(grid: &GridMap, ok: impl Fn(Cell) -> bool) -> Vec<Cell> {
    grid.cells().filter(|&c| ok(c)).collect()
}

#[test]
fn footprint_grid_paths_never_collide() {
    let mut rng = Rng(5);
    let fps = [
        Footprint::new(0.6, 0.3, 0.1).unwrap(),
        Footprint::new(0.7, 0.3, 0.1)
            .unwrap()
            .with_offset(0.2, 0.05)
            .unwrap(),
        Footprint::new(0.12, 0.08, 0.1).unwrap(), // shorter than a diagonal move
    ];
    let mut found = 0;
    for fp in &fps {
        for _ in 0..4 {
            let grid = random_grid(&mut rng, 40, 30, 4);
            let pc = PoseChecker::new(&grid, fp).unwrap();
            let space = FootprintGrid::new(&grid, &pc, MoveCosts::unit()).unwrap();
            let cells = free_cells(&grid, |c| space.is_valid_node(c));
            if cells.len() < 2 {
                continue;
            }
            let b = body_of(fp);
            for _ in 0..3 {
                let s = cells[rng.below(cells.len() as u64) as usize];
                let g = cells[rng.below(cells.len() as u64) as usize];
                let r = astar(&space, s, g, space.octile(g)).unwrap();
                let d = dijkstra(&space, s, g).unwrap();
                assert_eq!(r.path.is_some(), d.path.is_some());
                let Some(p) = r.path else { continue };
                found += 1;
                assert!((p.cost - d.path.unwrap().cost).abs() < 1e-9);
                assert_eq!(path_cost(&space, &p.nodes), Some(p.cost));
                for w in p.nodes.windows(2) {
                    let (a, z) = (grid.xy(w[0]), grid.xy(w[1]));
                    let (dx, dy) = (
                        i64::from(z.0) - i64::from(a.0),
                        i64::from(z.1) - i64::from(a.1),
                    );
                    let th = (dy as f64).atan2(dx as f64);
                    assert_move_free(&grid, &b, a, z, th);
                    // Never a dilated cell: the reference point keeps the inscribed radius.
                    assert!(f64::from(pc.field().distance(w[1])) >= fp.inscribed_cells() - 1e-3);
                }
            }
        }
    }
    assert!(found >= 10, "only {found} paths found");
}

#[test]
fn lattice_paths_never_collide_including_turns() {
    let mut rng = Rng(9);
    let fps = [
        Footprint::new(0.6, 0.3, 0.1).unwrap(),
        Footprint::new(0.5, 0.3, 0.1)
            .unwrap()
            .with_offset(-0.1, 0.0)
            .unwrap(),
        Footprint::new(0.15, 0.1, 0.1).unwrap(), // shorter than a knight move
    ];
    let mut found = 0;
    let mut turns = 0;
    for fp in &fps {
        for _ in 0..3 {
            let grid = random_grid(&mut rng, 32, 26, 4);
            let pc = PoseChecker::new(&grid, fp).unwrap();
            let space = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.3)).unwrap();
            let poses = free_poses(&space, &grid);
            if poses.len() < 2 {
                continue;
            }
            let b = body_of(fp);
            let mut engine = Engine::new();
            for _ in 0..3 {
                let s = poses[rng.below(poses.len() as u64) as usize];
                let g = poses[rng.below(poses.len() as u64) as usize].cell;
                let h = space.euclidean(g);
                let r = engine
                    .search(&space, s, &CellGoal(g), &h, &SearchParams::astar())
                    .unwrap();
                let d = Engine::new()
                    .search(
                        &space,
                        s,
                        &CellGoal(g),
                        &ZeroHeuristic,
                        &SearchParams::astar(),
                    )
                    .unwrap();
                assert_eq!(r.path.is_some(), d.path.is_some());
                let Some(p) = r.path else { continue };
                found += 1;
                assert!(
                    (p.cost - d.path.unwrap().cost).abs() < 1e-9,
                    "A* not optimal: heuristic inadmissible?"
                );
                assert_eq!(
                    path_cost(&space, &p.nodes).map(|c| (c - p.cost).abs() < 1e-9),
                    Some(true)
                );
                for w in p.nodes.windows(2) {
                    let (a, z) = (w[0], w[1]);
                    let (ax, ay) = grid.xy(a.cell);
                    if a.cell == z.cell {
                        turns += 1;
                        let (x, y) = (f64::from(ax), f64::from(ay));
                        let t = if (usize::from(a.heading) + 1) % 16 == usize::from(z.heading) {
                            usize::from(a.heading)
                        } else {
                            usize::from(z.heading)
                        };
                        let (a0, span) = (heading_angle(t), turn_span(t));
                        for j in 0..=200 {
                            let th = a0 + span * f64::from(j) / 200.0;
                            assert!(
                                !collides(&grid, &b, x, y, th, 2.0 * TOL),
                                "turn collides at ({x}, {y}, {th})"
                            );
                        }
                    } else {
                        assert_eq!(a.heading, z.heading);
                        assert_move_free(
                            &grid,
                            &b,
                            (ax, ay),
                            grid.xy(z.cell),
                            heading_angle(a.heading.into()),
                        );
                    }
                }
            }
        }
    }
    assert!(found >= 5 && turns > 0, "{found} paths, {turns} turns");
}

#[test]
fn corridor_passable_lengthwise_refused_crosswise() {
    // A straight corridor five cells wide: the body (8 × 3 cells) fits lengthwise only.
    let mut rows = vec!["#".repeat(40); 3];
    rows.extend(vec![".".repeat(40); 5]);
    rows.extend(vec!["#".repeat(40); 3]);
    let rows: Vec<&str> = rows.iter().map(String::as_str).collect();
    let grid = parse(&rows);
    let fp = Footprint::new(0.8, 0.3, 0.1).unwrap();
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let at = |x, y| grid.cell(x, y).unwrap();
    assert!(pc.pose_free(at(20, 5), 0) && pc.pose_free(at(20, 5), 8)); // along the corridor
    assert!(!pc.pose_free(at(20, 5), 4) && !pc.pose_free(at(20, 5), 2)); // across / diagonal

    let space = FootprintGrid::new(&grid, &pc, MoveCosts::unit()).unwrap();
    let along = astar(&space, at(5, 5), at(34, 5), space.octile(at(34, 5))).unwrap();
    assert_eq!(along.path.map(|p| p.cost), Some(29.0));
    // Changing rows needs a crosswise or diagonal body: refused.
    let across = astar(&space, at(5, 4), at(34, 6), space.octile(at(34, 6))).unwrap();
    assert!(across.path.is_none());
    let mut succ = Vec::new();
    space.successors(at(20, 5), &mut succ);
    assert!(succ.iter().all(|&(c, _)| grid.xy(c).1 == 5), "{succ:?}");

    // The lattice cannot turn in it either (a 26.6° body already needs 6.3 rows).
    let lattice = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.3)).unwrap();
    let s = LatticePose {
        cell: at(5, 5),
        heading: 0,
    };
    let r = Engine::new()
        .search(
            &lattice,
            s,
            &CellGoal(at(34, 5)),
            &lattice.euclidean(at(34, 5)),
            &SearchParams::astar(),
        )
        .unwrap();
    assert_eq!(r.path.map(|p| p.cost), Some(29.0));
    let turned = Engine::new()
        .search(
            &lattice,
            s,
            &Target(LatticePose {
                cell: at(5, 5),
                heading: 4,
            }),
            &ZeroHeuristic,
            &SearchParams::astar(),
        )
        .unwrap();
    assert!(turned.path.is_none());

    // A point robot on the dilated map (radius 1.5) could change rows: the footprint is stricter.
    let level = ObstacleLevel::<f64>::unit(&grid, fp.inscribed_cells()).unwrap();
    let dilated = level.dilated_map(&grid);
    let point = adfa_grid_maps::GridSpace::eight(&dilated);
    assert!(
        astar(
            &point,
            at(5, 4),
            at(34, 6),
            adfa_grid_maps::Octile::new(&point, at(34, 6))
        )
        .unwrap()
        .path
        .is_some()
    );

    // The same corridor turned vertical is passable along its length.
    let vrow = "###.....###";
    let vgrid = parse(&[vrow; 40]);
    let vpc = PoseChecker::new(&vgrid, &fp).unwrap();
    let vspace = FootprintGrid::new(&vgrid, &vpc, MoveCosts::unit()).unwrap();
    let (vs, vg) = (vgrid.cell(5, 5).unwrap(), vgrid.cell(5, 34).unwrap());
    assert_eq!(
        astar(&vspace, vs, vg, vspace.octile(vg))
            .unwrap()
            .path
            .map(|p| p.cost),
        Some(29.0)
    );
}

fn check_predecessors<S>(space: &S, nodes: &[S::Node])
where
    S: Predecessors + DenseSpace,
    S::Cost: PartialEq,
{
    let (mut succ, mut pred) = (Vec::new(), Vec::new());
    let mut edges = 0;
    for &n in nodes {
        succ.clear();
        space.successors(n, &mut succ);
        for &(m, c) in &succ {
            pred.clear();
            space.predecessors(m, &mut pred);
            assert!(
                pred.contains(&(n, c)),
                "{n:?} → {m:?} missing from predecessors"
            );
            edges += 1;
        }
        pred.clear();
        space.predecessors(n, &mut pred);
        for &(p, c) in &pred {
            succ.clear();
            space.successors(p, &mut succ);
            assert!(succ.contains(&(n, c)), "{p:?} → {n:?} is not an edge");
        }
    }
    assert!(edges > 100, "{edges}");
}

#[test]
fn predecessors_are_the_reverse_edges() {
    let mut rng = Rng(13);
    for fp in [
        Footprint::new(0.6, 0.3, 0.1).unwrap(),
        Footprint::new(0.6, 0.3, 0.1)
            .unwrap()
            .with_offset(0.2, 0.1)
            .unwrap(),
    ] {
        let grid = random_grid(&mut rng, 30, 24, 4);
        let pc = PoseChecker::new(&grid, &fp).unwrap();
        let g8 = FootprintGrid::new(&grid, &pc, MoveCosts::paper()).unwrap();
        let cells = free_cells(&grid, |c| g8.is_valid_node(c));
        check_predecessors(&g8, &cells);
        let lat = LatticeSpace::new(&grid, &pc, LatticeCosts::paper(3)).unwrap();
        let poses: Vec<LatticePose> = cells
            .iter()
            .flat_map(|&c| lat.poses_at(c).collect::<Vec<_>>())
            .collect();
        check_predecessors(&lat, &poses);
        let lat8 = LatticeSpace::eight_headings(&grid, &pc, LatticeCosts::paper(3)).unwrap();
        let poses8: Vec<LatticePose> = cells
            .iter()
            .flat_map(|&c| lat8.poses_at(c).collect::<Vec<_>>())
            .collect();
        check_predecessors(&lat8, &poses8);
        for &p in poses.iter().take(50) {
            assert_eq!(lat.node(lat.index(p)), p);
        }
    }
}

#[test]
fn cost_layers_stack_on_footprint_spaces() {
    let mut rng = Rng(17);
    let grid = random_grid(&mut rng, 40, 30, 3);
    let fp = Footprint::new(0.5, 0.3, 0.1).unwrap();
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let level = ObstacleLevel::<u32>::paper(&grid, fp.inscribed_cells()).unwrap();
    let base = FootprintGrid::new(&grid, &pc, MoveCosts::paper()).unwrap();
    let space = Layered::new(base, &level);
    let cells = free_cells(&grid, |c| space.is_valid_node(c));
    let mut found = 0;
    for k in 0..6 {
        let (s, g) = (
            cells[k * 37 % cells.len()],
            cells[(k * 91 + 5) % cells.len()],
        );
        let r = astar(&space, s, g, base.octile(g)).unwrap();
        let d = dijkstra(&space, s, g).unwrap();
        assert_eq!(
            r.path.as_ref().map(|p| p.cost),
            d.path.as_ref().map(|p| p.cost)
        );
        if let Some(p) = r.path {
            found += 1;
            assert!(p.nodes.iter().all(|&c| !level.is_blocked(c)));
            assert_eq!(path_cost(&space, &p.nodes), Some(p.cost));
            let plain = astar(&base, s, g, base.octile(g)).unwrap().path.unwrap();
            assert!(plain.cost <= p.cost);
        }
    }
    assert!(found >= 3);
    // On the lattice through `OnCell`.
    let lat = LatticeSpace::new(&grid, &pc, LatticeCosts::paper(3)).unwrap();
    let lspace = Layered::new(lat, OnCell(&level));
    let s = lat.poses_at(cells[0]).next().unwrap();
    let g = cells[cells.len() / 2];
    let r = Engine::new()
        .search(
            &lspace,
            s,
            &CellGoal(g),
            &lat.euclidean(g),
            &SearchParams::astar(),
        )
        .unwrap();
    let d = Engine::new()
        .search(
            &lspace,
            s,
            &CellGoal(g),
            &ZeroHeuristic,
            &SearchParams::astar(),
        )
        .unwrap();
    assert_eq!(r.path.map(|p| p.cost), d.path.map(|p| p.cost));
}

#[test]
fn unheaded_starts_cost_the_best_start_heading() {
    // Brute force: from an unheaded start, the optimal cost is the minimum over the free
    // start headings of the optimal cost from that heading (Dijkstra each); the unheaded
    // pose only leaves (no edge enters it), its edges are listed among the predecessors, and
    // its dense index maps back.
    let mut rng = Rng(23);
    let (mut found, mut cheaper) = (0, 0);
    for fp in [
        Footprint::new(0.6, 0.3, 0.1).unwrap(),
        Footprint::new(0.5, 0.2, 0.1)
            .unwrap()
            .with_offset(0.1, 0.05)
            .unwrap(),
    ] {
        for eight in [true, false] {
            let grid = random_grid(&mut rng, 30, 24, 3);
            let pc = PoseChecker::new(&grid, &fp).unwrap();
            let base = if eight {
                LatticeSpace::eight_headings(&grid, &pc, LatticeCosts::unit(0.25)).unwrap()
            } else {
                LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap()
            };
            let space = base.with_unheaded_starts();
            assert!(space.has_unheaded_starts() && !base.has_unheaded_starts());
            assert_eq!(
                space.node_bound(),
                base.node_bound() + grid.padded_len(),
                "one extra state per padded cell"
            );
            let cells = free_cells(&grid, |c| base.poses_at(c).next().is_some());
            if cells.len() < 2 {
                continue;
            }
            let unheaded: Vec<LatticePose> =
                cells.iter().map(|&c| LatticePose::unheaded(c)).collect();
            assert!(unheaded.iter().all(|&u| space.is_valid_node(u)));
            assert!(!base.is_valid_node(unheaded[0]));
            for &u in unheaded.iter().take(40) {
                assert_eq!(space.node(space.index(u)), u);
                let mut pred = Vec::new();
                space.predecessors(u, &mut pred);
                assert!(pred.is_empty());
            }
            check_predecessors(&space, &unheaded);
            for _ in 0..6 {
                let s = cells[rng.below(cells.len() as u64) as usize];
                let g = cells[rng.below(cells.len() as u64) as usize];
                let search = |sp: &LatticeSpace<'_, f64>, start: LatticePose| {
                    Engine::new()
                        .search(
                            sp,
                            start,
                            &CellGoal(g),
                            &ZeroHeuristic,
                            &SearchParams::astar(),
                        )
                        .unwrap()
                        .path
                        .map(|p| p.cost)
                };
                let got = search(&space, LatticePose::unheaded(s));
                let fixed: Vec<f64> = base.poses_at(s).filter_map(|p| search(&base, p)).collect();
                let best = fixed.iter().copied().reduce(f64::min);
                assert_eq!(got.is_some(), best.is_some(), "{s:?} -> {g:?}");
                if let (Some(a), Some(b)) = (got, best) {
                    found += 1;
                    assert!((a - b).abs() < 1e-9, "{a} vs {b}");
                    // No turn is charged at the start: never dearer than any fixed heading.
                    cheaper += usize::from(fixed.iter().any(|&f| f > a + 1e-9));
                }
            }
        }
    }
    assert!(found >= 10 && cheaper > 0, "{found} {cheaper}");
}
