//! The exact test against an independent oracle (polygon clipping), the distance pre-check,
//! both exact-test modes, cached turns, and local invalidation.

mod common;

use adfa_footprint::{
    CollisionChecker, ExactTest, Footprint, FootprintError, HEADINGS, PoseChecker, TURN_SAMPLE_GAP,
    heading_angle, turn_span,
};
use adfa_grid_maps::{ChangeSet, GridMap};
use common::{Body, Rng, TOL, collides, near_contact, random_grid, verdict};

fn body_of(f: &Footprint) -> Body {
    let (hl, hw) = f.half_extents_cells();
    let (ox, oy) = f.offset_cells();
    Body { hl, hw, ox, oy }
}

fn footprints() -> Vec<Footprint> {
    vec![
        Footprint::new(0.6, 0.3, 0.1).unwrap(),  // 6 × 3 cells
        Footprint::new(0.5, 0.25, 0.1).unwrap(), // 5 × 2.5: flush edges
        Footprint::new(0.8, 0.4, 0.1)
            .unwrap()
            .with_offset(0.15, -0.05)
            .unwrap(), // offset
        Footprint::new(0.12, 0.1, 0.1).unwrap(), // shorter than a move
        Footprint::new(1.0, 1.0, 0.25).unwrap(), // square 4 × 4
    ]
}

#[test]
fn exact_test_agrees_with_clipping_oracle_on_random_poses() {
    let mut rng = Rng(7);
    let (mut total, mut ambiguous, mut near, mut hits) = (0, 0, 0, 0);
    for (k, fp) in footprints().iter().enumerate() {
        for m in 0..3 {
            let grid = random_grid(&mut rng, 28 + m * 3, 22, 2 + 2 * m as u64);
            let checker = CollisionChecker::new(&grid, fp).unwrap();
            let b = body_of(fp);
            let (w, h) = (f64::from(grid.width()), f64::from(grid.height()));
            for i in 0..300 {
                let (mut x, mut y, th);
                match i % 4 {
                    0 => {
                        x = rng.unit() * w - 0.5;
                        y = rng.unit() * h - 0.5;
                        th = rng.unit() * std::f64::consts::TAU;
                    }
                    1 => {
                        // Cell centres at lattice headings: flush contacts are common here.
                        x = rng.below(grid.width().into()) as f64;
                        y = rng.below(grid.height().into()) as f64;
                        th = heading_angle(rng.below(16) as usize);
                    }
                    _ => {
                        // Near an edge: bisect to the contact boundary along x, then nudge.
                        x = rng.unit() * w - 0.5;
                        y = rng.unit() * h - 0.5;
                        th = if i % 4 == 2 {
                            rng.unit() * std::f64::consts::TAU
                        } else {
                            heading_angle(rng.below(16) as usize)
                        };
                        let c0 = collides(&grid, &b, x, y, th, TOL);
                        for _ in 0..24 {
                            let a = rng.unit() * std::f64::consts::TAU;
                            let r = 6.0 * rng.unit();
                            let (sx, sy) = (r * a.cos(), r * a.sin());
                            if collides(&grid, &b, x + sx, y + sy, th, TOL) == c0 {
                                continue;
                            }
                            let (mut lo, mut hi) = (0.0, 1.0);
                            for _ in 0..40 {
                                let mid = (lo + hi) / 2.0;
                                if collides(&grid, &b, x + mid * sx, y + mid * sy, th, TOL) == c0 {
                                    lo = mid;
                                } else {
                                    hi = mid;
                                }
                            }
                            let nudge = 10f64.powf(-3.0 + 2.0 * rng.unit()) / r;
                            let t = lo + if rng.below(2) == 0 { nudge } else { -nudge };
                            x += t * sx;
                            y += t * sy;
                            break;
                        }
                    }
                }
                total += 1;
                let got = checker.collides(x, y, th);
                hits += usize::from(got);
                near += usize::from(near_contact(&grid, &b, x, y, th, 0.05));
                match verdict(&grid, &b, x, y, th) {
                    Some(want) => assert_eq!(
                        got, want,
                        "footprint {k}, map {m}: pose ({x}, {y}, {th}) exact {got}, oracle {want}"
                    ),
                    None => ambiguous += 1,
                }
            }
        }
    }
    assert_eq!(total, 4500);
    assert!(
        ambiguous * 100 <= total,
        "{ambiguous} poses within the tolerance band"
    );
    eprintln!(
        "{total} poses: {hits} collide, {near} within 0.05 cell of contact, {ambiguous} within the tolerance band"
    );
    assert!(
        near * 5 >= total,
        "only {near} of {total} poses near an edge"
    );
    assert!(
        hits * 10 >= total && hits * 10 <= total * 9,
        "{hits} collisions of {total}"
    );
}

