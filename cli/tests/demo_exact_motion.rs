//! The demo's exact-footprint plan is executable: its lattice poses, replayed move by move
//! (a forward move along its heading's primitive with the body sampled every 1/50 cell, a
//! turn in place of 45° sampled every 1/200 of its angle), never collide by the independent
//! polygon oracle of the footprint tests (Sutherland–Hodgman clipping, no code shared with
//! the planner). Before, the demo planned on the unchecked 8-connected footprint grid, whose
//! heading changes were never tested.

#[path = "../../footprint/tests/common/mod.rs"]
mod oracle;

use adfa_cli::demo::{self, DemoConfig, DemoScene};
use adfa_footprint::{PRIMITIVES, heading_angle};
use oracle::{Body, TOL, collides};

#[test]
fn the_demo_exact_footprint_path_is_collision_free_along_its_whole_motion() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("demo_exact_motion");
    std::fs::create_dir_all(&dir).unwrap();
    let config = DemoConfig {
        runs: 1,
        step: 4,
        ..DemoConfig::default()
    };
    let report = demo::run(&config, &dir).expect("demo runs");
    let scene = DemoScene::embedded();
    let grid = &scene.grid;
    let (l, w) = scene.body;
    let b = Body {
        hl: l / 2.0 / scene.resolution,
        hw: w / 2.0 / scene.resolution,
        ox: 0.0,
        oy: 0.0,
    };
    let free = |x: f64, y: f64, th: f64| !collides(grid, &b, x, y, th, 2.0 * TOL);
    let row = report
        .static_plans
        .iter()
        .find(|r| r.algo == "A* (exact footprint)")
        .expect("exact footprint row");
    let poses = &row.poses;
    assert!(poses.len() > 100, "{} poses", poses.len());
    assert_eq!(
        (i64::from(poses[0].0), i64::from(poses[0].1)),
        scene.start,
        "starts at the start"
    );
    let last = poses.last().unwrap();
    assert_eq!((i64::from(last.0), i64::from(last.1)), scene.goal);
    let (x0, y0, h0) = poses[0];
    assert!(free(
        f64::from(x0),
        f64::from(y0),
        heading_angle(usize::from(h0))
    ));
    let (mut moves, mut turns) = (0, 0);
    for p in poses.windows(2) {
        let ((x, y, h), (nx, ny, nh)) = (p[0], p[1]);
        assert_eq!(h % 2, 0, "the 8-heading model: {p:?}");
        let (x, y) = (f64::from(x), f64::from(y));
        if h == nh {
            let (dx, dy) = PRIMITIVES[usize::from(h)];
            assert_eq!(
                (f64::from(nx), f64::from(ny)),
                (x + f64::from(dx), y + f64::from(dy)),
                "not the move of heading {h}"
            );
            let th = heading_angle(usize::from(h));
            let n = (50.0 * f64::from(dx).hypot(f64::from(dy))).ceil() as i32;
            for j in 0..=n {
                let t = f64::from(j) / f64::from(n);
                let (px, py) = (x + t * f64::from(dx), y + t * f64::from(dy));
                assert!(free(px, py, th), "move collides at ({px}, {py}, {th})");
            }
            moves += 1;
        } else {
            assert_eq!((nx, ny), (p[0].0, p[0].1), "a turn stays on its cell");
            let d = (i32::from(nh) - i32::from(h)).rem_euclid(16);
            assert!(d == 2 || d == 14, "a turn of {d} sixteenths");
            let a = heading_angle(usize::from(h));
            let span = if d == 2 {
                std::f64::consts::FRAC_PI_4
            } else {
                -std::f64::consts::FRAC_PI_4
            };
            for j in 0..=200 {
                let th = a + span * f64::from(j) / 200.0;
                assert!(free(x, y, th), "turn collides at ({x}, {y}, {th})");
            }
            turns += 1;
        }
    }
    assert_eq!(moves, row.steps, "moves and the row's steps agree");
    assert!(turns > 0, "the demo path turns");
    let _ = std::fs::remove_dir_all(&dir);
}
