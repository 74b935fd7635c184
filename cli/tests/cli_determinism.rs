//! Determinism of the `adfa` JSON output: the same inputs give byte-identical JSON apart from
//! the timing fields (`seconds`, `search_seconds`), run after run and whatever `--jobs`.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// Fields that hold wall-clock times.
const TIMING_FIELDS: &[&str] = &["search_seconds", "setup_seconds", "seconds"];

/// `json` with the value of every timing field replaced by `0`, byte for byte otherwise.
fn without_timings(json: &str) -> String {
    let mut out = json.to_string();
    for field in TIMING_FIELDS {
        let key = format!("\"{field}\":");
        let mut result = String::with_capacity(out.len());
        let mut rest = out.as_str();
        while let Some(i) = rest.find(&key) {
            result.push_str(&rest[..i + key.len()]);
            rest = &rest[i + key.len()..];
            let end = rest
                .find(|c: char| !(c.is_ascii_digit() || "+-.eE".contains(c)))
                .unwrap_or(rest.len());
            assert!(end > 0, "timing field {field} without a number");
            result.push('0');
            rest = &rest[end..];
        }
        result.push_str(rest);
        out = result;
    }
    out
}

/// Runs `adfa args…`; returns exit code and stdout.
fn adfa(args: &[&str]) -> (Option<i32>, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(args)
        .output()
        .expect("run adfa");
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    (
        out.status.code(),
        String::from_utf8(out.stdout).expect("UTF-8 output"),
    )
}

/// A 64 × 64 map with ~25 % random obstacles and a v1 scen of 300 queries between free cells,
/// a third of them with a wrong stored length (so the mismatch examples, capped at 20, come
/// from many parallel chunks).
fn random_scenario(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir).unwrap();
    let mut state = 0x2545_f491_4f6c_dd1du64;
    let mut next = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        state
    };
    let (w, h) = (64usize, 64usize);
    let mut free = vec![true; w * h];
    for f in free.iter_mut() {
        *f = next() % 4 != 0;
    }
    let mut map = format!("type octile\nheight {h}\nwidth {w}\nmap\n");
    for y in 0..h {
        for x in 0..w {
            map.push(if free[y * w + x] { '.' } else { '@' });
        }
        map.push('\n');
    }
    std::fs::write(dir.join("random.map"), map).unwrap();
    let cells: Vec<usize> = (0..w * h).filter(|&i| free[i]).collect();
    let mut scen = String::from("version 1\n");
    for i in 0..300 {
        let s = cells[next() as usize % cells.len()];
        let g = cells[next() as usize % cells.len()];
        // Stored lengths are wrong on purpose for every third query; the others claim
        // "no path" (length 0 with start != goal), which is also mostly wrong: either way the
        // JSON records the mismatches deterministically.
        let len = if i % 3 == 0 { "1.5" } else { "0" };
        scen.push_str(&format!(
            "{}\trandom.map\t{w}\t{h}\t{}\t{}\t{}\t{}\t{len}\n",
            i % 10,
            s % w,
            s / w,
            g % w,
            g / w
        ));
    }
    let path = dir.join("random.map.scen");
    std::fs::write(&path, scen).unwrap();
    path
}

#[test]
fn scen_json_is_identical_across_runs_and_jobs() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_determinism");
    let scen = random_scenario(&dir);
    let scen = scen.to_str().unwrap();
    let (code, first) = adfa(&["scen", "--json", "--jobs", "1", scen]);
    assert_eq!(code, Some(1), "the scenario has wrong stored lengths");
    let v: serde_json::Value = serde_json::from_str(&first).unwrap();
    assert_eq!(v["queries"], 300);
    assert_eq!(
        v["per_file"][0]["mismatch_examples"]
            .as_array()
            .unwrap()
            .len(),
        20
    );
    let reference = without_timings(&first);
    for jobs in ["1", "2", "3", "8"] {
        let (code, out) = adfa(&["scen", "--json", "--jobs", jobs, scen]);
        assert_eq!(code, Some(1));
        assert_eq!(without_timings(&out), reference, "--jobs {jobs}");
    }
    for algo in ["dijkstra", "wastar"] {
        let (_, a) = adfa(&["scen", "--json", "--algo", algo, "--jobs", "1", scen]);
        let (_, b) = adfa(&["scen", "--json", "--algo", algo, "--jobs", "2", scen]);
        assert_eq!(without_timings(&a), without_timings(&b), "{algo}");
    }
}

#[test]
fn plan_json_is_identical_across_runs() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli_determinism_plan");
    random_scenario(&dir);
    let map = dir.join("random.map");
    let map = map.to_str().unwrap();
    for extra in [
        &[][..],
        &["--algo", "wastar", "--eps", "1.7"][..],
        &["--footprint", "0.25x0.12", "--resolution", "0.1"][..],
        &[
            "--footprint",
            "0.25x0.12",
            "--resolution",
            "0.1",
            "--lattice",
        ][..],
    ] {
        let mut args = vec![
            "plan", "--json", "--map", map, "--start", "0,0", "--goal", "63,63",
        ];
        args.extend_from_slice(extra);
        // The corners may be blocked: whatever the outcome, it must repeat exactly.
        let out = Command::new(env!("CARGO_BIN_EXE_adfa"))
            .args(&args)
            .output()
            .unwrap();
        let again = Command::new(env!("CARGO_BIN_EXE_adfa"))
            .args(&args)
            .output()
            .unwrap();
        assert_eq!(out.status.code(), again.status.code());
        assert_eq!(out.stderr, again.stderr);
        let (a, b) = (
            String::from_utf8(out.stdout).unwrap(),
            String::from_utf8(again.stdout).unwrap(),
        );
        assert_eq!(without_timings(&a), without_timings(&b), "{extra:?}");
    }
}

#[test]
fn benchmark_scen_json_is_identical_with_one_and_two_jobs() {
    let Some(dir) = common::bench_data() else {
        return;
    };
    let files: Vec<String> = [
        "arena2.map.scen",
        "den011d.map.scen",
        "dynamic/dao_arena2.scen",
    ]
    .iter()
    .map(|f| dir.join(f).display().to_string())
    .collect();
    let mut args = vec!["scen", "--json", "--every", "20"];
    args.extend(files.iter().map(String::as_str));
    let run = |jobs: &str| {
        let mut a = args.clone();
        a.extend(["--jobs", jobs]);
        let (code, out) = adfa(&a);
        assert_eq!(code, Some(0));
        out
    };
    let one = run("1");
    let two = run("2");
    let v: serde_json::Value = serde_json::from_str(&one).unwrap();
    assert_eq!(v["mismatches"], 0);
    assert!(v["checked"].as_u64().unwrap() > 100);
    assert_eq!(without_timings(&one), without_timings(&two));
}

#[test]
fn timing_fields_are_masked_and_nothing_else() {
    let a =
        r#"{"a":1,"search_seconds":0.25,"per_file":[{"search_seconds":1e-5,"b":2}],"seconds":3}"#;
    assert_eq!(
        without_timings(a),
        r#"{"a":1,"search_seconds":0,"per_file":[{"search_seconds":0,"b":2}],"seconds":0}"#
    );
    assert_ne!(
        without_timings(a),
        without_timings(&a.replace("\"b\":2", "\"b\":3"))
    );
}
