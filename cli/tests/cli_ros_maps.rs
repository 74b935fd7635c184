//! `adfa` on ROS map_server maps: `map info`, `map convert`, `plan --map M.yaml` with
//! `--start-m/--goal-m` and `path_m`, and bad input (one line on stderr, exit 2).
//!
//! Synthetic maps are written to a temporary folder; the public maps come from
//! `ADFA_ROS_MAPS` (see `common::ros_maps`).

mod common;

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn adfa(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(args)
        .output()
        .expect("run adfa")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = adfa(args);
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).expect("JSON on stdout")
}

/// Asserts exit 2, one `adfa: …` line on stderr containing `expect`, nothing on stdout.
fn bad(args: &[&str], expect: &str) {
    let out = adfa(args);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
    assert!(out.stdout.is_empty(), "{args:?}: stdout not empty");
    assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
    assert!(err.starts_with("adfa: "), "{args:?}: {err}");
    assert!(err.contains(expect), "{args:?}: '{err}' lacks '{expect}'");
    assert!(!err.contains("panicked"), "{args:?}: {err}");
}

/// A 12 × 8 map at 0.5 m, origin (−1, −2): a wall of occupied cells in column 5 (rows 0..6),
/// an unknown block at columns 9..12, rows 0..3, everything else free.
const W: usize = 12;
const H: usize = 8;

