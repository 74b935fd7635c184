//! Every path `adfa plan --footprint` prints is collision-free along its whole motion, by the
//! independent polygon oracle of the footprint tests (Sutherland–Hodgman clipping of the body
//! against each obstacle square, sharing no code with the planner):
//!
//! - `--body exact` (the default) and `--lattice`: the printed poses (`path` with `headings`)
//!   are replayed move by move: a forward move along its heading's primitive with the body
//!   sampled every 1/50 cell, a turn in place sampled every 1/200 of its angle;
//! - `--body dilated` (a point on the dilated map): when the report says `collision_free`,
//!   the oracle agrees on the motion (straight runs with the body along them, turns in place
//!   at direction changes); when it says not, the oracle finds the collision.
//!
//! And a model that finds no path says so, naming itself and the other models.

mod common;
#[path = "../../footprint/tests/common/mod.rs"]
mod oracle;

use adfa_footprint::{PRIMITIVES, heading_angle};
use adfa_grid_maps::GridMap;
use oracle::{Body, Rng, TOL, collides};
use std::path::{Path, PathBuf};
use std::process::Command;

fn adfa(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(args)
        .output()
        .unwrap()
}

/// `adfa plan ... --json`: `Some(report)` on success, `None` when the command refused the
/// query (a start or goal where the body does not fit).
fn plan_json(args: &[&str]) -> Option<serde_json::Value> {
    let mut all = vec!["plan", "--json"];
    all.extend_from_slice(args);
    let out = adfa(&all);
    if !out.status.success() {
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("collision")
                || err.contains("collides")
                || err.contains("inscribed radius"),
            "{all:?}: {err}"
        );
        return None;
    }
    Some(serde_json::from_slice(&out.stdout).unwrap())
}

fn write_map(dir: &Path, name: &str, grid: &GridMap) -> PathBuf {
    let mut text = format!(
        "type octile\nheight {}\nwidth {}\nmap\n",
        grid.height(),
        grid.width()
    );
    for y in 0..grid.height() {
        for x in 0..grid.width() {
            text.push(if grid.is_free_xy(x, y) { '.' } else { '@' });
        }
        text.push('\n');
    }
    let file = dir.join(name);
    std::fs::write(&file, text).unwrap();
    file
}

/// A random free cell of `grid`, as the CLI's `X,Y`.
fn pick_free(rng: &mut Rng, grid: &GridMap) -> String {
    loop {
        let (x, y) = (
            rng.below(u64::from(grid.width())),
            rng.below(u64::from(grid.height())),
        );
        if grid.is_free_xy(x as u32, y as u32) {
            return format!("{x},{y}");
        }
    }
}

/// Random single cells and a few rectangles, so that paths turn near obstacles.
fn random_map(rng: &mut Rng, w: u32, h: u32) -> GridMap {
    let mut g = oracle::random_grid(rng, w, h, 1);
    for _ in 0..6 {
        let (x0, y0) = (
            rng.below(u64::from(w)) as u32,
            rng.below(u64::from(h)) as u32,
        );
        let (rw, rh) = (1 + rng.below(6) as u32, 1 + rng.below(6) as u32);
        for y in y0..(y0 + rh).min(h) {
            for x in x0..(x0 + rw).min(w) {
                g.set_free(x, y, false).unwrap();
            }
        }
    }
    g
}

fn cells_of(v: &serde_json::Value) -> Vec<(i64, i64)> {
    v["path"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c[0].as_i64().unwrap(), c[1].as_i64().unwrap()))
        .collect()
}

fn body(l: f64, w: f64, res: f64) -> Body {
    Body {
        hl: l / 2.0 / res,
        hw: w / 2.0 / res,
        ox: 0.0,
        oy: 0.0,
    }
}

fn free(grid: &GridMap, b: &Body, x: f64, y: f64, th: f64) -> bool {
    !collides(grid, b, x, y, th, 2.0 * TOL)
}

