//! `adfa plan --time-limit` limits the search only (issue 15, item 3): loading the map and
//! building the layers are reported as `setup_seconds`, never charged to the limit, and a
//! search that runs out of time says `deadline`, not "no path".
//!
//! Robust under load: no upper bounds on time. A search reporting `deadline` must have run
//! for at least its limit (a deadline cannot fire early); whatever it found is checked
//! against the stored optimum.

mod common;

use adfa_grid_maps::movingai::read_scen;
use serde_json::Value;
use std::path::Path;
use std::process::Command;

/// The binary under test (`ADFA_CLI_UNDER_TEST` may point at another build, e.g. main's, to
/// see this test fail there).
fn adfa() -> Command {
    match std::env::var_os("ADFA_CLI_UNDER_TEST") {
        Some(bin) => Command::new(bin),
        None => Command::new(env!("CARGO_BIN_EXE_adfa")),
    }
}

/// The last query of a scen file (one of its longest): start, goal, stored optimum.
fn last_query(dir: &Path, map: &str) -> ((u32, u32), (u32, u32), f64) {
    let scen = read_scen(&dir.join(format!("{map}.scen"))).unwrap();
    let q = scen.queries.last().unwrap();
    (q.start, q.goal, q.optimal)
}

fn plan(dir: &Path, map: &str, limit: &str, extra: &[&str], json: bool) -> String {
    let ((sx, sy), (gx, gy), _) = last_query(dir, map);
    let mut cmd = adfa();
    cmd.args(["plan", "--map"])
        .arg(dir.join(map))
        .args([
            "--start",
            &format!("{sx},{sy}"),
            "--goal",
            &format!("{gx},{gy}"),
        ])
        .args(["--algo", "adfa", "--time-limit", limit])
        .args(extra);
    if json {
        cmd.arg("--json");
    }
    let out = cmd.output().unwrap();
    assert!(
        out.status.success(),
        "{map}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Octile length of a JSON path of `[x, y]` cells.
fn length(path: &[Value]) -> f64 {
    let xy: Vec<(i64, i64)> = path
        .iter()
        .map(|c| (c[0].as_i64().unwrap(), c[1].as_i64().unwrap()))
        .collect();
    xy.windows(2)
        .map(|w| {
            let (dx, dy) = ((w[1].0 - w[0].0).abs(), (w[1].1 - w[0].1).abs());
            assert!(dx <= 1 && dy <= 1 && dx + dy > 0, "not a move: {w:?}");
            if dx + dy == 2 {
                std::f64::consts::SQRT_2
            } else {
                1.0
            }
        })
        .sum()
}

/// Runs one query and checks the report; returns the status.
fn check(dir: &Path, map: &str, limit_ms: f64, extra: &[&str]) -> String {
    let limit = format!("{limit_ms}ms");
    let (_, _, opt) = last_query(dir, map);
    let text = plan(dir, map, &limit, extra, true);
    let r: Value = serde_json::from_str(&text).unwrap();
    let status = r["status"].as_str().unwrap().to_string();
    let seconds = r["seconds"].as_f64().unwrap();
    let setup = r["setup_seconds"].as_f64();
    println!("{map} {limit} {extra:?}: {status}, search {seconds:.6} s, setup {setup:?} s");
    assert!(
        setup.is_some_and(|s| s >= 0.0),
        "{map}: setup_seconds missing: {text}"
    );
    assert_ne!(status, "no_path", "{map}: the query has a path");
    if status == "deadline" {
        assert!(
            seconds >= limit_ms / 1e3 - 1e-9,
            "{map}: deadline after {seconds} s of search, limit {limit}: {text}"
        );
    }
    for imp in r["improvements"].as_array().unwrap() {
        assert!(imp["seconds"].as_f64().unwrap() <= seconds + 1e-9);
    }
    if r["found"].as_bool().unwrap() {
        let cost = r["cost"].as_f64().unwrap();
        let bound = r["bound"].as_f64().unwrap();
        let len = length(r["path"].as_array().unwrap());
        // The layer only adds cost: the path is at least the stored optimum long, and costs
        // at least that much.
        assert!(
            len >= opt - 1e-6 && cost >= opt - 1e-6,
            "{map}: {len} {cost} < {opt}"
        );
        assert!((1.0..=2.5).contains(&bound), "{map}: bound {bound}");
        if extra.contains(&"--f0") {
            // Without layer costs the bound is against the stored optimum itself.
            assert!(
                cost <= bound * opt + 1e-6,
                "{map}: {cost} > {bound} × {opt}"
            );
        }
    }
    // The text form says the same, and never "no path" for a deadline.
    let text = plan(dir, map, &limit, extra, false);
    // (A separate run: under load it may end differently from the JSON one.)
    let first = text.split(':').next().unwrap();
    assert!(["found", "deadline"].contains(&first), "{map}: {text}");
    assert!(text.contains("setup"), "{map}: {text}");
    status
}

/// The two queries: arena2 with 5 ms and maze512-4-0 with 60 ms, ADFA* with the
/// paper's layer and with a zero layer.
#[test]
fn the_limit_is_the_searchs_own() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    for (map, ms) in [("arena2.map", 5.0), ("maze512-4-0.map", 60.0)] {
        check(&dir, map, ms, &[]);
        check(&dir, map, ms, &["--f0", "0", "--f1", "0"]);
    }
}

/// A zero limit: the search stops at once, says `deadline`, and setup is still reported.
#[test]
fn a_zero_limit_says_deadline() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    assert_eq!(check(&dir, "arena2.map", 0.0, &[]), "deadline");
}
