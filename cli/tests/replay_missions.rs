//! `adfa replay` missions can finish (issue 15, item 12): on random512-30-0 the blob model
//! used to trap every robot (no algorithm, A* included, reached the goal in any of 3
//! queries). Now blobs that would hold the robot back are taken back, and the report counts
//! `missions` and `finished` and says which missions the ratios are over.

mod common;

use std::process::Command;

#[test]
fn random512_missions_finish() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    let scen = dir.join("random512-30-0.map.scen");
    // A*, DA* and D* Lite: the cheap ones (the README's run adds dfa, ara and adfa, which
    // finish too; see the README's replay section).
    let out = Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(["replay", scen.to_str().unwrap(), "--queries", "3"])
        .args(["--algo", "astar,da,dstar-lite", "--json"])
        .output()
        .expect("run adfa");
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    for algo in ["astar", "da", "dstar-lite"] {
        assert_eq!(v["missions"][algo], 3, "{algo}: {stdout}");
        assert_eq!(v["finished"][algo], 3, "{algo}: {stdout}");
        assert_eq!(v["invalid_paths"][algo], 0, "{algo}: {stdout}");
    }
    assert_eq!(v["ratios_over_missions"], 3, "{stdout}");
    assert_eq!(v["expansion_ratio_vs_astar"]["astar"], 1.0, "{stdout}");
    assert_eq!(v["expansion_ratio_reference"]["da"], "astar", "{stdout}");
}