fn check_pose_checker_against_oracle(
    grid: &GridMap,
    fp: &Footprint,
    mode: ExactTest,
    turns: bool,
) -> (usize, usize) {
    let pc = PoseChecker::new(grid, fp).unwrap().with_exact_test(mode);
    let b = body_of(fp);
    let (mut decided_by_distance, mut exact_cells) = (0, 0);
    for c in grid.cells() {
        let (x, y) = grid.xy(c);
        let (x, y) = (f64::from(x), f64::from(y));
        let before = pc.exact_tests();
        for h in 0..HEADINGS {
            let free = pc.pose_free(c, h);
            if let Some(want) = verdict(grid, &b, x, y, heading_angle(h)) {
                assert_eq!(!free, want, "{mode:?} cell ({x}, {y}) heading {h}");
            }
        }
        if pc.exact_tests() == before {
            decided_by_distance += 1;
            assert!(!pc.in_band(c));
        } else {
            exact_cells += 1;
        }
        // Turns: free ⇒ every densely sampled pose of the rotation is free; blocked ⇒ some
        // sampled pose collides once grown by the sampling margin.
        for t in (0..HEADINGS).filter(|_| turns) {
            let a0 = heading_angle(t);
            let span = turn_span(t);
            let samples = (0..=48).map(|j| a0 + span * f64::from(j) / 48.0);
            if pc.turn_free(c, t) {
                for a in samples {
                    assert!(
                        !collides(grid, &b, x, y, a, 2.0 * TOL),
                        "turn {t} at ({x}, {y}) collides at {a}"
                    );
                }
            } else {
                let grown = -(TURN_SAMPLE_GAP + 2.0 * TOL);
                assert!(
                    samples.clone().any(|a| collides(grid, &b, x, y, a, grown)),
                    "turn {t} at ({x}, {y}) refused although far from obstacles"
                );
            }
        }
    }
    (decided_by_distance, exact_cells)
}

#[test]
fn pose_checker_agrees_with_oracle_in_both_modes() {
    let mut rng = Rng(11);
    for fp in footprints() {
        let grid = random_grid(&mut rng, 22, 18, 5);
        let (by_distance, exact) =
            check_pose_checker_against_oracle(&grid, &fp, ExactTest::Stencil, true);
        assert!(by_distance > 0 && exact > 0, "{by_distance} / {exact}");
        check_pose_checker_against_oracle(&grid, &fp, ExactTest::Geometric, false);
    }
}

#[test]
fn distance_precheck_is_sound() {
    let mut rng = Rng(3);
    let fp = Footprint::new(0.6, 0.3, 0.1).unwrap();
    let b = body_of(&fp);
    let grid = random_grid(&mut rng, 40, 30, 3);
    let pc = PoseChecker::new(&grid, &fp).unwrap();
    let (mut inner, mut outer) = (0, 0);
    for c in grid.cells() {
        let d = f64::from(pc.field().distance(c));
        let (x, y) = grid.xy(c);
        let (x, y) = (f64::from(x), f64::from(y));
        let all = |want: bool| {
            (0..64).all(|k| {
                let th = std::f64::consts::TAU * f64::from(k) / 64.0;
                collides(&grid, &b, x, y, th, 2.0 * TOL) == want
                    || (!want && !collides(&grid, &b, x, y, th, 0.5 * TOL))
            })
        };
        if d < fp.inscribed_cells() - 2.0 * TOL {
            inner += 1;
            assert!(
                all(true),
                "inside the inscribed radius at ({x}, {y}) but free somewhere"
            );
        } else if d > fp.circumscribed_cells() {
            outer += 1;
            assert!(
                all(false),
                "beyond the circumscribed radius at ({x}, {y}) but colliding"
            );
        }
    }
    assert!(inner > 50 && outer > 50, "{inner} {outer}");
}