/// Replays the printed poses of an exact model: consecutive poses are a forward move (same
/// heading, the cell advances by the heading's primitive) or a turn in place of `step`
/// headings; the oracle checks every sampled body. Returns the number of turns.
fn assert_poses_free(grid: &GridMap, b: &Body, v: &serde_json::Value, step: i64) -> usize {
    let cells = cells_of(v);
    let headings: Vec<i64> = v["headings"]
        .as_array()
        .expect("headings")
        .iter()
        .map(|h| h.as_i64().unwrap())
        .collect();
    assert_eq!(
        headings.len(),
        v["steps"].as_u64().unwrap() as usize + 1,
        "{v}"
    );
    let mut k = 0; // index into the (deduplicated) cells
    let mut turns = 0;
    let (x0, y0) = cells[0];
    assert!(
        free(
            grid,
            b,
            x0 as f64,
            y0 as f64,
            heading_angle(headings[0] as usize)
        ),
        "start pose collides: {v}"
    );
    for w in headings.windows(2) {
        let (h0, h1) = (w[0], w[1]);
        assert_eq!(h0 % step, 0, "{v}");
        let (x, y) = cells[k];
        if h0 == h1 {
            let (dx, dy) = PRIMITIVES[h0 as usize];
            let next = cells[k + 1];
            assert_eq!(
                next,
                (x + i64::from(dx), y + i64::from(dy)),
                "not the move of heading {h0}: {v}"
            );
            let th = heading_angle(h0 as usize);
            let n = (50.0 * f64::from(dx).hypot(f64::from(dy))).ceil() as i32;
            for j in 0..=n {
                let t = f64::from(j) / f64::from(n);
                let (px, py) = (x as f64 + t * f64::from(dx), y as f64 + t * f64::from(dy));
                assert!(
                    free(grid, b, px, py, th),
                    "move collides at ({px}, {py}, {th}): {v}"
                );
            }
            k += 1;
        } else {
            let d = (h1 - h0).rem_euclid(16);
            assert!(d == step || d == 16 - step, "turn of {d} headings: {v}");
            turns += 1;
            let a = heading_angle(h0 as usize);
            let mut span = heading_angle(h1 as usize) - a;
            while span > std::f64::consts::PI {
                span -= std::f64::consts::TAU;
            }
            while span < -std::f64::consts::PI {
                span += std::f64::consts::TAU;
            }
            for j in 0..=200 {
                let th = a + span * f64::from(j) / 200.0;
                assert!(
                    free(grid, b, x as f64, y as f64, th),
                    "turn collides at ({x}, {y}, {th}): {v}"
                );
            }
        }
    }
    assert_eq!(k + 1, cells.len(), "poses and cells disagree: {v}");
    turns
}

/// The oracle on a polyline's motion: every segment driven with the body along it, every
/// direction change turned the shorter way, with the body shrunk by `shrink` cells (grown
/// when negative). Cells of a point path are its vertices (a straight run turns by zero).
fn motion_free(grid: &GridMap, b: &Body, verts: &[(f64, f64)], shrink: f64) -> bool {
    let dir = |p: (f64, f64), q: (f64, f64)| (q.1 - p.1).atan2(q.0 - p.0);
    for (i, w) in verts.windows(2).enumerate() {
        let (p, q) = (w[0], w[1]);
        let th = dir(p, q);
        let len = (q.0 - p.0).hypot(q.1 - p.1);
        let n = (len * 50.0).ceil().max(1.0) as usize;
        for j in 0..=n {
            let t = j as f64 / n as f64;
            let (x, y) = (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1));
            if collides(grid, b, x, y, th, shrink) {
                return false;
            }
        }
        if i > 0 {
            let a = dir(verts[i - 1], p);
            let mut d = (th - a).rem_euclid(std::f64::consts::TAU);
            if d > std::f64::consts::PI {
                d -= std::f64::consts::TAU;
            }
            for j in 0..=200 {
                let t = a + d * f64::from(j) / 200.0;
                if collides(grid, b, p.0, p.1, t, shrink) {
                    return false;
                }
            }
        }
    }
    true
}

fn polyline_free(grid: &GridMap, b: &Body, cells: &[(i64, i64)], shrink: f64) -> bool {
    let verts: Vec<(f64, f64)> = cells.iter().map(|&(x, y)| (x as f64, y as f64)).collect();
    motion_free(grid, b, &verts, shrink)
}

