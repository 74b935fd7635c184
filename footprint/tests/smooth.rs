//! Path smoothing: the smoothed motion never collides (independent polygon oracle), is never
//! longer than the raw path, and keeps a requested clearance.

mod common;

use adfa_footprint::{
    CellGoal, Footprint, FootprintGrid, LatticeCosts, LatticePose, LatticeSpace, PathPiece,
    PathSmoother, PoseChecker, RoundedPath, SmoothError, SmoothedPath,
};
use adfa_grid_maps::{Cell, GridMap, MoveCosts};
use adfa_search_core::{Engine, Path, SearchParams, SearchSpace, astar};
use common::{Body, Rng, TOL, collides, free_poses, random_grid};

fn body_of(f: &Footprint) -> Body {
    let (hl, hw) = f.half_extents_cells();
    let (ox, oy) = f.offset_cells();
    Body { hl, hw, ox, oy }
}

/// The oracle on the whole motion: every segment sampled every 1/50 cell with the body along
/// it, every turn in place (the shorter way) every 1/200 of its angle.
fn assert_motion_free(grid: &GridMap, b: &Body, s: &SmoothedPath) {
    for w in s.poses.windows(2) {
        let (p, q) = (w[0], w[1]);
        let th = (q.y - p.y).atan2(q.x - p.x);
        let len = (q.x - p.x).hypot(q.y - p.y);
        let n = (len * 50.0).ceil().max(1.0) as usize;
        for j in 0..=n {
            let t = j as f64 / n as f64;
            let (x, y) = (p.x + t * (q.x - p.x), p.y + t * (q.y - p.y));
            assert!(
                !collides(grid, b, x, y, th, 2.0 * TOL),
                "segment collides at ({x}, {y}, {th})"
            );
        }
    }
    for k in 1..s.poses.len().saturating_sub(1) {
        let (prev, here) = (s.poses[k - 1], s.poses[k]);
        let a = prev.theta;
        let mut d = (here.theta - a).rem_euclid(std::f64::consts::TAU);
        if d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        }
        for j in 0..=200 {
            let th = a + d * f64::from(j) / 200.0;
            assert!(
                !collides(grid, b, here.x, here.y, th, 2.0 * TOL),
                "turn collides at ({}, {}, {th})",
                here.x,
                here.y
            );
        }
    }
}

/// An optimal path on `lat` from `s` to the cell `g` (A*, Euclidean heuristic), if any.
fn lattice_path(
    lat: &LatticeSpace<'_, f64>,
    s: LatticePose,
    g: Cell,
) -> Option<Path<LatticePose, f64>> {
    Engine::new()
        .search(
            lat,
            s,
            &CellGoal(g),
            &lat.euclidean(g),
            &SearchParams::astar(),
        )
        .unwrap()
        .path
}

#[test]
fn smoothed_paths_never_collide_and_are_never_longer() {
    let mut rng = Rng(41);
    let fps = [
        Footprint::new(0.5, 0.3, 0.1).unwrap(),
        Footprint::new(0.6, 0.2, 0.1)
            .unwrap()
            .with_offset(0.1, 0.0)
            .unwrap(),
        Footprint::new(0.2, 0.1, 0.1).unwrap(),
    ];
    let (mut smoothed, mut shorter, mut fewer, mut refused) = (0, 0, 0, 0);
    for fp in &fps {
        for _ in 0..4 {
            let grid = random_grid(&mut rng, 40, 30, 4);
            let pc = PoseChecker::new(&grid, fp).unwrap();
            let b = body_of(fp);
            let lat = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
            let g8 = FootprintGrid::new(&grid, &pc, MoveCosts::unit()).unwrap();
            let poses = free_poses(&lat, &grid);
            if poses.len() < 2 {
                continue;
            }
            for _ in 0..4 {
                let s = poses[rng.below(poses.len() as u64) as usize];
                let g = poses[rng.below(poses.len() as u64) as usize].cell;
                let mut paths = Vec::new();
                if let Some(p) = lattice_path(&lat, s, g) {
                    paths.push((true, p.nodes.iter().map(|q| q.cell).collect::<Vec<_>>()));
                }
                if g8.is_valid_node(s.cell) && g8.is_valid_node(g) {
                    if let Some(p) = astar(&g8, s.cell, g, g8.octile(g)).unwrap().path {
                        paths.push((false, p.nodes));
                    }
                }
                for (lattice, cells) in paths {
                    for clear in [0.0, fp.inscribed_cells() + 1.0] {
                        let sm = PathSmoother::new(&grid, &pc).with_min_clearance(clear);
                        match sm.smooth(&cells) {
                            Ok(r) => {
                                smoothed += 1;
                                assert_motion_free(&grid, &b, &r);
                                assert!(r.length <= r.raw_length + 1e-9);
                                assert!(r.turns <= r.raw_turns + 1, "{r:?}");
                                shorter += usize::from(r.length < r.raw_length - 1e-9);
                                fewer += usize::from(r.turns < r.raw_turns);
                                assert_eq!(r.poses.first().map(|p| (p.x, p.y)), {
                                    let (x, y) = grid.xy(cells[0]);
                                    Some((f64::from(x), f64::from(y)))
                                });
                                assert_eq!(r.poses.last().map(|p| (p.x, p.y)), {
                                    let (x, y) = grid.xy(*cells.last().unwrap());
                                    Some((f64::from(x), f64::from(y)))
                                });
                            }
                            Err(SmoothError::RawPathCollides { .. }) => {
                                // Lattice paths check their turns: always executable.
                                assert!(!lattice, "a lattice path was refused");
                                refused += 1
                            }
                            Err(e) => panic!("{e}"),
                        }
                    }
                }
            }
        }
    }
    eprintln!("{smoothed} smoothed ({shorter} shorter, {fewer} fewer turns), {refused} refused");
    assert!(
        smoothed >= 30 && shorter > 0 && fewer > 0,
        "{smoothed} {shorter} {fewer}"
    );
}