#[test]
fn local_invalidation_matches_a_fresh_checker() {
    let mut rng = Rng(21);
    for fp in footprints() {
        let mut grid = random_grid(&mut rng, 30, 24, 6);
        let mut pc = PoseChecker::new(&grid, &fp).unwrap();
        // Warm the cache everywhere.
        for c in grid.cells() {
            for h in 0..HEADINGS {
                pc.pose_free(c, h);
                pc.turn_free(c, h);
            }
        }
        for _ in 0..3 {
            let mut cs = ChangeSet::default();
            for _ in 0..3 {
                let (x, y) = (rng.below(30) as u32, rng.below(24) as u32);
                if rng.below(2) == 0 {
                    cs.block(x, y)
                } else {
                    cs.free(x, y)
                }
            }
            let applied = cs.apply(&mut grid).unwrap();
            let rects = pc.update(&grid, &applied).unwrap();
            let area: u64 = rects.iter().map(|r| r.area()).sum();
            assert!(applied.is_empty() || area < 30 * 24 || fp.circumscribed_cells() > 4.0);
            let fresh = PoseChecker::new(&grid, &fp).unwrap();
            for c in grid.cells() {
                for h in 0..HEADINGS {
                    assert_eq!(pc.pose_free(c, h), fresh.pose_free(c, h));
                    assert_eq!(pc.turn_free(c, h), fresh.turn_free(c, h));
                    assert_eq!(pc.sweep_free(c, h), fresh.sweep_free(c, h));
                }
            }
        }
    }
}

/// The R-tree behind `geometric()` is built on first use: whether it was built before the
/// changes (then updated) or after them (from the checker's updated copy of the obstacles),
/// it and the geometric-mode states equal a fresh checker's after random changes.
#[test]
fn lazy_index_and_cache_after_changes_match_a_fresh_checker() {
    let mut rng = Rng(33);
    for fp in footprints() {
        let mut grid = random_grid(&mut rng, 30, 24, 6);
        let mut early = PoseChecker::new(&grid, &fp)
            .unwrap()
            .with_exact_test(ExactTest::Geometric);
        let mut late = PoseChecker::new(&grid, &fp)
            .unwrap()
            .with_exact_test(ExactTest::Geometric);
        // `early` builds its index and warms half of its cache now; `late` builds nothing.
        assert_eq!(early.geometric().index().len(), late_count(&grid));
        for c in grid.cells().step_by(2) {
            for h in 0..HEADINGS {
                early.pose_free(c, h);
                early.turn_free(c, h);
            }
        }
        for round in 0..3 {
            let mut cs = ChangeSet::default();
            for _ in 0..6 {
                let (x, y) = (rng.below(30) as u32, rng.below(24) as u32);
                if rng.below(2) == 0 {
                    cs.block(x, y)
                } else {
                    cs.free(x, y)
                }
            }
            let applied = cs.apply(&mut grid).unwrap();
            early.update(&grid, &applied).unwrap();
            late.update(&grid, &applied).unwrap();
            let fresh = PoseChecker::new(&grid, &fp).unwrap();
            let oracle = CollisionChecker::new(&grid, &fp).unwrap();
            assert_eq!(early.geometric().index().len(), oracle.index().len());
            if round == 2 {
                assert_eq!(late.geometric().index().len(), oracle.index().len());
            }
            for c in grid.cells() {
                let (x, y) = grid.xy(c);
                let (x, y) = (f64::from(x), f64::from(y));
                for h in 0..HEADINGS {
                    assert_eq!(early.pose_free(c, h), fresh.pose_free(c, h));
                    assert_eq!(late.pose_free(c, h), fresh.pose_free(c, h));
                    assert_eq!(early.turn_free(c, h), fresh.turn_free(c, h));
                    assert_eq!(late.turn_free(c, h), fresh.turn_free(c, h));
                    assert_eq!(late.sweep_free(c, h), fresh.sweep_free(c, h));
                    let th = heading_angle(h) + 0.3;
                    assert_eq!(
                        early.geometric().collides(x + 0.25, y - 0.4, th),
                        oracle.collides(x + 0.25, y - 0.4, th)
                    );
                }
            }
        }
    }
}