#[test]
fn printed_footprint_paths_are_collision_free_along_their_whole_motion() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("footprint_motion");
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Rng(2027);
    let (mut exact, mut lattice, mut dilated, mut turned) = (0, 0, 0, 0);
    let (mut dilated_colliding, mut exact_dearer) = (0, 0);
    for (m, (l, w)) in [(0.5, 0.2), (0.6, 0.3), (0.7, 0.3)].into_iter().enumerate() {
        let grid = random_map(&mut rng, 48, 36);
        let file = write_map(&dir, &format!("random{m}.map"), &grid);
        let map = file.to_str().unwrap();
        let b = body(l, w, 0.1);
        let fp = format!("{l}x{w}");
        for _ in 0..10 {
            let (s, g) = (pick_free(&mut rng, &grid), pick_free(&mut rng, &grid));
            let base = [
                "--map",
                map,
                "--start",
                &s,
                "--goal",
                &g,
                "--footprint",
                &fp,
                "--resolution",
                "0.1",
            ];
            let with = |extra: &[&'static str]| {
                let mut a = base.to_vec();
                a.extend_from_slice(extra);
                plan_json(&a)
            };
            let e = with(&[]);
            let lat = with(&["--lattice"]);
            let dil = with(&["--body", "dilated"]);
            if let Some(v) = &e {
                assert_eq!(v["model"], "exact");
                if v["found"] == true {
                    assert_eq!(v["collision_free"], true);
                    turned += assert_poses_free(&grid, &b, v, 2);
                    exact += 1;
                } else {
                    assert!(v["hint"].as_str().unwrap().contains("--lattice"), "{v}");
                }
            }
            if let Some(v) = &lat {
                assert_eq!(v["model"], "lattice");
                if v["found"] == true {
                    assert_eq!(v["collision_free"], true);
                    turned += assert_poses_free(&grid, &b, v, 1);
                    lattice += 1;
                }
            }
            if let (Some(e), Some(lat)) = (&e, &lat) {
                if let (Some(ce), Some(cl)) = (e["cost"].as_f64(), lat["cost"].as_f64()) {
                    // 8 headings are a subset of the lattice's 16 but start at any heading.
                    exact_dearer += usize::from(ce > cl + 1e-9);
                }
            }
            if let Some(v) = &dil {
                assert_eq!(v["model"], "dilated");
                if v["found"] == true {
                    dilated += 1;
                    let cells = cells_of(v);
                    if v["collision_free"] == true {
                        assert!(polyline_free(&grid, &b, &cells, 2.0 * TOL), "{v}");
                    } else {
                        assert_eq!(v["collision_free"], false, "{v}");
                        dilated_colliding += 1;
                        // The planner's turn check is conservative by at most
                        // TURN_SAMPLE_GAP (0.05 cells): grown by that, the oracle collides.
                        assert!(!polyline_free(&grid, &b, &cells, -0.05), "{v}");
                        assert!(v["hint"].as_str().unwrap().contains("collides"), "{v}");
                    }
                }
            }
        }
    }
    eprintln!(
        "{exact} exact, {lattice} lattice, {dilated} dilated paths ({dilated_colliding} colliding), {turned} turns, exact dearer than lattice {exact_dearer} times"
    );
    assert!(exact >= 6 && lattice >= 6 && dilated >= 6 && turned > 10);
}

/// The 0.8 × 0.3 m body fits each arm of a cross of 5-cell corridors lengthwise and stands at
/// the crossing both ways, but cannot rotate there: the exact models find no path and say
/// which model found none and what else to try; the dilated model finds one and says it
/// collides.
fn cross_map(dir: &Path) -> PathBuf {
    let mut grid = GridMap::new(40, 40).unwrap();
    for y in 0..40 {
        for x in 0..40 {
            let across = (10..15).contains(&y) && (2..38).contains(&x);
            let down = (18..23).contains(&x) && (2..38).contains(&y);
            grid.set_free(x, y, across || down).unwrap();
        }
    }
    write_map(dir, "cross.map", &grid)
}

#[test]
fn a_model_without_a_path_names_itself_and_the_others() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("footprint_motion_cross");
    std::fs::create_dir_all(&dir).unwrap();
    let file = cross_map(&dir);
    let map = file.to_str().unwrap();
    let base = [
        "plan",
        "--map",
        map,
        "--start",
        "8,12",
        "--goal",
        "20,32",
        "--footprint",
        "0.8x0.3",
        "--resolution",
        "0.1",
    ];
    let run = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        let out = adfa(&a);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    };
    let text = run(&[]);
    assert!(text.starts_with("no path:"), "{text}");
    assert!(
        text.contains("exact body on the 8-connected grid"),
        "{text}"
    );
    assert!(
        text.contains("--lattice") && text.contains("--body dilated"),
        "{text}"
    );
    let text = run(&["--lattice"]);
    assert!(text.contains("no path on the (x, y, θ) lattice"), "{text}");
    assert!(text.contains("--body dilated"), "{text}");
    let v: serde_json::Value = serde_json::from_str(&run(&["--json"])).unwrap();
    assert_eq!(v["found"], false);
    assert_eq!(v["model"], "exact");
    assert!(v["hint"].as_str().unwrap().contains("--lattice"), "{v}");
    // The point on the dilated map turns at the crossing, where the body cannot.
    let text = run(&["--body", "dilated"]);
    assert!(text.starts_with("found: cost"), "{text}");
    assert!(
        text.contains("warning: the dilated model's path is not collision-free"),
        "{text}"
    );
    let v: serde_json::Value =
        serde_json::from_str(&run(&["--body", "dilated", "--json"])).unwrap();
    assert_eq!(v["collision_free"], false, "{v}");
}

