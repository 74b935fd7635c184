//! The memory limit covers the whole `adfa scen` run (issue 15, item 9): under an
//! address-space limit, `--jobs 8` on a 2000×2000 dynamic scen runs fewer workers or refuses
//! in one line (exit 0 or 2), never aborts (`memory allocation ... failed`, exit 134).

use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::Command;

/// A 2000×2000 dynamic scen (all free, one pasted wall cell) with 256 queries: enough for
/// every one of 8 workers to take a chunk and build its engine.
fn big_dynamic_scen() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("scen_memory");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("wall.patch"),
        "type patch\npatches 1\npatch 0\nheight 1\nwidth 1\nmap\n@\n",
    )
    .unwrap();
    let mut s = String::from(
        "version 2\nheight 2000\nwidth 2000\ncost 1 octile\npatch wall.patch\ncommands\n",
    );
    s.push_str("P 0 0 1000 10\n");
    let diagonal = 1999.0 * std::f64::consts::SQRT_2;
    for i in 0..256 {
        if i % 2 == 0 {
            let _ = writeln!(s, "Q 0 0 0 1999 0 1999");
        } else {
            let _ = writeln!(s, "Q 0 0 1999 1999 0 {diagonal:.11}");
        }
    }
    let scen = dir.join("big.scen");
    std::fs::write(&scen, s).unwrap();
    scen
}

fn prlimit_available() -> bool {
    Command::new("prlimit")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs adfa under `prlimit --as=400000000`; returns (exit code, stdout, stderr).
fn limited(args: &[&str]) -> (Option<i32>, String, String) {
    let out = Command::new("prlimit")
        .arg("--as=400000000")
        .arg(env!("CARGO_BIN_EXE_adfa"))
        .args(args)
        .output()
        .expect("run prlimit");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn eight_jobs_under_an_address_space_limit_never_abort() {
    if !prlimit_available() {
        println!("note: prlimit (util-linux) not found; skipping the address-space test");
        return;
    }
    let scen = big_dynamic_scen();
    let scen = scen.to_str().unwrap();
    // Default limits: refused in one line (the map is over the default --max-cells) or run.
    let (code, out, err) = limited(&["scen", scen, "--jobs", "8"]);
    assert!(code == Some(0) || code == Some(2), "{code:?} {out}{err}");
    assert!(!err.contains("memory allocation"), "{err}");
    if code == Some(2) {
        assert_eq!(err.lines().count(), 1, "{err}");
    }
    // The map allowed explicitly: the run must fit its workers into what is left.
    let (code, out, err) = limited(&["scen", scen, "--jobs", "8", "--max-cells", "5000000"]);
    assert!(!err.contains("memory allocation"), "{code:?} {err}");
    match code {
        Some(0) => {
            assert!(out.contains("256 checked, 0 mismatches"), "{out}");
            assert!(
                err.contains("workers instead of 8"),
                "fewer workers must be said once: {err}"
            );
            assert_eq!(err.lines().count(), 1, "{err}");
        }
        Some(2) => assert_eq!(err.lines().count(), 1, "{err}"),
        other => panic!("exit {other:?}: {out}{err}"),
    }
}
