//! Inert flags are errors (issue 15, item 10): a flag that would change nothing in the run the
//! user asked for ends the command with exit code 2 and one line on stderr that names the flag
//! and says what would make it meaningful, before any work is done (nothing on stdout).
//! The cases in [`MEANINGFUL`] use the same flags where they do apply and must succeed, so the
//! checks cannot simply refuse the flags everywhere.
//!
//! `@name` is the path of fixture file `name` (see [`FILES`]).

use std::path::{Path, PathBuf};
use std::process::Command;

/// A CLI invocation and what its stderr line (bad cases) or stdout (good cases) must contain.
struct Case {
    name: &'static str,
    expect: &'static str,
    args: &'static [&'static str],
}

macro_rules! case {
    ($name:expr, $expect:expr, $($arg:expr),+ $(,)?) => {
        Case { name: $name, expect: $expect, args: &[$($arg),+] }
    };
}

/// Fixture files, written into a fresh folder before the cases run.
#[rustfmt::skip]
const FILES: &[(&str, &[u8])] = &[
    ("room.map", b"type octile\nheight 20\nwidth 20\nmap\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n........@@@@........\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n....................\n"),
    ("room.scen", b"version 1\n0\troom.map\t20\t20\t1\t1\t18\t18\t25.79898987\n0\troom.map\t20\t20\t1\t18\t18\t1\t25.79898987\n"),
    ("good.map", b"type octile\nheight 8\nwidth 8\nmap\n........\n........\n........\n...@....\n........\n........\n........\n........\n"),
    ("dyn.patch", b"type patch\npatches 1\npatch 0\nheight 2\nwidth 2\nmap\n@@\n@@\n"),
    ("dyn_good.scen", b"version 2\nheight 8\nwidth 8\ncost 1 octile\npatch dyn.patch\ncommands\nQ 0 0 0 7 7 9.89949493661\n"),
    ("dyn_spaces.scen", b"version 2\nheight 8\nwidth 8\ncost   1   octile \npatch dyn.patch\ncommands\nQ 0 0 0 7 7 9.89949493661\n"),
    ("dyn_manhattan.scen", b"version 2\nheight 8\nwidth 8\ncost 1 manhattan\npatch dyn.patch\ncommands\nQ 0 0 0 7 7 14\n"),
    ("dyn_weight2.scen", b"version 2\nheight 8\nwidth 8\ncost 2 octile\npatch dyn.patch\ncommands\nQ 0 0 0 7 7 19.79898987322\n"),
    ("good.json", br#"{"nodes": [{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 1, "y": 0}], "edges": [{"from": 1, "to": 2}]}"#),
];

const ROOM: [&str; 6] = ["--map", "@room.map", "--start", "1,1", "--goal", "18,18"];

/// Inert combinations: exit 2, one line naming the flag.
#[rustfmt::skip]
const INERT: &[Case] = &[
    // --- plan: algorithm options
    case!("plan: --eps without wastar", "--eps", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--eps", "3"),
    case!("plan: --eps with ara", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--eps", "3"),
    case!("plan: --eps-schedule with astar", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--eps-schedule", "3,1"),
    case!("plan: --eps-schedule with wastar", "--eps-schedule", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "wastar", "--eps-schedule", "3,1"),
    case!("plan: --at-least-one with astar", "--at-least-one", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--time-limit", "1s", "--at-least-one"),
    case!("plan: --at-least-one without --time-limit", "--time-limit", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--at-least-one"),
    // --- plan: layer options without a layer that reads them
    case!("plan: --f0 on a point robot with astar", "--f0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--f0", "20"),
    case!("plan: --f1 on a point robot with ara", "--f1", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--f1", "2"),
    case!("plan: --rings on a point robot", "--rings", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--rings", "3"),
    case!("plan: --f0 with --layer none", "--f0", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--layer", "none", "--f0", "20"),
    case!("plan: --rings with --layer none", "--rings", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--layer", "none", "--rings", "1"),
    case!("plan: --f1 with --layer inflation", "--f1", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--footprint", "0.3x0.2", "--resolution", "0.1", "--layer", "inflation", "--f1", "2"),
    // --- plan: footprint options without --footprint
    case!("plan: --layer without --footprint", "--layer", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--layer", "inflation"),
    case!("plan: --body without --footprint", "--body", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--body", "dilated"),
    case!("plan: --body with --lattice", "--body", "plan", "--map", "@room.map", "--start", "4,4", "--goal", "15,15", "--footprint", "0.3x0.2", "--resolution", "0.1", "--lattice", "--body", "exact"),
    case!("plan: --connectivity with --lattice", "--connectivity", "plan", "--map", "@room.map", "--start", "4,4", "--goal", "15,15", "--footprint", "0.3x0.2", "--resolution", "0.1", "--lattice", "--connectivity", "4"),
    case!("plan: --connectivity 8 with --lattice", "--connectivity", "plan", "--map", "@room.map", "--start", "4,4", "--goal", "15,15", "--footprint", "0.3x0.2", "--resolution", "0.1", "--lattice", "--connectivity", "8"),
    // --- plan: grid options with --graph
    case!("plan: --svg with --graph", "--svg", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--svg", "@out.svg"),
    case!("plan: --footprint with --graph", "--footprint", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--footprint", "0.3x0.2", "--resolution", "0.1"),
    case!("plan: --resolution with --graph", "--resolution", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--resolution", "0.1"),
    case!("plan: --connectivity with --graph", "--connectivity", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--connectivity", "4"),
    case!("plan: --f0 with --graph", "--f0", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--algo", "ara", "--f0", "20"),
    case!("plan: --layer with --graph", "--layer", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--layer", "none"),
    case!("plan: --start with --graph", "--start", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--start", "0,0"),
    case!("plan: --algo adfa with --graph", "--algo adfa", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--algo", "adfa"),
    case!("plan: --start-node without --graph", "--start-node", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--start-node", "1"),
    // --- scen
    case!("scen: --eps without wastar", "--eps", "scen", "@room.scen", "--eps", "3"),
    case!("scen: --map with a v2 file", "--map", "scen", "@dyn_good.scen", "--map", "@good.map"),
    case!("scen: v2 cost model other than octile", "1 manhattan", "scen", "@dyn_manhattan.scen"),
    case!("scen: v2 cost weight other than 1", "2 octile", "scen", "@dyn_weight2.scen"),
    // --- replay
    case!("replay: unknown algorithm lists all", "astar, dijkstra, wastar, fa, da, dfa, ara, adfa, dstar-lite, adstar, adstar-fa", "replay", "@room.scen", "--algo", "foo"),
    case!("replay: --tables not among --algo", "--tables", "replay", "@room.scen", "--algo", "astar,da", "--tables", "dfa"),
    case!("replay: --tables unknown algorithm", "--tables", "replay", "@room.scen", "--algo", "astar,da", "--tables", "nope"),
    case!("replay: --tables with --json", "--tables", "replay", "@room.scen", "--algo", "astar,da", "--tables", "da", "--json"),
    case!("replay: --time-limit without ara/adfa", "--time-limit", "replay", "@room.scen", "--algo", "astar,da", "--time-limit", "20ms"),
    case!("replay: --eps-schedule without ara/adfa", "--eps-schedule", "replay", "@room.scen", "--algo", "astar,dfa", "--eps-schedule", "3,1"),
    case!("replay: --radius without dfa/adfa", "--radius", "replay", "@room.scen", "--algo", "astar,da,ara", "--radius", "1"),
    case!("replay: --relay without a splicing replanner", "--relay", "replay", "@room.scen", "--algo", "astar,dstar-lite,ara", "--relay", "robot"),
    case!("replay: --splice without a splicing replanner", "--splice", "replay", "@room.scen", "--algo", "astar", "--splice", "rejoin"),
    case!("replay: --vanish with --blobs 0", "--vanish", "replay", "@room.scen", "--algo", "astar", "--blobs", "0", "--vanish", "0.5"),
    case!("replay: --blob-radius with --blobs 0", "--blob-radius", "replay", "@room.scen", "--algo", "astar", "--blobs", "0", "--blob-radius", "3"),
    case!("replay: --seed with --blobs 0", "--seed", "replay", "@room.scen", "--algo", "astar", "--blobs", "0", "--seed", "7"),
    case!("replay: --sensor with --blobs 0", "--sensor", "replay", "@room.scen", "--algo", "astar", "--blobs", "0", "--sensor", "4"),
    case!("replay: --fresh-fallback without AD*", "--fresh-fallback", "replay", "@room.scen", "--algo", "astar,ara,dstar-lite", "--fresh-fallback"),
    // --- demo
    case!("demo: --max-cells", "--max-cells", "demo", "--out", "@demo", "--max-cells", "1000000"),
];

/// The same flags where they do apply: exit 0 and this text on stdout.
#[rustfmt::skip]
const MEANINGFUL: &[Case] = &[
    case!("plan: --eps with wastar", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "wastar", "--eps", "3"),
    case!("plan: --eps-schedule with adfa", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "adfa", "--eps-schedule", "3,1"),
    case!("plan: --at-least-one with ara and a deadline", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "ara", "--time-limit", "0", "--at-least-one"),
    case!("plan: --time-limit with astar", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--time-limit", "1000s"),
    case!("plan: --f0/--f1/--rings with point-robot adfa", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--algo", "adfa", "--f0", "20", "--f1", "2", "--rings", "1"),
    case!("plan: --f0/--rings with --layer inflation", "found: cost", "plan", "--map", "@room.map", "--start", "2,2", "--goal", "17,17", "--footprint", "0.3x0.2", "--resolution", "0.1", "--layer", "inflation", "--f0", "20", "--rings", "3"),
    case!("plan: --body with --footprint", "found: cost", "plan", "--map", "@room.map", "--start", "4,4", "--goal", "15,15", "--footprint", "0.3x0.2", "--resolution", "0.1", "--body", "dilated"),
    case!("plan: --connectivity 4 on a point robot", "found: cost", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--connectivity", "4"),
    case!("plan: --resolution without --footprint (length in metres)", "length", "plan", "--map", "@room.map", "--start", "1,1", "--goal", "18,18", "--resolution", "0.1"),
    case!("plan: graph with ara and a time limit", "found: cost", "plan", "--graph", "@good.json", "--start-node", "1", "--goal-node", "2", "--algo", "ara", "--time-limit", "1s"),
    case!("scen: --eps with wastar", "total:", "scen", "@room.scen", "--algo", "wastar", "--eps", "1"),
    case!("scen: --map with a v1 file", "0 mismatches", "scen", "@room.scen", "--map", "@room.map"),
    case!("scen: v2 cost line with extra spaces", "0 mismatches", "scen", "@dyn_spaces.scen"),
    case!("replay: --tables among --algo", "replay:", "replay", "@room.scen", "--queries", "1", "--algo", "astar,da", "--tables", "da"),
    case!("replay: anytime options with adfa", "replay:", "replay", "@room.scen", "--queries", "1", "--algo", "astar,adfa", "--time-limit", "1s", "--eps-schedule", "3,1", "--radius", "1", "--relay", "robot", "--splice", "rejoin"),
    case!("replay: --fresh-fallback with AD*", "replay:", "replay", "@room.scen", "--queries", "1", "--algo", "astar,adstar", "--fresh-fallback"),
    case!("replay: blob options with blobs", "replay:", "replay", "@room.scen", "--queries", "1", "--algo", "astar", "--blobs", "2", "--vanish", "0.5", "--blob-radius", "3", "--seed", "7", "--sensor", "4"),
];

/// A fixture folder `name` (one per test: they run in parallel), written afresh.
fn fixtures(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for (name, bytes) in FILES {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    dir
}

fn run(args: &[&str], dir: &Path) -> (Option<i32>, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_adfa"))
        .args(args.iter().map(|a| match a.strip_prefix('@') {
            Some(name) => dir.join(name).display().to_string(),
            None => a.to_string(),
        }))
        .env("RUST_BACKTRACE", "1")
        .output()
        .expect("run adfa");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn every_inert_flag_is_an_error_naming_it() {
    let dir = fixtures("cli_flags_inert");
    let mut failures = Vec::new();
    for case in INERT {
        let (code, stdout, stderr) = run(case.args, &dir);
        let line = stderr.trim_end_matches('\n');
        let mut problems = Vec::new();
        if code != Some(2) {
            problems.push(format!("exit code {code:?}"));
        }
        if line.is_empty() || line.contains('\n') || !line.starts_with("adfa: ") {
            problems.push("stderr is not one `adfa: ` line".to_string());
        }
        if !line.contains(case.expect) {
            problems.push(format!("stderr does not mention {:?}", case.expect));
        }
        if !stdout.is_empty() {
            problems.push(format!("stdout not empty: {stdout:?}"));
        }
        println!(
            "{} {:<50} {line}",
            if problems.is_empty() { "ok  " } else { "FAIL" },
            case.name
        );
        if !problems.is_empty() {
            failures.push(format!(
                "{}: {} ({stderr:?})",
                case.name,
                problems.join(", ")
            ));
        }
    }
    // Refused before any work: the demo wrote no pictures.
    if dir.join("demo").exists() {
        failures.push("demo: --max-cells: the demo ran before refusing".to_string());
    }
    assert!(failures.is_empty(), "failures:\n{}", failures.join("\n"));
}

#[test]
fn the_same_flags_where_they_apply_succeed() {
    let dir = fixtures("cli_flags_meaningful");
    let mut failures = Vec::new();
    for case in MEANINGFUL {
        let (code, stdout, stderr) = run(case.args, &dir);
        let ok = code == Some(0) && stderr.is_empty() && stdout.contains(case.expect);
        println!("{} {}", if ok { "ok  " } else { "FAIL" }, case.name);
        if !ok {
            failures.push(format!(
                "{}: exit {code:?}, stdout {stdout:?}, stderr {stderr:?}",
                case.name
            ));
        }
    }
    assert!(failures.is_empty(), "failures:\n{}", failures.join("\n"));
}

/// `replay --tables` is checked before the run: a wrong name costs no simulation, and the
/// error comes even when the run itself would fail later for another reason (here: a map too
/// large for `--max-cells` is refused after the argument checks).
#[test]
fn replay_tables_is_checked_before_loading() {
    let dir = fixtures("cli_flags_tables");
    let (code, stdout, stderr) = run(
        &[
            "replay",
            "@room.scen",
            "--algo",
            "astar,da",
            "--tables",
            "dfa",
            "--max-cells",
            "10",
        ],
        &dir,
    );
    assert_eq!(code, Some(2), "{stderr}");
    assert!(stdout.is_empty());
    assert!(stderr.contains("--tables"), "{stderr}");
}

#[test]
fn case_names_are_unique() {
    let mut names: Vec<&str> = INERT.iter().chain(MEANINGFUL).map(|c| c.name).collect();
    names.sort_unstable();
    let before = names.len();
    names.dedup();
    assert_eq!(before, names.len(), "duplicate case names");
    let _ = ROOM;
}

/// The unknown-algorithm message is built from the registry ([`Algorithm::ALL`]), so it
/// cannot fall behind.
#[test]
fn unknown_replay_algorithm_lists_every_accepted_name() {
    use adfa::planner::Algorithm;
    let msg = adfa_cli::replay::parse_algos("astar,foo")
        .unwrap_err()
        .to_string();
    for a in Algorithm::ALL {
        assert!(msg.contains(a.as_str()), "{msg} lacks {a}");
        assert!(a.as_str().parse::<Algorithm>().is_ok());
    }
}