#[test]
fn arena2_exact_finds_none_where_dilated_and_lattice_do() {
    // The query: (259,43) -> (268,198), 0.7 x 0.3 m at 0.05 m.
    let Some(data) = common::bench_data() else {
        return;
    };
    let map = data.join("arena2.map");
    let map = map.to_str().unwrap();
    let grid = adfa_grid_maps::movingai::read_map(Path::new(map)).unwrap();
    let b = body(0.7, 0.3, 0.05);
    let base = [
        "--map",
        map,
        "--start",
        "259,43",
        "--goal",
        "268,198",
        "--footprint",
        "0.7x0.3",
        "--resolution",
        "0.05",
    ];
    let with = |extra: &[&str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        plan_json(&a).unwrap()
    };
    let e = with(&[]);
    assert_eq!(e["found"], false, "{e}");
    assert!(e["hint"].as_str().unwrap().contains("--lattice"), "{e}");
    let l = with(&["--lattice"]);
    assert_eq!(l["found"], true, "{l}");
    assert_poses_free(&grid, &b, &l, 1);
    let d = with(&["--body", "dilated"]);
    assert_eq!(d["found"], true, "{d}");
    // The "dilated finds one" path: the body collides on it (the oracle agrees).
    assert_eq!(d["collision_free"], false, "{d}");
    assert!(!polyline_free(&grid, &b, &cells_of(&d), 0.5 * TOL), "{d}");
}

/// Checks a `--smooth` report: the smoothed motion is free by the oracle, never longer than
/// the raw path, keeps the body's inscribed radius (`r_m`, metres), starts and ends where the
/// raw path does. Returns (length_m, turns, min_clearance) raw and smoothed.
fn assert_smoothed(grid: &GridMap, b: &Body, v: &serde_json::Value, r_m: f64) -> [f64; 6] {
    let s = &v["smoothed"];
    assert!(s.is_object(), "{v}");
    let verts: Vec<(f64, f64)> = s["path"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap()))
        .collect();
    let with_theta = v["model"] != "dilated";
    for p in s["path"].as_array().unwrap() {
        assert_eq!(p.as_array().unwrap().len(), if with_theta { 3 } else { 2 });
    }
    assert!(motion_free(grid, b, &verts, 2.0 * TOL), "{v}");
    let cells = cells_of(v);
    let (first, last) = (cells[0], *cells.last().unwrap());
    assert_eq!(verts[0], (first.0 as f64, first.1 as f64));
    assert_eq!(*verts.last().unwrap(), (last.0 as f64, last.1 as f64));
    let len: f64 = verts
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).hypot(w[1].1 - w[0].1))
        .sum();
    let res = v["length_m"].as_f64().unwrap() / {
        // The raw length in cells, from the printed path.
        let raw: f64 = cells
            .windows(2)
            .map(|w| ((w[1].0 - w[0].0) as f64).hypot((w[1].1 - w[0].1) as f64))
            .sum();
        raw.max(1e-12)
    };
    let sm = s["length_m"].as_f64().unwrap();
    assert!((sm - len * res).abs() < 1e-6, "{sm} vs {}", len * res);
    let raw = v["length_m"].as_f64().unwrap();
    assert!(sm <= raw + 1e-9, "{sm} > {raw}");
    let clear = s["min_clearance"].as_f64().unwrap();
    assert!(clear >= r_m - 1e-9, "{clear} < {r_m}");
    [
        raw,
        v["turns"].as_f64().unwrap(),
        v["min_clearance"].as_f64().unwrap(),
        sm,
        s["turns"].as_f64().unwrap(),
        clear,
    ]
}