fn late_count(grid: &GridMap) -> usize {
    grid.cells().filter(|&c| !grid.is_free(c)).count()
}

#[test]
fn impossible_requests_are_typed_errors() {
    assert!(matches!(
        Footprint::new(0.0, 0.3, 0.05),
        Err(FootprintError::InvalidSize { name: "length", .. })
    ));
    assert!(matches!(
        Footprint::new(0.6, -0.3, 0.05),
        Err(FootprintError::InvalidSize { name: "width", .. })
    ));
    assert!(matches!(
        Footprint::new(f64::NAN, 0.3, 0.05),
        Err(FootprintError::InvalidSize { .. })
    ));
    assert!(matches!(
        Footprint::new(0.6, f64::INFINITY, 0.05),
        Err(FootprintError::InvalidSize { .. })
    ));
    assert!(matches!(
        Footprint::new(0.6, 0.3, 0.0),
        Err(FootprintError::InvalidResolution(_))
    ));
    assert!(matches!(
        Footprint::new(0.6, 0.3, -1.0),
        Err(FootprintError::InvalidResolution(_))
    ));
    assert!(matches!(
        Footprint::new(1e6, 0.3, 0.05),
        Err(FootprintError::TooManyCells { .. })
    ));
    assert!(matches!(
        Footprint::parse("0.6by0.3", 0.05),
        Err(FootprintError::Parse(_))
    ));
    assert!(matches!(
        Footprint::parse("0x0.3", 0.05),
        Err(FootprintError::InvalidSize { .. })
    ));
    let fp = Footprint::new(0.6, 0.3, 0.05).unwrap();
    assert!(matches!(
        fp.with_offset(0.3, 0.0),
        Err(FootprintError::InvalidOffset { .. })
    ));
    assert!(matches!(
        fp.with_offset(f64::NAN, 0.0),
        Err(FootprintError::InvalidOffset { .. })
    ));
    let small = GridMap::new(10, 5).unwrap(); // 0.5 × 0.25 m
    assert!(matches!(
        PoseChecker::new(&small, &fp),
        Err(FootprintError::LargerThanMap { .. })
    ));
    assert!(PoseChecker::new(&GridMap::new(7, 12).unwrap(), &fp).is_ok()); // fits standing up
    let e = PoseChecker::new(&small, &fp).unwrap_err().to_string();
    assert!(e.contains("does not fit"), "{e}");
    let pc = PoseChecker::new(&GridMap::new(20, 20).unwrap(), &fp).unwrap();
    let mut other = GridMap::new(21, 20).unwrap();
    let mut pc = pc;
    assert!(matches!(
        pc.update(&other, &[]),
        Err(FootprintError::SizeMismatch { .. })
    ));
    other.set_free(0, 0, false).unwrap();
}

#[test]
fn free_headings_without_a_checker_agree_with_pose_free() {
    let mut rng = common::Rng(71);
    for fp in [
        adfa_footprint::Footprint::new(0.6, 0.3, 0.1).unwrap(),
        adfa_footprint::Footprint::new(0.5, 0.2, 0.1)
            .unwrap()
            .with_offset(0.1, 0.05)
            .unwrap(),
    ] {
        let grid = common::random_grid(&mut rng, 30, 24, 6);
        let pc = adfa_footprint::PoseChecker::new(&grid, &fp).unwrap();
        let mut some = 0;
        for c in grid.cells() {
            let want: Vec<usize> = (0..16).filter(|&h| pc.pose_free(c, h)).collect();
            let got = adfa_footprint::PoseChecker::free_headings(&grid, &fp, c);
            assert_eq!(got, want, "cell {:?}", grid.xy(c));
            some += usize::from(!got.is_empty() && got.len() < 16);
        }
        assert!(some > 10, "{some}");
    }
}
