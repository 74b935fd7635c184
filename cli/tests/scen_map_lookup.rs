//! How `adfa scen` and `adfa replay` find the map a scen's map column names (issue 15, item
//! 6): keyed by the resolved file (not the base name), only inside the scen's folder, its
//! parent or `--map-dir`, and never quoting a file that is not a map.

use std::path::{Path, PathBuf};
use std::process::Command;

/// A fresh folder for one test.
fn case_dir(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join("scen_map_lookup")
        .join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn write(path: &Path, text: &str) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    std::fs::write(path, text).unwrap();
}

/// Runs adfa; returns (exit code, stdout, stderr).
fn adfa(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(args)
        .output()
        .expect("run adfa");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// 4×2, all free: (0,0) → (3,0) costs 3.
const OPEN: &str = "type octile\nheight 2\nwidth 4\nmap\n....\n....\n";
/// 4×2 with (1,0) blocked: (0,0) → (3,0) costs 3 + √2 (no corner cutting).
const WALLED: &str = "type octile\nheight 2\nwidth 4\nmap\n.@..\n....\n";

fn scen_line(map: &str, cost: &str) -> String {
    format!("0\t{map}\t4\t2\t0\t0\t3\t0\t{cost}\n")
}

#[test]
fn maps_with_the_same_base_name_are_told_apart() {
    let dir = case_dir("collision");
    write(&dir.join("a/x.map"), OPEN);
    write(&dir.join("b/x.map"), WALLED);
    let scen = dir.join("two.scen");
    write(
        &scen,
        &format!(
            "version 1\n{}{}",
            scen_line("a/x.map", "3"),
            scen_line("b/x.map", "4.41421356")
        ),
    );
    let (code, out, err) = adfa(&["scen", scen.to_str().unwrap(), "--jobs", "1"]);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains("2 checked, 0 mismatches"), "{out}");
}

#[test]
fn absolute_map_columns_are_refused() {
    let dir = case_dir("absolute");
    let map = dir.join("maps/x.map");
    write(&map, OPEN);
    let scen = dir.join("s/abs.scen");
    write(
        &scen,
        &format!("version 1\n{}", scen_line(map.to_str().unwrap(), "3")),
    );
    let (code, out, err) = adfa(&["scen", scen.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{out}{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("abs.scen:2") && err.contains("absolute"),
        "{err}"
    );
    // The same for replay, and for /etc/passwd (never quoted).
    write(
        &scen,
        &format!("version 1\n{}", scen_line("/etc/passwd", "3")),
    );
    for cmd in ["scen", "replay"] {
        let (code, out, err) = adfa(&[cmd, scen.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{out}{err}");
        assert!(err.contains("absolute") && !err.contains("root:"), "{err}");
    }
}

#[test]
fn map_columns_climbing_out_are_refused_without_quoting() {
    let dir = case_dir("traversal");
    write(&dir.join("secret.txt"), "SECRET-FIRST-LINE 42\n");
    let scen = dir.join("a/b/up.scen");
    // ../../secret.txt from a/b is dir/secret.txt: outside a/b and its parent a.
    write(
        &scen,
        &format!("version 1\n{}", scen_line("../../secret.txt", "3")),
    );
    for cmd in ["scen", "replay"] {
        let (code, out, err) = adfa(&[cmd, scen.to_str().unwrap()]);
        assert_eq!(code, Some(2), "{out}{err}");
        assert_eq!(err.lines().count(), 1, "{err}");
        assert!(!err.contains("SECRET"), "{err}");
        assert!(
            err.contains("up.scen:2") && err.contains("outside"),
            "{err}"
        );
    }
    // The case: enough `..` to reach the root, then etc/passwd.
    let column = format!("{}etc/passwd", "../".repeat(40));
    write(&scen, &format!("version 1\n{}", scen_line(&column, "3")));
    let (code, out, err) = adfa(&["scen", scen.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{out}{err}");
    assert!(!err.contains("root:") && err.contains("outside"), "{err}");
}

#[test]
fn a_file_that_is_not_a_map_is_named_never_quoted() {
    let dir = case_dir("not_a_map");
    write(&dir.join("junk.map"), "SECRET-HEADER-TEXT here\n");
    let scen = dir.join("j.scen");
    write(&scen, &format!("version 1\n{}", scen_line("junk.map", "3")));
    let (code, out, err) = adfa(&["scen", scen.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{out}{err}");
    assert!(!err.contains("SECRET"), "{err}");
    assert!(
        err.contains("junk.map") && err.contains("not a valid Moving AI map"),
        "{err}"
    );
}

#[test]
fn map_dir_is_searched_and_allowed() {
    let dir = case_dir("map_dir");
    write(&dir.join("elsewhere/maps/x.map"), WALLED);
    let scen = dir.join("s/t/m.scen");
    write(
        &scen,
        &format!("version 1\n{}", scen_line("maps/x.map", "4.41421356")),
    );
    let (code, _, err) = adfa(&["scen", scen.to_str().unwrap()]);
    assert_eq!(code, Some(2), "{err}");
    assert!(err.contains("not found"), "{err}");
    let map_dir = dir.join("elsewhere");
    let (code, out, err) = adfa(&[
        "scen",
        scen.to_str().unwrap(),
        "--map-dir",
        map_dir.to_str().unwrap(),
    ]);
    assert_eq!(code, Some(0), "{out}{err}");
    assert!(out.contains("1 checked, 0 mismatches"), "{out}");
}