#[test]
fn smoothed_paths_never_collide_are_never_longer_and_keep_the_inscribed_radius() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("footprint_motion_smooth");
    std::fs::create_dir_all(&dir).unwrap();
    let mut rng = Rng(4049);
    let (mut smoothed, mut shorter, mut fewer, mut refused) = (0, 0, 0, 0);
    for (m, (l, w)) in [(0.5, 0.2), (0.6, 0.3)].into_iter().enumerate() {
        let grid = random_map(&mut rng, 48, 36);
        let file = write_map(&dir, &format!("random{m}.map"), &grid);
        let map = file.to_str().unwrap();
        let b = body(l, w, 0.1);
        let fp = format!("{l}x{w}");
        for _ in 0..8 {
            let (s, g) = (pick_free(&mut rng, &grid), pick_free(&mut rng, &grid));
            for extra in [&[][..], &["--lattice"], &["--body", "dilated"]] {
                let mut a = vec![
                    "--map",
                    map,
                    "--start",
                    &s,
                    "--goal",
                    &g,
                    "--footprint",
                    &fp,
                    "--resolution",
                    "0.1",
                    "--smooth",
                ];
                a.extend_from_slice(extra);
                let Some(v) = plan_json(&a) else { continue };
                if v["found"] != true {
                    continue;
                }
                if v["smoothed"].is_null() {
                    // Only a path whose raw motion the smoother cannot drive: a dilated path
                    // that collides, or a lattice path turning the long way round.
                    assert!(v["hint"].as_str().unwrap().contains("not smoothed"), "{v}");
                    assert_ne!(v["model"], "exact", "{v}");
                    refused += 1;
                    continue;
                }
                let [raw, raw_turns, _, sm, turns, _] = assert_smoothed(&grid, &b, &v, w / 2.0);
                smoothed += 1;
                shorter += usize::from(sm < raw - 1e-9);
                fewer += usize::from(turns < raw_turns);
            }
        }
    }
    eprintln!("{smoothed} smoothed ({shorter} shorter, {fewer} fewer turns), {refused} refused");
    assert!(smoothed >= 12 && shorter > 0 && fewer > 0, "{smoothed}");
}

#[test]
fn smoothing_shortens_and_straightens_the_demo_and_arena2_paths() {
    // The embedded demo map (0.7 x 0.3 m body at 0.05 m): shorter and fewer turns for both
    // exact models. Arena2: the query (0.7 x 0.3 m, lattice only: the exact grid finds
    // none) and long queries with a 0.4 x 0.2 m body (0.7 x 0.3 m fits few of its corridors):
    // never longer, fewer turns in all. Clearance at least the inscribed radius throughout.
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("footprint_motion_demo");
    std::fs::create_dir_all(&dir).unwrap();
    let demo = write_map(&dir, "demo.map", &adfa_cli::demo_map::grid());
    let mut cases = vec![(
        demo,
        adfa_cli::demo_map::START,
        adfa_cli::demo_map::GOAL,
        (0.7, 0.3),
    )];
    if let Some(data) = common::bench_data() {
        let arena2 = data.join("arena2.map");
        cases.push((arena2.clone(), (259, 43), (268, 198), (0.7, 0.3)));
        for (s, g) in [
            ((266, 69), (121, 105)),
            ((255, 53), (120, 71)),
            ((240, 191), (138, 102)),
        ] {
            cases.push((arena2.clone(), s, g, (0.4, 0.2)));
        }
    }
    let mut checked = 0;
    let (mut raw_turns_all, mut turns_all) = (0.0, 0.0);
    for (k, (file, s, g, (l, w))) in cases.iter().enumerate() {
        let grid = adfa_grid_maps::movingai::read_map(file).unwrap();
        let b = body(*l, *w, 0.05);
        let (s, g) = (format!("{},{}", s.0, s.1), format!("{},{}", g.0, g.1));
        let fp = format!("{l}x{w}");
        for extra in [&[][..], &["--lattice"]] {
            let mut a = vec![
                "--map",
                file.to_str().unwrap(),
                "--start",
                &s,
                "--goal",
                &g,
                "--footprint",
                &fp,
                "--resolution",
                "0.05",
                "--smooth",
            ];
            a.extend_from_slice(extra);
            let v = plan_json(&a).expect("a valid query");
            if v["found"] != true {
                continue; // the exact grid finds none on the arena2 query
            }
            let [raw, raw_turns, raw_clear, sm, turns, clear] =
                assert_smoothed(&grid, &b, &v, w / 2.0);
            eprintln!(
                "{} {s} -> {g} {fp} {}: length {raw:.3} -> {sm:.3} m, turns {raw_turns} -> {turns}, clearance {raw_clear:.3} -> {clear:.3} m",
                file.file_name().unwrap().to_string_lossy(),
                v["model"]
            );
            if k == 0 {
                assert!(sm < raw && turns < raw_turns, "{v}");
            }
            raw_turns_all += raw_turns;
            turns_all += turns;
            checked += 1;
        }
    }
    assert!(checked >= 2 && turns_all < raw_turns_all, "{checked}");
}