fn fixture(dir: &Path) -> PathBuf {
    let mut pgm = format!("P5\n{W} {H}\n255\n").into_bytes();
    for y in 0..H {
        for x in 0..W {
            pgm.push(if x == 5 && y < 6 {
                0
            } else if x >= 9 && y < 3 {
                205
            } else {
                254
            });
        }
    }
    std::fs::write(dir.join("room.pgm"), pgm).unwrap();
    let yaml = dir.join("room.yaml");
    std::fs::write(
        &yaml,
        "image: room.pgm\nresolution: 0.5\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    )
    .unwrap();
    yaml
}

/// Writes `name.yaml` + `name.pgm`: `w × h` cells at `res` m, origin (0, 0), pixel
/// `pixel(x, y)`.
fn write_ros(
    dir: &Path,
    name: &str,
    (w, h): (u32, u32),
    res: f64,
    pixel: impl Fn(u32, u32) -> u8,
) -> PathBuf {
    let mut pgm = format!("P5\n{w} {h}\n255\n").into_bytes();
    for y in 0..h {
        for x in 0..w {
            pgm.push(pixel(x, y));
        }
    }
    std::fs::write(dir.join(format!("{name}.pgm")), pgm).unwrap();
    let yaml = dir.join(format!("{name}.yaml"));
    std::fs::write(
        &yaml,
        format!("image: {name}.pgm\nresolution: {res}\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"),
    )
    .unwrap();
    yaml
}

fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("adfa-cli-ros-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

#[test]
fn info_counts_and_geometry() {
    let dir = temp_dir("info");
    let yaml = fixture(&dir);
    let v = json(&["map", "info", s(&yaml), "--json"]);
    assert_eq!(v["format"], "ros");
    assert_eq!(
        (v["width"].as_u64(), v["height"].as_u64()),
        (Some(12), Some(8))
    );
    assert_eq!(v["resolution"], 0.5);
    assert_eq!(v["origin"], serde_json::json!([-1.0, -2.0, 0.0]));
    assert_eq!(v["occupied"], 6);
    assert_eq!(v["unknown"], 9);
    assert_eq!(v["free"], 96 - 15);
    assert_eq!(v["bounds_m"], serde_json::json!([-1.0, -2.0, 5.0, 2.0]));
    let text = adfa(&["map", "info", s(&yaml)]);
    assert!(text.status.success());
    let text = String::from_utf8_lossy(&text.stdout);
    assert!(text.contains("free 81, occupied 6, unknown 9"), "{text}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn convert_both_ways() {
    let dir = temp_dir("convert");
    let yaml = fixture(&dir);
    let blocked = dir.join("blocked.map");
    let free = dir.join("free.map");
    assert!(
        adfa(&["map", "convert", s(&yaml), s(&blocked)])
            .status
            .success()
    );
    assert!(
        adfa(&["map", "convert", s(&yaml), s(&free), "--unknown", "free"])
            .status
            .success()
    );
    let b = json(&["map", "info", s(&blocked), "--json"]);
    let f = json(&["map", "info", s(&free), "--json"]);
    assert_eq!(b["format"], "movingai");
    assert_eq!(
        (b["free"].as_u64(), b["occupied"].as_u64()),
        (Some(81), Some(15))
    );
    assert_eq!(
        (f["free"].as_u64(), f["occupied"].as_u64()),
        (Some(90), Some(6))
    );
    // Back to ROS with a chosen resolution and origin.
    let back = dir.join("back.yaml");
    let out = adfa(&[
        "map",
        "convert",
        s(&blocked),
        s(&back),
        "--resolution",
        "0.25",
        "--origin",
        "1,-3,0.5",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(dir.join("back.pgm").is_file());
    let v = json(&["map", "info", s(&back), "--json"]);
    assert_eq!(v["resolution"], 0.25);
    assert_eq!(v["origin"], serde_json::json!([1.0, -3.0, 0.5]));
    assert_eq!(
        (v["free"].as_u64(), v["occupied"].as_u64()),
        (Some(81), Some(15))
    );
    // ROS → ROS keeps the unknown cells.
    let again = dir.join("again.yml");
    assert!(
        adfa(&["map", "convert", s(&yaml), s(&again)])
            .status
            .success()
    );
    let v = json(&["map", "info", s(&again), "--json"]);
    assert_eq!(
        (v["free"].as_u64(), v["unknown"].as_u64()),
        (Some(81), Some(9))
    );
    bad(
        &["map", "convert", s(&yaml), s(&dir.join("x.png"))],
        "unknown output format",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn plan_in_metres() {
    let dir = temp_dir("plan");
    let yaml = fixture(&dir);
    // Start in the lower-left cell (0, 7), goal in the lower-right (11, 7), around the wall
    // (column 5, rows 0..6) through rows 6..7.
    let v = json(&[
        "plan",
        "--map",
        s(&yaml),
        "--start-m",
        "-0.75,-1.75",
        "--goal-m",
        "4.9,-1.9",
        "--json",
    ]);
    assert_eq!(v["found"], true);
    let path = v["path"].as_array().unwrap();
    let path_m = v["path_m"].as_array().unwrap();
    assert_eq!(path.len(), path_m.len());
    assert_eq!(path[0], serde_json::json!([0, 7]));
    assert_eq!(path.last().unwrap(), &serde_json::json!([11, 7]));
    assert_eq!(path_m[0], serde_json::json!([-0.75, -1.75]));
    assert_eq!(path_m.last().unwrap(), &serde_json::json!([4.75, -1.75]));
    // Every path_m entry is its cell's centre.
    for (c, m) in path.iter().zip(path_m) {
        let (x, y) = (c[0].as_f64().unwrap(), c[1].as_f64().unwrap());
        let (wx, wy) = (m[0].as_f64().unwrap(), m[1].as_f64().unwrap());
        assert!((wx - (-1.0 + (x + 0.5) * 0.5)).abs() < 1e-9);
        assert!((wy - (-2.0 + (8.0 - y - 0.5) * 0.5)).abs() < 1e-9);
    }
    // 11 straight moves along row 7: 5.5 m.
    assert!((v["length_m"].as_f64().unwrap() - 5.5).abs() < 1e-9, "{v}");
    // Cells still work, and give the same plan.
    let c = json(&[
        "plan",
        "--map",
        s(&yaml),
        "--start",
        "0,7",
        "--goal",
        "11,7",
        "--json",
    ]);
    assert_eq!(c["path"], v["path"]);
    assert_eq!(c["path_m"], v["path_m"]);
    // Unknown space: refused by default, usable with --unknown free.
    bad(
        &[
            "plan",
            "--map",
            s(&yaml),
            "--start-m",
            "-0.75,-1.75",
            "--goal-m",
            "4.75,1.75",
        ],
        "unknown cell",
    );
    let u = json(&[
        "plan",
        "--map",
        s(&yaml),
        "--start-m",
        "-0.75,-1.75",
        "--goal-m",
        "4.75,1.75",
        "--unknown",
        "free",
        "--json",
    ]);
    assert_eq!(u["found"], true);
    // A body in metres without --resolution; with the lattice, θ in path_m.
    let b = json(&[
        "plan",
        "--map",
        s(&yaml),
        "--start-m",
        "0.25,-1.25,0",
        "--goal-m",
        "4.25,-1.25",
        "--footprint",
        "0.9x0.4",
        "--lattice",
        "--json",
    ]);
    assert_eq!(b["found"], true, "{b}");
    let pm = b["path_m"].as_array().unwrap();
    assert_eq!(pm.len(), b["headings"].as_array().unwrap().len());
    assert_eq!(pm[0].as_array().unwrap().len(), 3);
    assert!(
        pm[0][2].as_f64().unwrap().abs() < 1e-9,
        "start heading 0 rad: {}",
        pm[0]
    );
    bad(
        &[
            "plan",
            "--map",
            s(&yaml),
            "--start-m",
            "-0.75,-1.75",
            "--goal-m",
            "4.75,-1.75",
            "--resolution",
            "0.3",
        ],
        "contradicts the map's resolution",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn bad_ros_input_is_one_line_and_exit_2() {
    let dir = temp_dir("bad");
    let yaml = fixture(&dir);
    let y = s(&yaml);
    let good = std::fs::read_to_string(&yaml).unwrap();
    let write = |name: &str, text: &str| {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        p
    };
    let cases: Vec<(PathBuf, &str)> = vec![
        (
            write("no_res.yaml", &good.replace("resolution: 0.5\n", "")),
            "missing key 'resolution'",
        ),
        (
            write("no_image.yaml", &good.replace("image: room.pgm\n", "")),
            "missing key 'image'",
        ),
        (
            write("bad_num.yaml", &good.replace("0.5", "half")),
            "'half' is not a number",
        ),
        (
            write("order.yaml", &good.replace("0.196", "0.8")),
            "thresholds must satisfy",
        ),
        (
            write("origin.yaml", &good.replace("[-1.0, -2.0, 0.0]", "[1, 2]")),
            "key 'origin'",
        ),
        (
            write("mode.yaml", &format!("{good}mode: fancy\n")),
            "key 'mode'",
        ),
        (
            write("syntax.yaml", "image: [unclosed\n"),
            "not a YAML map description",
        ),
        (write("list.yaml", "- 1\n- 2\n"), "not a mapping"),
        (
            write("missing.yaml", &good.replace("room.pgm", "nothere.pgm")),
            "nothere.pgm",
        ),
        (
            write("garbage_img.yaml", &good.replace("room.pgm", "garbage.pgm")),
            "unsupported image",
        ),
    ];
    std::fs::write(dir.join("garbage.pgm"), b"hello").unwrap();
    for (file, expect) in &cases {
        bad(&["map", "info", s(file)], expect);
        bad(
            &["plan", "--map", s(file), "--start", "0,7", "--goal", "1,7"],
            expect,
        );
    }
    bad(
        &["--max-cells", "50", "map", "info", y],
        "exceeds the limit",
    );
    let plan = |start: &str, goal: &str| {
        vec!["plan", "--map", y, "--start-m", start, "--goal-m", goal]
            .into_iter()
            .map(String::from)
            .collect::<Vec<_>>()
    };
    for (start, goal, expect) in [
        ("-1.1,0", "0,0", "outside the map"),
        ("0,0", "5.01,0", "outside the map"),
        ("0,0", "0,2.0", "outside the map"),
        ("1.75,0", "0,0", "occupied cell"),
        ("0,0", "4.5,1.9", "unknown cell"),
        ("0,0,x", "0,0", "not a finite number"),
        ("0", "0,0", "not of the form"),
        ("nan,0", "0,0", "not a finite number"),
    ] {
        let args = plan(start, goal);
        bad(&args.iter().map(String::as_str).collect::<Vec<_>>(), expect);
    }
    // The body collides next to the wall (0.5 m from its centre line, 0.9 × 0.9 m body).
    bad(
        &[
            "plan",
            "--map",
            y,
            "--start-m",
            "1.25,0",
            "--goal-m",
            "-0.75,-1.75",
            "--footprint",
            "1.4x1.4",
        ],
        "collides",
    );
    bad(
        &[
            "plan",
            "--map",
            y,
            "--start-m",
            "-0.75,-1.75",
            "--goal-m",
            "1.25,0",
            "--footprint",
            "1.4x1.4",
        ],
        "collides",
    );
    // Metres need a ROS map.
    let mapfile = write("plain.map", "type octile\nheight 2\nwidth 2\nmap\n..\n..\n");
    bad(
        &[
            "plan",
            "--map",
            s(&mapfile),
            "--start-m",
            "0,0",
            "--goal",
            "1,1",
        ],
        "needs a ROS map",
    );
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn public_maps() {
    let Some(dir) = common::ros_maps() else {
        return;
    };
    let out = adfa(&["map", "info", s(&dir.join("invalid_image.yaml"))]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("invalid.png") && err.lines().count() == 1,
        "{err}"
    );
    let v = json(&["map", "info", s(&dir.join("testmap.yaml")), "--json"]);
    assert_eq!(
        (v["free"].as_u64(), v["occupied"].as_u64()),
        (Some(71), Some(29))
    );
    assert_eq!(v["origin"], serde_json::json!([2.0, 3.0, 1.0]));
    // testmap's yaw (1 rad) is applied: cell (4, 8) has its centre at grid-local
    // (0.45, 0.15) m, rotated by 1 rad about the origin (2, 3).
    let (sn, cs) = 1.0f64.sin_cos();
    let at = |lx: f64, ly: f64| format!("{},{}", 2.0 + cs * lx - sn * ly, 3.0 + sn * lx + cs * ly);
    let v = json(&[
        "plan",
        "--map",
        s(&dir.join("testmap.yaml")),
        "--start-m",
        &at(0.45, 0.15),
        "--goal-m",
        &at(0.85, 0.95),
        "--json",
    ]);
    assert_eq!(v["path"][0], serde_json::json!([4, 8]));
    assert_eq!(
        v["path"].as_array().unwrap().last().unwrap(),
        &serde_json::json!([8, 0])
    );
    // Across depot with a 0.7 × 0.3 m body, drawn with --svg.
    let svg = std::env::temp_dir().join(format!("adfa-depot-{}.svg", std::process::id()));
    let v = json(&[
        "plan",
        "--map",
        s(&dir.join("depot.yaml")),
        "--start-m",
        "2,2",
        "--goal-m",
        "28,13",
        "--footprint",
        "0.7x0.3",
        "--svg",
        s(&svg),
        "--json",
    ]);
    assert_eq!(v["found"], true);
    let length = v["length_m"].as_f64().unwrap();
    // At least the straight-line distance between the two cell centres.
    assert!(
        length >= (26.0f64.powi(2) + 11.0f64.powi(2)).sqrt() - 1e-9,
        "{length}"
    );
    assert!(v["min_clearance"].as_f64().unwrap() >= 0.15);
    let text = std::fs::read_to_string(&svg).unwrap();
    roxmltree::Document::parse(&text).expect("well-formed SVG");
    std::fs::remove_file(&svg).ok();
    // tb3_sandbox: the unknown border blocks by default.
    let tb3 = dir.join("tb3_sandbox.yaml");
    bad(
        &[
            "plan",
            "--map",
            s(&tb3),
            "--start-m",
            "-9.9,-9.9",
            "--goal-m",
            "0,0",
        ],
        "unknown cell",
    );
}

#[test]
fn demo_and_replay_on_a_ros_map() {
    let dir = temp_dir("demo");
    // 60 × 30 cells at 0.1 m, a wall across x = 30 with a gap at the bottom, an unknown patch.
    let yaml = write_ros(&dir, "hall", (60, 30), 0.1, |x, y| {
        if (30..32).contains(&x) && y < 20 {
            0
        } else if x >= 50 && y < 2 {
            205
        } else {
            254
        }
    });
    let out = dir.join("demo");
    let v = json(&[
        "demo",
        "--map",
        s(&yaml),
        "--start-m",
        "0.55,2.45",
        "--goal-m",
        "5.45,2.45",
        "--runs",
        "1",
        "--out",
        s(&out),
        "--json",
    ]);
    assert_eq!(v["map"]["width"], 60);
    assert_eq!(v["map"]["resolution"], 0.1);
    assert_eq!(v["map"]["start"], serde_json::json!([5, 5]));
    assert_eq!(v["map"]["goal"], serde_json::json!([54, 5]));
    assert!(v["static_plans"][0]["length_m"].as_f64().unwrap() > 4.9);
    assert!(out.join("levels.svg").is_file());
    bad(
        &[
            "demo",
            "--map",
            s(&yaml),
            "--start-m",
            "5.3,2.95",
            "--goal-m",
            "0.55,2.45",
            "--out",
            s(&out),
        ],
        "unknown cell",
    );
    // THETA in the map frame (y up): π/2 points up the map, i.e. towards row 0, which is
    // lattice heading 12 (primitive (0, -1)); path_m gives it back as π/2.
    let half_pi = std::f64::consts::FRAC_PI_2.to_string();
    let l = json(&[
        "plan",
        "--map",
        s(&yaml),
        "--start-m",
        &format!("1.05,1.45,{half_pi}"),
        "--goal-m",
        "1.05,2.45",
        "--footprint",
        "0.7x0.3",
        "--lattice",
        "--json",
    ]);
    assert_eq!(l["found"], true, "{l}");
    assert_eq!(l["headings"][0], 12, "{l}");
    let theta0 = l["path_m"][0][2].as_f64().unwrap();
    assert!(
        (theta0 - std::f64::consts::FRAC_PI_2).abs() < 1e-9,
        "{theta0}"
    );
    // replay: a scen naming the YAML map beside it.
    std::fs::write(
        dir.join("hall.scen"),
        "version 1\n0\thall.yaml\t60\t30\t5\t5\t54\t5\t0\n",
    )
    .unwrap();
    let r = adfa(&["replay", s(&dir.join("hall.scen")), "--queries", "1"]);
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let text = String::from_utf8_lossy(&r.stdout);
    assert!(text.contains("dstar-lite"), "{text}");
    std::fs::remove_dir_all(&dir).ok();
}