#[test]
fn raw_path_with_an_impossible_turn_is_refused() {
    // A cross of two corridors 5 cells wide: a 0.8 x 0.3 body fits each arm lengthwise and
    // stands at the crossing both ways, but cannot rotate there; the 8-connected footprint
    // model finds the path anyway (its heading changes are unchecked), the smoother refuses
    // it and the lattice finds none.
    let mut rows: Vec<String> = vec!["#".repeat(40); 40];
    for row in rows.iter_mut().take(15).skip(10) {
        row.replace_range(2..38, &".".repeat(36));
    }
    for row in rows.iter_mut().take(38).skip(2) {
        row.replace_range(18..23, ".....");
    }
    let rows: Vec<&str> = rows.iter().map(String::as_str).collect();
    let grid = common::parse(&rows);
    let fp = Footprint::new(0.8, 0.3, 0.1).unwrap();
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let g8 = FootprintGrid::new(&grid, &pc, MoveCosts::unit()).unwrap();
    let (s, g) = (grid.cell(8, 12).unwrap(), grid.cell(20, 32).unwrap());
    let Some(p) = astar(&g8, s, g, g8.octile(g)).unwrap().path else {
        panic!("the exact-grid model should find its (unexecutable) path");
    };
    let r = PathSmoother::new(&grid, &pc).smooth(&p.nodes);
    assert!(
        matches!(r, Err(SmoothError::RawPathCollides { what: "turn", .. })),
        "{r:?}"
    );
    let lat = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
    let start = LatticePose {
        cell: s,
        heading: 0,
    };
    let r = Engine::new()
        .search(
            &lat,
            start,
            &CellGoal(g),
            &lat.euclidean(g),
            &SearchParams::astar(),
        )
        .unwrap();
    assert!(r.path.is_none());
    // The 8-connected model with checked turns agrees with the lattice.
    let g8t = LatticeSpace::eight_headings(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
    let r = Engine::new()
        .search(
            &g8t,
            start,
            &CellGoal(g),
            &g8t.euclidean(g),
            &SearchParams::astar(),
        )
        .unwrap();
    assert!(r.path.is_none());
}

#[test]
fn eight_heading_model_with_checked_turns_is_executable() {
    // Every path of `LatticeSpace::eight_headings` smooths without refusal (its raw motion,
    // turns included, is free by the oracle), costs at least the unchecked exact grid's, and
    // its moves are the grid's 8 directions.
    let mut rng = Rng(57);
    let (mut found, mut dearer) = (0, 0);
    for fp in [
        Footprint::new(0.6, 0.3, 0.1).unwrap(),
        Footprint::new(0.5, 0.2, 0.1)
            .unwrap()
            .with_offset(0.1, 0.05)
            .unwrap(),
    ] {
        for _ in 0..4 {
            let grid = random_grid(&mut rng, 40, 30, 2);
            let pc = PoseChecker::new(&grid, &fp).unwrap();
            let b = body_of(&fp);
            let g8t = LatticeSpace::eight_headings(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
            let g8 = FootprintGrid::new(&grid, &pc, MoveCosts::unit()).unwrap();
            let poses = free_poses(&g8t, &grid);
            if poses.len() < 2 {
                continue;
            }
            for _ in 0..8 {
                let s = poses[rng.below(poses.len() as u64) as usize];
                let g = poses[rng.below(poses.len() as u64) as usize].cell;
                let Some(p) = lattice_path(&g8t, s, g) else {
                    continue;
                };
                found += 1;
                assert!(p.nodes.iter().all(|q| q.heading % 2 == 0));
                let cells: Vec<_> = p.nodes.iter().map(|q| q.cell).collect();
                let sm = PathSmoother::new(&grid, &pc).smooth(&cells).unwrap();
                assert_motion_free(&grid, &b, &sm);
                let plain = astar(&g8, s.cell, g, g8.octile(g)).unwrap().path.unwrap();
                assert!(plain.cost <= p.cost + 1e-9);
                dearer += usize::from(plain.cost < p.cost - 1e-9);
            }
        }
    }
    assert!(found >= 15, "{found}");
    eprintln!("{found} paths, {dearer} dearer than the unchecked exact grid");
}

/// The oracle on a rounded path: lines every 1/50 cell, arcs every 1/50 cell of arc and at
/// least 200 samples, turns in place every 1/200 of their angle; consecutive pieces join
/// (same point; same heading where a line meets an arc). Returns the arcs' count.
fn assert_rounded_free(grid: &GridMap, b: &Body, r: &RoundedPath) -> usize {
    let mut arcs = 0;
    let mut prev: Option<adfa_footprint::SmoothPose> = None;
    for piece in &r.pieces {
        let n = match piece {
            PathPiece::Line { .. } => (piece.length() * 50.0).ceil().max(1.0) as usize,
            PathPiece::Arc { .. } => {
                arcs += 1;
                ((piece.length() * 50.0).ceil() as usize).max(200)
            }
            PathPiece::Turn { .. } => 200,
        };
        let start = piece.pose_at(0.0);
        if let Some(p) = prev {
            assert!(
                (p.x - start.x).hypot(p.y - start.y) < 1e-9,
                "pieces do not join: {p:?} then {piece:?}"
            );
            if !matches!(piece, PathPiece::Turn { .. }) {
                let d = (start.theta - p.theta).rem_euclid(std::f64::consts::TAU);
                assert!(
                    d.min(std::f64::consts::TAU - d) < 1e-9,
                    "heading jumps at {piece:?}"
                );
            }
        }
        for j in 0..=n {
            let q = piece.pose_at(j as f64 / n as f64);
            assert!(
                !collides(grid, b, q.x, q.y, q.theta, 2.0 * TOL),
                "{piece:?} collides at {q:?}"
            );
        }
        prev = Some(piece.pose_at(1.0));
    }
    arcs
}

#[test]
fn rounded_corners_never_collide_and_are_never_longer() {
    // The curvature pass on smoothed lattice paths of random maps, with and without a
    // clearance: the whole motion is free by the oracle, the path is never longer than the
    // smoothed one, ends where it does, and the clearance never drops below the smoothed
    // path's (or the requested one).
    let mut rng = Rng(43);
    let fps = [
        Footprint::new(0.5, 0.3, 0.1).unwrap(),
        Footprint::new(0.6, 0.2, 0.1)
            .unwrap()
            .with_offset(0.1, 0.0)
            .unwrap(),
        Footprint::new(0.3, 0.1, 0.1).unwrap(),
    ];
    let (mut rounded, mut arcs, mut shorter, mut in_place, mut refused) = (0, 0, 0, 0, 0);
    for fp in &fps {
        for _ in 0..4 {
            let grid = random_grid(&mut rng, 40, 30, 4);
            let pc = PoseChecker::new(&grid, fp).unwrap();
            let b = body_of(fp);
            let lat = LatticeSpace::new(&grid, &pc, LatticeCosts::unit(0.25)).unwrap();
            let poses = free_poses(&lat, &grid);
            if poses.len() < 2 {
                continue;
            }
            for _ in 0..4 {
                let s = poses[rng.below(poses.len() as u64) as usize];
                let g = poses[rng.below(poses.len() as u64) as usize].cell;
                let Some(p) = lattice_path(&lat, s, g) else {
                    continue;
                };
                let cells: Vec<_> = p.nodes.iter().map(|q| q.cell).collect();
                for clear in [0.0, fp.inscribed_cells()] {
                    let sm = PathSmoother::new(&grid, &pc).with_min_clearance(clear);
                    // (The greedy smoother can still refuse a lattice path: a shortcut's
                    // arrival heading may leave the next raw turn blocked; not this pass.)
                    let Ok(smoothed) = sm.smooth(&cells) else {
                        refused += 1;
                        continue;
                    };
                    for max_radius in [3.0, 12.0] {
                        let r = sm.round_corners(&smoothed, max_radius);
                        rounded += 1;
                        let n = assert_rounded_free(&grid, &b, &r);
                        assert_eq!(n, r.arcs);
                        assert_eq!(r.arcs + r.turns_in_place, smoothed.turns, "{r:?}");
                        assert!(r.length <= smoothed.length + 1e-9);
                        assert!(
                            r.min_clearance >= clear.min(smoothed.min_clearance) - 1e-9,
                            "clearance {} < {}",
                            r.min_clearance,
                            clear.min(smoothed.min_clearance)
                        );
                        if let (Some(f), Some(l)) = (r.pieces.first(), r.pieces.last()) {
                            let (a, z) = (f.pose_at(0.0), l.pose_at(1.0));
                            let (p0, pn) = (smoothed.poses[0], *smoothed.poses.last().unwrap());
                            assert!((a.x - p0.x).hypot(a.y - p0.y) < 1e-9);
                            assert!((z.x - pn.x).hypot(z.y - pn.y) < 1e-9);
                        }
                        arcs += r.arcs;
                        in_place += r.turns_in_place;
                        shorter += usize::from(r.length < smoothed.length - 1e-9);
                    }
                }
            }
        }
    }
    eprintln!(
        "{rounded} rounded: {arcs} arcs, {in_place} turns in place left, {shorter} shorter \
         ({refused} smoothings refused)"
    );
    assert!(
        rounded >= 40 && arcs > 20 && shorter > 10,
        "{rounded} {arcs} {shorter}"
    );
}
